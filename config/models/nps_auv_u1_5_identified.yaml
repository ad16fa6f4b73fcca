# Identified 2-state yaw model of paper Eq. 19 for the nps_auv at 1.5 m/s:
#   [psi r]' = [a b; c d] [psi r] + [e f]' u      (u: steering command [rad], psi [rad], r [rad/s])
# Produced by auv_identify (services/identify; the command is produced_by below): the plant
# core (paper Eq. 17, 5 states, rudder limit and rate limit) of mission cable_tracking,
# driven open loop from its initial state by a PRBS of +-2 deg, hold >= 4 samples, seed 1;
# 2000 samples of psi and r at T = 0.5 s. Least squares on the discrete model, then the
# exact continuous model by the matrix logarithm of the ZOH matrix.
# Structure yaw-rate (a = c = 0, b = 1 fixed: psi' = r).
# Fit residual (RMS one-step error): heading 0.00304 deg, yaw rate 0.00694 deg/s;
# regressor condition number 1.57 (columns scaled).
# Nomoto-derived model (vehicle-models.md 2b): d = -0.22000, f = -0.07216.
# Steady turn rate per deg of rudder: -0.2974 deg/s (this model), -0.3280 deg/s (Nomoto).
# 5-step heading prediction error on a fresh PRBS record: 0.0264 deg (this model), 0.0814 deg (Nomoto).
# The actuator's rate limit makes the fit depend on the PRBS amplitude (services/identify/
# experiment.hpp). The MPC discretises the model with a zero-order hold at the sample period.
# f < 0: the vehicle's convention, a positive command turns to port.
# produced_by was run in the repository root.
produced_by: "./build-identify/services/identify/auv_identify cable_tracking --out config/models/nps_auv_u1_5_identified.yaml"
speed_mps: 1.5
a: 0.0
b: 1.0
c: 0.0
d: -0.313339
e: 0.000551643
f: -0.0931794
