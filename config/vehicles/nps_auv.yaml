# NPS AUV data set of Healey & Lienard (1993), lateral (sway / yaw / roll) coefficients.
# Source of every coefficient: repository cybergalactic/MSS, file CRAFT/AUV/models/npsauv.m,
#   commit 736a3d128ccd5ecb3736eba231bbf046de7bdafa (Fossen, 2024-06-03, revised 2025-06-05),
#   which takes them from Healey A.J., Lienard D. (1993), "Multivariable sliding mode control for
#   autonomous diving and steering of unmanned underwater vehicles", IEEE J. Oceanic Eng. 18(3):327-339.
#   (Transcribed in the project's reference notes, vehicle-models.md sections 2 and 2a.)
# It is the public model closest to the paper's 7 m AUTOSUB, whose coefficients were never published.
# Coefficients are in the prime system: forces scale with (rho/2) L^2 U^2, moments with (rho/2) L^3 U^2
# (see services/plant/lateral_model.cpp for the scaling of every term into the paper's Eq. 17 E, F, G).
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
speed_mps: 1.5           # operating speed through the water (held constant by the speed loop)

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
