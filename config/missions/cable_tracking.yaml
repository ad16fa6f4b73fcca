# yaml-language-server: $schema=../mission.schema.json
# Cable tracking (paper section 4, Figs 8-10) on a cable lying on the seabed, run long enough to
# show the converged offset. The paper's geometry: the cable along +x through the target frame
# (0, 10), the vehicle starting at (0, 200), 190 m to its side, pure pursuit (k = 1) of the latest
# sonar echo, and after 40 samples a 10 m bias so that it follows the cable at a 10 m offset instead
# of intercepting it. The echo is not the paper's fleeing point (Eq. 21, kept exactly in
# cable_tracking_paper.yaml) but the cable's point lookahead_m along it ahead of the vehicle: tied to
# where the vehicle is along the cable, so a current cannot run it away. The sonar misses one ping
# in ten and places its echo with 0.2 m of noise. The bias is applied perpendicular to the cable's
# direction as guidance estimates it from its echoes (for this cable along +x: on y, as the paper).
# The paper's own numbers disagree here: it says the vehicle "charts out a pursuit course for the
# first 150 m" before the bias, but the bias comes after 40 samples, 20 s, which is 30 m at 1.5 m/s
# (150 m would be 200 samples); we follow the 40 samples. Nor does it give the initial heading:
# psi_deg 0 below (east, parallel to the cable) is our assumption.
# The world is the shipped default's, one that disagrees with the controller: the nonlinear NPS AUV,
# navigation noise, the MPC at Hp 15 on linear yaw models identified at five speeds. The paper's world (linear
# plant, no noise, Table 1): the *_paper missions.
mission:
  name: cable_tracking
  sample_period_s: 0.5      # T: 2 Hz
  ticks: 1000               # sample count: the mission ends on tick 999
  clock: lockstep           # lockstep (as fast as the machine allows, deterministic) | realtime (2 Hz wall clock)
  vehicle_id: 1             # the vehicle's key and DDS partition (vehicle_1); --vehicle N overrides it
  stall_timeout_s: 10.0     # [s] no command closing a tick for this long ends the mission (aborted)
vehicle: ../vehicles/nps_auv.yaml   # relative to this file
plant:
  model: nonlinear          # nonlinear (NPS AUV: surge with the propeller, cross-flow drag; the default) | linear (paper Eq. 17, constant speed: the *_paper missions)
  initial: {x_m: 0.0, y_m: 200.0, psi_deg: 0.0}
  inner_steps: 10           # RK4 steps per sample period
  current: {speed_mps: 0.0, direction_deg: 90.0}
  target:
    enabled: true
    kind: cable             # fleeing_point (paper Eq. 21, a point moving at constant velocity) | cable (a polyline on the seabed)
    cable:                  # [m] the polyline on the seabed, at least 2 points: along +x through the paper's (0, 10),
      - {x_m: -200.0, y_m: 10.0}    # from behind the start to 20 km ahead (hours of flight: soak runs)
      - {x_m: 20000.0, y_m: 10.0}
    sonar_range_m: 300.0    # [m] no echo farther than this from the vehicle (the start is 190 m off)
    lookahead_m: 20.0       # [m] the echo: this far along the cable ahead of its point closest to the vehicle; none past its end
    echo_noise_m: 0.2       # [m] standard deviation of the echo position, on x and on y
    miss_probability: 0.1   # a ping returns no echo this often, in [0, 1) (the contact is then invalid)
    seed: 11                # the sonar's own random streams (noise and missed pings)
  # Navigation as a vehicle has it, seeded, on what the plant publishes (not on the truth it flies):
  # a DVL-aided INS whose position wanders 0.5 m with a 300 s correlation time (smooth from one
  # sample to the next, as an INS output is; white 0.5 m fixes would be a 1 m/s jitter no navigator
  # puts out), a gyrocompass heading (0.2 deg) and yaw rate (0.05 deg/s), white.
  noise: {enabled: true, seed: 7, position_m: 0.5, position_correlation_s: 300.0, heading_deg: 0.2, yaw_rate_deg_per_s: 0.05}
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
  law: pure_pursuit         # pure_pursuit | png | waypoints (every key: docs/parameters.md)
  navigation_constant: 1.0  # k of paper Eq. 3; k = 1 is pure pursuit
  bias_m: 10.0              # the vehicle settles bias_m to starboard of the cable (for this cable: at y_cable + bias_m)
  bias_after_samples: 40
  cable_direction_baseline_m: 15.0   # [m] the cable's direction: from an echo at least this far back to the newest...
  cable_direction_filter_gain: 0.1   # ...filtered, this gain per valid echo
  # Integral LOS along the offset line (not the paper's pure pursuit of the biased echo, which is
  # LOS with the echo's 20 m as lookahead and no integral action: a current across the cable
  # leaves it lookahead * tan(crab) off, 7 m at 0.5 m/s, 18 m at 1 m/s). In 1 m/s from each of 8
  # directions (2000 ticks, the robustness map's) kappa 0.5, 1 and 2 reach the goal in all, 4 in
  # none (it rings: rudder std up to 16 deg); 1, the middle.
  steering: ilos            # pursuit (the paper) | ilos (integral action across the offset line)
  ilos_kappa: 1.0
  echo_lost_warn_s: 5.0     # [s] no valid echo for longer: a warning (event echo_lost)
  echo_lost_abort_s: 30.0   # [s] no valid echo for longer: the mission is aborted
mpc:
  # The yaw model by speed: each identified by auv_identify on this mission's nonlinear, noisy
  # plant at its speed (its produced_by line says how); the MPC interpolates between them at the
  # measured surge speed (the vehicle slows by up to 40 % in a hard turn). Measured with auv_sim
  # against the Nomoto reduction at 1.5 m/s only: little changes on these missions, which fly at
  # one speed (waypoints effort 347 against 355 deg/km, the rest within the noise).
  model: ../models/nps_auv_u1_5_nonlinear.yaml   # at the vehicle's speed_mps
  model_schedule:
    - {model: ../models/nps_auv_u1_0_nonlinear.yaml}
    - {model: ../models/nps_auv_u1_25_nonlinear.yaml}
    - {model: ../models/nps_auv_u1_75_nonlinear.yaml}
    - {model: ../models/nps_auv_u2_0_nonlinear.yaml}
  solver: ga                # ga (paper) | qp (exact optimum)
  # Hp 15, not Table 1's 5: on this vehicle Table 1's loop is damped 0.06 (auv_loop_analysis) and
  # rings into limit cycles in a world that disagrees with it (docs/paper-and-variants.md, robustness map); Hp 15 damps it
  # 0.60 at nominal and at least 0.50 over yaw terms x 0.7..1.3 and 1.0..2.0 m/s (the identified
  # models below; 0.77 and 0.60 on the Nomoto one). The rest is Table 1.
  prediction_horizon: 15    # Hp (paper Table 1: 5; cable_tracking_paper keeps it)
  control_horizon: 3        # Hc
  q: 1.0                    # weight on the heading error [1/rad^2]
  r: 0.5                    # weight on the rudder moves [1/rad^2]
  rudder_limit_deg: 25.0
  # The actuator's slew (the vehicle's 20 deg/s: 10 deg a tick) as a constraint of the optimisation,
  # in the GA (each plan repaired into it) and in the exact QP: the plan is one the rudder can fly.
  # Table 1 has none: its plans ask for moves the actuator cannot make within the tick.
  rudder_rate_limit_deg_per_s: 20.0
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
