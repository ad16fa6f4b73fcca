# NPS AUV data set of Healey & Lienard (1993), lateral (sway / yaw / roll) coefficients.
# Source of every coefficient: repository cybergalactic/MSS, file CRAFT/AUV/models/npsauv.m,
#   commit 736a3d128ccd5ecb3736eba231bbf046de7bdafa (Fossen, 2024-06-03, revised 2025-06-05),
#   which takes them from Healey A.J., Lienard D. (1993), "Multivariable sliding mode control for
#   autonomous diving and steering of unmanned underwater vehicles", IEEE J. Oceanic Eng. 18(3):327-339.
#   (Transcribed in the project's reference notes, vehicle-models.md sections 2 and 2a.)
# It is the public model closest to the paper's 7 m AUTOSUB, whose coefficients were never published.
# Coefficients are in the prime system: forces scale with (rho/2) L^2 U^2, moments with (rho/2) L^3 U^2
# (see common/src/lateral_model.cpp for the scaling of every term into the paper's Eq. 17 E, F, G).
# Sign convention (from the signs of Ydr and Ndr): a positive steering command gives +Y and -N,
# i.e. the vehicle turns to PORT (yaw rate negative).
name: nps_auv
source: "Healey & Lienard 1993 via cybergalactic/MSS CRAFT/AUV/models/npsauv.m @736a3d1"
length_m: 5.3
rho_kgpm3: 1025
g_mps2: 9.81
weight_n: 53400          # mass = W / g = 5443.4 kg; neutrally buoyant (B = W)
zg_m: 0.061              # centre of gravity below the centre of buoyancy: BG = 0.061 m
ix_kgm2: 2038
iz_kgm2: 13587
ixz_kgm2: -13.58
speed_mps: 1.5           # operating speed through the water (linear plant: held constant by the speed
                         # loop; nonlinear plant: the straight-flight equilibrium of the shaft speed)

# Prime hydrodynamic derivatives (Healey & Lienard 1993)
prime:
  # added mass
  yvdot: -5.5e-2
  yrdot: 1.2e-3
  ypdot: 1.2e-4
  nvdot: 1.2e-3
  nrdot: -3.4e-3
  npdot: -3.4e-5
  kvdot: 1.2e-4
  krdot: -3.4e-5
  kpdot: -1.0e-3
  # damping, linear in U
  yv: -1.0e-1
  yr: 3.0e-2
  yp: 3.0e-3
  nv: -7.4e-3
  nr: -1.6e-2
  np: -8.4e-4
  kv: 3.1e-3
  kr: -8.4e-4
  kp: -1.1e-2
  # steering (MSS delta_r: the published rudder derivatives)
  ydr: 2.7e-2
  ndr: -1.3e-2
  kdr: 0.0

# Steering actuators. The paper steers yaw with the upper and lower bow canards only, driven by one
# command. The NPS set has no canard derivatives: ydr and ndr above are those of its STERN rudder.
# Their ratio places the side force aft: ndr / ydr * L = -0.013 / 0.027 * 5.3 m = -2.55 m, behind
# the origin (a bow canard would sit forward, and its yaw moment per side force would have the
# opposite sign). So this vehicle steers like the paper's only in that one command drives a pair of
# surfaces (our assumption: the published derivatives are the pair's at equal deflection, each
# surface giving half); where it is named "canard" in this project, read "the steering pair, stern".
steering:
  surfaces: 2                   # upper and lower stern rudder (the paper: bow canards), one command
  limit_deg: 25                 # travel each side (paper: +/-25 deg; MSS uses 20 deg)
  rate_limit_deg_per_s: 20      # slew rate: our assumption, not published for this vehicle

# The nonlinear plant (mission key plant.model: nonlinear; services/plant/nps_auv_dynamics.hpp), the
# model of cybergalactic/MSS CRAFT/AUV/models/npsauv.m @736a3d1 (Healey & Lienard 1993) in the
# horizontal plane: surge u, sway v, roll p, yaw r and x, y, phi, psi. The depth plane is HELD
# (w = q = theta = 0, z constant: constant-depth missions, neutrally buoyant, a depth autopilot
# rejects the heave / pitch coupling; the paper's Eq. 17 drops it too). The prime coefficients
# above (yv, nr, ndr, ...) are shared by both plants; below are the nonlinear model's extra ones,
# every value as npsauv.m @736a3d1 gives it. The shaft speed is constant, set so that straight
# flight at speed_mps is the equilibrium (eta = 1: n = speed_mps / advance_m_per_rad); the speed
# drops in a turn. The mass matrix is the [u v p r] part of MRB + MA (for v, p, r the linear model's
# E; M(u,u) = m - xudot r3). u, v are through the water: a constant current adds in the kinematics
# only (x' = u cos psi - v sin psi cos phi + Vc_x, y' = u sin psi + v cos psi cos phi + Vc_y,
# psi' = r cos phi). The steering command drives the whole set as in the linear plant (positive:
# to port). Every npsauv.m term surviving w = q = 0 and stern / bow planes at 0 is kept.
nonlinear:
  # surge, prime (npsauv.m Xudot, Xvv, Xrr, Xvr, Xvp, Xpp, Xpr)
  xudot: -7.6e-3         # added mass in surge: M(u,u) = m - xudot r3
  xvv: 5.3e-2
  xrr: 4.0e-3
  xvr: 2.0e-2            # with the rigid body's m v r
  xvp: -3.0e-3
  xpp: 7.0e-3
  xpr: 7.5e-4            # with the rigid body's -m zG p r
  # surge with the steering command, prime (npsauv.m Xrdr, Xvdr, Xdrdr: its delta_r)
  xrdr: -1.0e-3          # x r3 u r delta
  xvdr: 1.7e-3           # x r2 u v delta
  xdrdr: -1.0e-2         # x r2 u^2 delta^2: rudder drag
  kpn: -5.7e-4           # npsauv.m Kpn: roll damping of the propeller, x r4 u p epsilon (0 at eta = 1)
  ixy_kgm2: -13.58       # npsauv.m Ixy, Iyz (ixz_kgm2 above is its Ixz)
  iyz_kgm2: -13.58
  # cross-flow drag by strip theory (npsauv.m Cdy, Hx; its Cdz, Bx act in heave only), integrated by
  # the midpoint rule on 10 strips over -L/2..L/2 (npsauv.m sums 11 points of L/10: 1.1 L of body)
  cdy: 0.5
  hx_m: 0.53             # average height of the body section
  # propulsion (npsauv.m): Xprop' = cd0 (|eta| eta - 1), eta = advance n / u, n [rad/s], u through
  # the water (npsauv.m takes eta from the absolute u, the force from u_r)
  cd0: 0.00385
  advance_m_per_rad: 0.012
  thrust_ct: 0.008       # the propeller's epsilon: Ct = thrust_ct L^2 |eta| eta / 2
