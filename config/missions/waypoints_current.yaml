# yaml-language-server: $schema=../mission.schema.json
# Waypoint following in a 1 m/s current towards +y (paper section 4, Figs 13-14; paper: MSE about 800 m^2, rudder std about 10 deg).
# Waypoints: the SIMnpsauv list of Fossen's MSS (cybergalactic/MSS, CRAFT/AUV/SIMnpsauv.m @736a3d1,
# transcribed in the project's reference notes, vehicle-models.md 4b; x north, y east, metres, depths
# dropped). It is a LABELLED SUBSTITUTE: the paper flies the waypoints of Healey & Lienard (1993),
# whose coordinates are not public. Circle of acceptance: twice the vehicle length (paper section 4).
# The world is the shipped default's, one that disagrees with the controller: the nonlinear NPS AUV,
# navigation noise, the MPC at Hp 15 on linear yaw models identified at five speeds. The paper's world (linear
# plant, no noise, Table 1): the *_paper missions.
mission:
  name: waypoints_current
  sample_period_s: 0.5      # T: 2 Hz
  ticks: 12000              # sample count cap (6000 s: a 1 m/s current against the legs takes 4500 s); the mission ends when the last waypoint is accepted
  clock: lockstep           # lockstep (as fast as the machine allows, deterministic) | realtime (2 Hz wall clock)
  vehicle_id: 1             # the vehicle's key and DDS partition (vehicle_1); --vehicle N overrides it
  stall_timeout_s: 10.0     # [s] no command closing a tick for this long ends the mission (aborted)
vehicle: ../vehicles/nps_auv.yaml   # relative to this file
plant:
  model: nonlinear          # nonlinear (NPS AUV: surge with the propeller, cross-flow drag; the default) | linear (paper Eq. 17, constant speed: the *_paper missions)
  initial: {x_m: 0.0, y_m: 0.0, psi_deg: 75.96}   # on waypoint 0, heading for waypoint 1
  inner_steps: 10           # RK4 steps per sample period
  current: {speed_mps: 1.0, direction_deg: 90.0}  # towards +y (east) : the paper's 1 m/s in +y
  target: {enabled: false} # no cable here
  # Navigation as a vehicle has it, seeded, on what the plant publishes (not on the truth it flies):
  # a DVL-aided INS whose position wanders 0.5 m with a 300 s correlation time (smooth from one
  # sample to the next, as an INS output is; white 0.5 m fixes would be a 1 m/s jitter no navigator
  # puts out), a gyrocompass heading (0.2 deg) and yaw rate (0.05 deg/s), white.
  noise: {enabled: true, seed: 7, position_m: 0.5, position_correlation_s: 300.0, heading_deg: 0.2, yaw_rate_deg_per_s: 0.05}
goal:                       # when the mission counts as a success (metrics.json outcome goal_reached)
  # Every waypoint accepted, and a calm vehicle over the last hold_s on the legs before the last one.
  hold_s: 50.0              # [s] the window judged: the last leg is 450 m, 300 s
  calm:                     # max - min over the window; a swing, not a magnitude
    # The window leaves out each waypoint's approach (3 acceptance radii), where pursuit's line of
    # sight turns ever faster as the range closes. On the leg the rudder trims against noise and,
    # in a current, the crab; a limit cycle of +/-5 deg or more swings 10 deg and beyond. Pursuit
    # in a cross current flies a curve whose heading error grows towards the waypoint (7.4 deg
    # on waypoints_current's last leg, shipped controller): a lag, not unrest, hence 10 deg.
    rudder_swing_max_deg: 10.0
    heading_swing_max_deg: 10.0
  limit_cycle:              # a sustained oscillation anywhere: an event; in the window: no goal
    rudder_swing_deg: 10.0  # each half cycle swings at least this, peak to peak (noise and trim never do)
    heading_swing_deg: 4.0  # the same for the heading error
    periods: 3              # for this many periods (a decaying transient shrinks below 0.6 of its first)
    max_period_s: 60.0      # slower swings are manoeuvres: the legs are 2 minutes and more apart
guidance:
  law: waypoints
  acceptance_radius_vehicle_lengths: 2.0    # 2 L = 10.6 m for the 5.3 m NPS vehicle
  # LOS along the leg, not the paper's pursuit of the waypoint (waypoints_paper keeps that): the
  # course steered is the leg's, whatever the current, and the current's crab comes from guidance's
  # estimate of it (below) on every leg at once. Measured on the robustness map's 1 m/s currents
  # (docs/paper-and-variants.md): pursuit with the estimate 2-13 m^2 cross-track MSE, ILOS (kappa 1) alone 0.4-30 m^2
  # (each leg's drift learnt afresh), ILOS with the estimate 0.3-3.1 m^2 (two integral actions for
  # nothing), LOS with it 0.2-2.5 m^2.
  steering: los             # pursuit (the paper: head for the active waypoint) | los | ilos (Fossen)
  lookahead_m: 20.0         # los / ilos: lookahead distance Delta (MSS uses 20 m for this vehicle)
  # ilos_kappa: 1.0         # ilos: integral gain
  current:                  # the current as guidance estimates it: track over the ground - speed through the water
    filter_s: 30.0          # [s] the estimate's time constant (settled after one)
    compensate: true        # fly the heading that makes good the steering's course (the crab angle)
    # A leg the estimate says cannot be made good (the current across it at or above the vehicle's
    # speed, or less than this left along it) is said (event waypoint_unreachable) and the heading
    # held into the current; still so after unreachable_abort_s, the mission is aborted.
    min_speed_made_good_mps: 0.1
    unreachable_abort_s: 60.0
  waypoints:
    - {x_m: 0.0, y_m: 0.0}
    - {x_m: 50.0, y_m: 200.0}
    - {x_m: 100.0, y_m: 600.0}
    - {x_m: 0.0, y_m: 950.0}
    - {x_m: 100.0, y_m: 1300.0}
    - {x_m: 200.0, y_m: 1800.0}
    - {x_m: 400.0, y_m: 2200.0}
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
  # The reference previewed over the horizon: guidance foresees each waypoint's turn (the next
  # leg's course from the tick the circle of acceptance is reached at the speed made good), and
  # the MPC starts it in time instead of after the step. On waypoints_zigzag_paper's 95 deg turns
  # (the default's guidance and MPC, auv_sim): cross-track MSE 17.5 -> 2.3 m^2, rudder std 9.3 ->
  # 7.6 deg; on these long legs 0.13 -> 0.30 m^2 and 1.73 -> 2.08 deg (the turn starts earlier).
  reference_preview: true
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
