# Identified 2-state yaw model of paper Eq. 19 for the nps_auv at 1 m/s:
#   [psi r]' = [a b; c d] [psi r] + [e f]' u      (u: steering command [rad], psi [rad], r [rad/s])
# Produced by auv_identify (services/identify; the command is produced_by below): the plant
# core (the nonlinear NPS AUV, 8 states, rudder limit and rate limit) of mission cable_tracking,
# driven open loop from its initial state by a PRBS of +-5 deg, hold >= 4 samples, seed 1;
# 2000 samples of psi and r at T = 0.5 s. Least squares on the discrete model, then the
# exact continuous model by the matrix logarithm of the ZOH matrix.
# Structure yaw-rate (a = c = 0, b = 1 fixed: psi' = r).
# Fit residual (RMS one-step error): heading 0.293 deg, yaw rate 0.0711 deg/s;
# regressor condition number 1.39 (columns scaled).
# Nomoto-derived model (vehicle-models.md 2b): d = -0.14667, f = -0.03207.
# Steady turn rate per deg of rudder: -0.1857 deg/s (this model), -0.2187 deg/s (Nomoto).
# 15-step heading prediction error on a fresh PRBS record: 0.39 deg (this model), 0.498 deg (Nomoto).
# The actuator's rate limit makes the fit depend on the PRBS amplitude (services/identify/
# experiment.hpp). The MPC discretises the model with a zero-order hold at the sample period.
# f < 0: the vehicle's convention, a positive command turns to port.
# produced_by was run in the repository root.
produced_by: "build/services/identify/auv_identify cable_tracking --speed 1.0 --amplitude-deg 5 --out config/models/nps_auv_u1_0_nonlinear.yaml"
speed_mps: 1.0
a: 0.0
b: 1.0
c: 0.0
d: -0.205016
e: -0.00141447
f: -0.0380737
