# Three AUVs on one DDS domain, each flown by its own four processes (recorder, guidance, MPC,
# plant) in the DDS partition of its vehicle id: they share the bus and never hear each other.
# scripts/run_fleet.sh config/fleets/three_vehicles.yaml flies them at once and writes
# results/<fleet>-<date>-<time>/<vehicle>/ for each, and fleet.png with every track on one map.
fleet:
  name: three_vehicles
  vehicles:
    # name: a folder name for its results; id: its vehicle_id (each distinct); mission: a name in
    # config/missions/ or a path (relative to this file); start: optional, else the mission's own
    # plant.initial (x north, y east [m], heading [deg]).
    - name: cable
      id: 1
      mission: cable_tracking
    - name: survey
      id: 2
      mission: waypoints
    - name: survey_in_current
      id: 3
      mission: waypoints_current
      start: {x_m: -100.0, y_m: -50.0, psi_deg: 45.0}
