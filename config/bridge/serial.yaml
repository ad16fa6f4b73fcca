# The vehicle link of auv_bridge over a serial line (protocol: docs/vehicle-protocol.md).
# auv_bridge opens bridge_device, auv_vehicle_emulator opens vehicle_device (both raw 8N1, no flow
# control). Either program takes --device PATH to open another tty, e.g. one end of a socat pty pair.
link:
  transport: serial         # udp | serial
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
  serial:
    baud: 115200            # 9600 19200 38400 57600 115200 230400 460800 921600. A tick is about
                            # 275 bytes vehicle -> bridge and 45 back: 9600 baud carries 2 Hz at about
                            # 60 % load; lockstep runs as fast as the line allows
    bridge_device: /dev/ttyUSB0   # the bridge's end of the line
    vehicle_device: /dev/ttyUSB1  # the vehicle's end (the emulator's), when both are on this machine
