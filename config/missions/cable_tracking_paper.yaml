# yaml-language-server: $schema=../mission.schema.json
# Cable tracking exactly as the paper ran it: 300 samples (paper section 4, Figs 8-10).
# With equal speeds pure pursuit converges slowly, so after 300 samples the vehicle is still closing
# on the 10 m offset line; cable_tracking.yaml runs the same mission long enough to converge.
# The bias comes after 40 samples (30 m at 1.5 m/s), although the paper's text says after the
# "first 150 m"; the initial heading (psi_deg 0, parallel to the cable) is our assumption.
mission:
  name: cable_tracking_paper
  sample_period_s: 0.5      # T: 2 Hz
  ticks: 300                # the paper's 300 samples
  clock: lockstep           # lockstep (as fast as the machine allows, deterministic) | realtime (2 Hz wall clock)
  vehicle_id: 1             # the vehicle's key and DDS partition (vehicle_1); --vehicle N overrides it
  stall_timeout_s: 10.0     # [s] no command closing a tick for this long ends the mission (aborted)
vehicle: ../vehicles/nps_auv.yaml   # relative to this file
plant:
  model: linear             # the paper's world: Eq. 17 at constant speed (nonlinear: the NPS AUV, the default elsewhere)
  initial: {x_m: 0.0, y_m: 200.0, psi_deg: 0.0}
  inner_steps: 10           # RK4 steps per sample period
  current: {speed_mps: 0.0, direction_deg: 90.0}
  target:
    enabled: true
    kind: fleeing_point     # fleeing_point (paper Eq. 21, the echo a point moving at constant velocity) | cable (a polyline on the seabed)
    x0_m: 0.0               # the target frame (0, 10) of the paper
    y0_m: 10.0
    speed_mps: 1.5          # Vp / Ve = 1 (paper Eq. 20)
    heading_deg: 0.0        # along +x
    sonar_range_m: 1000.0
  noise: {enabled: false, seed: 7, position_m: 0.0, heading_deg: 0.0, yaw_rate_deg_per_s: 0.0}   # the paper's world: none
goal:                       # when the mission counts as a success (metrics.json outcome goal_reached)
  offset_tolerance_m: 1.0   # [m] |offset error| within this...
  hold_s: 50.0              # [s] ...over the last hold_s of the mission
  calm:                     # over the same last hold_s: calm, not only on the line (max - min)
    # On the offset line the rudder only trims against noise and the cable's small turns: a few
    # degrees. A limit cycle of +/-5 deg or more swings 10 deg and beyond.
    rudder_swing_max_deg: 10.0
    heading_swing_max_deg: 6.0  # of psi - psi_ref: a steady crab angle in a current is no swing
  limit_cycle:              # a sustained oscillation anywhere: an event; in the window: no goal
    rudder_swing_deg: 10.0  # each half cycle swings at least this, peak to peak (noise and trim never do)
    heading_swing_deg: 4.0  # the same for the heading error
    periods: 3              # for this many periods (a decaying transient shrinks below 0.6 of its first)
    max_period_s: 60.0      # slower swings are manoeuvres (the cable's bends), not a limit cycle
guidance:
  law: pure_pursuit         # pure_pursuit | waypoints
  navigation_constant: 1.0  # k of paper Eq. 3; k = 1 is pure pursuit
  bias_m: 10.0              # the vehicle settles at y_target + bias_m
  bias_after_samples: 40
mpc:
  model: ../models/nps_auv_u1_5.yaml
  solver: ga                # ga (paper) | qp (exact optimum)
  prediction_horizon: 5     # Hp (paper Table 1)
  control_horizon: 3        # Hc
  q: 1.0                    # weight on the heading error [1/rad^2]
  r: 0.5                    # weight on the rudder moves [1/rad^2]
  rudder_limit_deg: 25.0
  ga:                       # the GA of paper section 3.2.1 at the Table 1 numbers (variants: docs/paper-and-variants.md)
    population: 100
    generations: 10
    mutation_probability: 0.05    # per bit of the string (encoding: real: per gene)
    crossover_probability: 0.1    # per pair of parents: single-point crossover on the string
    elites: 1               # the best individual survives unchanged
    seed: 1                 # each tick draws from its own stream, mixed from this seed and the tick
    encoding: binary        # binary (the paper's encoded strings) | real (a double per move)
    bits_per_gene: 12       # a move in [-25, 25] deg in 4096 steps of 0.0122 deg
    gray_code: true         # the string of a move is the Gray code of its step: one bit between neighbours
    selection: sus          # sus (stochastic universal sampling) | roulette (the paper's two) | tournament
    fitness: inverse        # the wheel's share of a string: inverse (1 / J) | window (worst J - J)
    # The first generation: random strings (the paper), plus what the tick already knows: the rudder
    # in place held over the control horizon, and neutral. previous_plan: true would add the last
    # tick's plan shifted, which depends on history (a restarted MPC would answer differently).
    first_generation: {hold: true, zero: true}
