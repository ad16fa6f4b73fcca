# The 2-state yaw model of paper Eq. 19 for the NPS AUV at 1.5 m/s, in the form of Eq. 19 but NOT
# identified: it is a Nomoto reduction of the vehicle's own equations, computed, not fitted to data
# (the paper identifies its model from the simulated vehicle; an identified model of ours is
# nps_auv_u1_5_identified.yaml, made by auv_identify):
#   [psi r]' = [a b; c d] [psi r] + [e f]' u      (u: steering command [rad], psi [rad], r [rad/s])
# How it was derived (vehicle-models.md section 2b; tests/unit/mpc_test.cpp recomputes it from
# config/vehicles/nps_auv.yaml): drop roll (p, phi) from Eq. 17, keep the sway-yaw pair
# [v r]' = M2^-1 N2 [v r] + M2^-1 b2 u, and fit the first-order Nomoto model r/u = K / (1 + T s)
# with T = T1 + T2 - T3 (T1, T2 the time constants of the two poles, T3 that of the zero).
# Then a = 0, b = 1, c = 0, d = -1/T, e = 0, f = K/T. At 1.5 m/s: K = -0.32801 1/s, T = 4.545 s.
# The MPC discretises it with a zero-order hold at the mission's sample period.
# K < 0: the vehicle's convention, a positive command turns to port.
produced_by: "Nomoto first-order reduction of the NPS AUV sway-yaw model at 1.5 m/s (vehicle-models.md 2b)"
speed_mps: 1.5
a: 0.0
b: 1.0
c: 0.0
d: -0.22002
e: 0.0
f: -0.07217
