# yaml-language-server: $schema=../mission.schema.json
# Waypoint following in a 1 m/s current towards +y (paper section 4, Figs 13-14; paper: MSE about 800 m^2, rudder std about 10 deg).
# Waypoints: the SIMnpsauv list of Fossen's MSS (cybergalactic/MSS, CRAFT/AUV/SIMnpsauv.m @736a3d1,
# transcribed in the project's reference notes, vehicle-models.md 4b; x north, y east, metres, depths
# dropped). It is a LABELLED SUBSTITUTE: the paper flies the waypoints of Healey & Lienard (1993),
# whose coordinates are not public. Circle of acceptance: twice the vehicle length (paper section 4).
# The paper's world: the linear Eq. 17 plant at constant speed, no sensor noise, Table 1; it stays
# so, for reproducing the paper (the shipped default flies waypoints*.yaml in the nonlinear world).
mission:
  name: waypoints_current_paper
  sample_period_s: 0.5      # T: 2 Hz
  ticks: 6000               # sample count cap (3000 s); the mission ends when the last waypoint is accepted
  clock: lockstep           # lockstep (as fast as the machine allows, deterministic) | realtime (2 Hz wall clock)
  vehicle_id: 1             # the vehicle's key and DDS partition (vehicle_1); --vehicle N overrides it
  stall_timeout_s: 10.0     # [s] no command closing a tick for this long ends the mission (aborted)
vehicle: ../vehicles/nps_auv.yaml   # relative to this file
plant:
  model: linear             # the paper's world: Eq. 17 at constant speed (nonlinear: the NPS AUV, the default elsewhere)
  initial: {x_m: 0.0, y_m: 0.0, psi_deg: 75.96}   # on waypoint 0, heading for waypoint 1
  inner_steps: 10           # RK4 steps per sample period
  current: {speed_mps: 1.0, direction_deg: 90.0}  # towards +y (east) : the paper's 1 m/s in +y
  target: {enabled: false} # no cable here
  noise: {enabled: false, seed: 7, position_m: 0.0, heading_deg: 0.0, yaw_rate_deg_per_s: 0.0}   # the paper's world: none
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
  steering: pursuit         # pursuit (the paper: head for the active waypoint) | los | ilos (Fossen)
  # lookahead_m: 20.0       # los / ilos: lookahead distance Delta (MSS uses 20 m for this vehicle)
  # ilos_kappa: 1.0         # ilos: integral gain
  waypoints:
    - {x_m: 0.0, y_m: 0.0}
    - {x_m: 50.0, y_m: 200.0}
    - {x_m: 100.0, y_m: 600.0}
    - {x_m: 0.0, y_m: 950.0}
    - {x_m: 100.0, y_m: 1300.0}
    - {x_m: 200.0, y_m: 1800.0}
    - {x_m: 400.0, y_m: 2200.0}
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
