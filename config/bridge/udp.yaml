# The vehicle link of auv_bridge over UDP (protocol: docs/vehicle-protocol.md). auv_bridge and
# auv_vehicle_emulator read the same file: each binds its own end and sends to the other.
# Loopback only by default; for a real vehicle put its address in udp.vehicle.host and the
# bridge's address on the vehicle's network in udp.bridge.host.
link:
  transport: udp            # udp | serial
  max_line_length: 512      # [bytes] without CR LF; longer lines are dropped and counted (too_long).
                            # Above NMEA 0183's 82 characters: 17 significant digits per double.
  silence_timeout_s: 1.5    # [s] no valid sentence for this long: auv/state flagged failsafe + link
                            # lost, neutral rudder demanded (3 ticks at T = 0.5 s)
  demand_lead_s: 0.02       # [s] realtime: a tick's rudder demand leaves at the latest this long before
                            # the vehicle's next tick (expected one period after its PAUVN arrived)
  seq_window_ahead: 3       # [ticks] a sentence is taken for the tick in hand + 1 .. + 3 (a vehicle that
                            # skipped ticks); further ahead, before it or repeated: counted, dropped
  plausibility:             # a $PAUVN the vehicle cannot reach from the last taken state in the time
                            # between: published flagged STATUS_IMPLAUSIBLE, not taken (NPS AUV limits)
    max_water_speed_mps: 3.0        # |(u, v)|: twice the 1.5 m/s the NPS AUV runs at
    max_current_mps: 2.0            # the position follows the reported (u, v) and heading (dead
                                    # reckoning) up to this much current
    max_position_jump_m: 5.0        # on top of that a navigation fix may move the estimate this much,
    jump_refill_s: 60               # once: the allowance comes back over this long
    max_turn_rate_deg_per_s: 15     # |r| and heading change over time (full rudder turns at 7.2 deg/s)
    max_rudder_rate_deg_per_s: 30   # actual rudder change over time (the canards slew 20 deg/s)
  # auth: {key_file: link.key}  # opt-in: every sentence tagged HMAC-SHA256 under this pre-shared key
                            # (relative to this file; made by scripts/make_link_key.sh, mode 0600,
                            # never committed); or --key FILE. See docs/vehicle-protocol.md.
  udp:
    bridge: {host: 127.0.0.1, port: 10110}    # auv_bridge binds this; the vehicle sends here
    vehicle: {host: 127.0.0.1, port: 10111}   # the vehicle (or auv_vehicle_emulator) binds this
