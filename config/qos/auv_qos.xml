<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS 2.9 QoS profiles of the AUV guidance and control system: the default, single-host layout.
  Every participant, writer and reader is created from a named profile of this file, so the QoS can be
  tuned here without rebuilding. Loaded explicitly by each process (option - -qos, or the environment
  variable FASTRTPS_DEFAULT_PROFILES_FILE, else this file).

  The default participant profile, auv_participant, keeps DDS on this host: no builtin transports
  (they multicast discovery on every interface), only UDPv4 bound to 127.0.0.1. Not shared memory:
  in Fast DDS 2.9 a process restarted after a crash or SIGKILL matches its peers over shared memory
  and then receives nothing (auv_participant_shm below says more), and a restarted process must
  rejoin the mission; on this machine UDP loopback was also the faster of the two
  (scripts/bench.sh: round trip p50 84 us against 139 us).
  Several hosts (containers, network namespaces, a vehicle and a shore PC) are opt-in: select the
  participant profile auv_participant_network (option - -participant-profile, or the environment
  variable AUV_PARTICIPANT_PROFILE). It uses UDPv4 on every interface of the host and multicast
  discovery, and no shared memory: processes in different containers or network namespaces may
  share /dev/shm, which would otherwise carry the data around the network under test. Where there
  is no multicast, auv_participant_discovery_server discovers through a Fast DDS Discovery Server.

  Timing is chosen for the 2 Hz loop (T = 0.5 s):
  - deadline 750 ms (1.5 T) on state and rudder: a missed deadline drives the failsafes (the nodes
    set it from the mission's sample period: common/include/auv/common/failsafe.hpp);
  - heartbeat 50 ms instead of the 3 s default, so one lost packet costs tens of ms, not seconds;
  - readers on the control path keep the last 8 and the nodes take them all, acting on the latest
    of their own vehicle's processes: with the last 1, any other sample of the instance (another
    participant's, a watchdog's failsafe command) replaced the one the loop waited for; writers keep
    the last 1000 (500 s at 2 Hz) so that a reliable reader that fell behind
    (the recorder on a loaded machine, a lockstep burst) is repaired instead of losing samples: a
    keep-last-1 writer cannot resend a sample once the next one is written;
  - transient local, so a process that starts late or restarts gets the current value at once;
  - liveliness 1 s on state and rudder: a reader learns within a second that the writer's process is
    gone (a killed process stays matched until its 5 s participant lease expires), and the plant's
    and the MPC's reports say so. Kind MANUAL_BY_TOPIC, asserted by the samples themselves and, when
    a writer has written nothing for 0.55 s, by the node (dds::LivelinessKeeper): AUTOMATIC
    liveliness asserted every 250 ms sent a message to every peer participant 4 times a second,
    17 of a realtime vehicle's 68 loopback packets per tick (scripts/bench_fleet.sh). The readers
    ask for AUTOMATIC, the least, so a writer of any kind matches them.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- Discovery on this host is unicast to the well-known ports of the first participant IDs;
           Fast DDS probes maxInitialPeersRange of them (default 4), and a fifth participant in the
           domain (a monitor, a second recorder) would push one of ours out of reach. 64 is room
           for a fleet of 16 vehicles (four processes each) on one host, at the cost of 64 small
           announcements per participant each leaseAnnouncement (1 s); beyond, use the network
           profile (multicast discovery) or a discovery server. -->
      <transport_descriptor>
        <transport_id>auv_shm</transport_id>
        <type>SHM</type>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>auv_udp_loopback</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>64</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <!-- One vehicle per DDS domain (auv_participant_vehicle): its four processes and a tool or two.
           Each participant announces itself to 4 ports, not 64. -->
      <transport_descriptor>
        <transport_id>auv_udp_loopback_vehicle</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>4</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>auv_udp_any</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- The default: this host only, UDP on 127.0.0.1 (see the header for why not shared memory). -->
    <participant profile_name="auv_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>auv_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <!-- Discovery by unicast to the well-known ports of this host: nothing goes to multicast. -->
          <initialPeersList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!-- Opt-in, this host, one vehicle per DDS domain (a vehicle computer, or a simulated fleet with
         a domain per vehicle: scripts/bench_fleet.sh - -isolation domain): as auv_participant, but
         each participant announces itself to the first 4 participant ports of its domain instead of
         64, every 2 s instead of every 1 s (a killed writer is still known within its 1 s
         liveliness, a participant within the 5 s lease). What it saves (docs/benchmarks.md): a
         realtime vehicle's loopback packets per tick fall from 400 to 54 (start-up and each unused
         port's ICMP answer included), and 32 vehicles, one per domain, fly at once at the CPU per
         tick of one. Not the CPU per tick itself: it follows wake-ups, not packets. What it costs:
         participants past the fourth find the first four and are found by them, but not each
         other, so a domain holds one vehicle's four processes and tools that talk only to them (a
         monitor, a second recorder, echo); several vehicles on one domain need auv_participant (up
         to 16) or a discovery server. -->
    <participant profile_name="auv_participant_vehicle">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>auv_udp_loopback_vehicle</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!-- Opt-in, this host: shared memory and UDP on 127.0.0.1. Fast DDS 2.9's shared-memory transport
         does not recover from a process killed mid-flight (SIGKILL, a crash): a restarted process
         matches but receives nothing (eProsima/Fast-DDS issues 2811 and 5053; the zombie-port fix of
         PR 4728 is not in 2.9). Measured here: 3 of 3 lockstep missions stalled within 10
         guidance restarts, against 0 of 7 over UDP (tests/integration/test_fault_restart_lockstep.py). -->
    <participant profile_name="auv_participant_shm">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>auv_shm</transport_id>
          <transport_id>auv_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <!-- Discovery by unicast to the well-known ports of this host: nothing goes to multicast. -->
          <initialPeersList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!-- Opt-in, several hosts: UDPv4 on every interface, multicast discovery, no shared memory. -->
    <participant profile_name="auv_participant_network">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>auv_udp_any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Opt-in, networks without multicast: discovery through a Fast DDS Discovery Server
         (fast-discovery-server, or `fastdds discovery -i 0 -l IP -p PORT` from fastdds-tools; the
         launcher starts one with - -discovery-server). Every process is a CLIENT of server id 0
         (its GUID prefix is the tools' default for id 0), reached at 127.0.0.1:11811 here; point it
         elsewhere with the environment variable AUV_DISCOVERY_SERVER=IP:PORT (several:
         IP:PORT;IP:PORT, the i-th being server id i: the ROS_DISCOVERY_SERVER syntax), read by every
         program, or by editing the locator below. Data still flows directly between the processes
         (UDPv4 on every interface, no shared memory); only discovery goes through the server, by
         unicast. -->
    <participant profile_name="auv_participant_discovery_server">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>auv_udp_any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4><address>127.0.0.1</address><port>11811</port></udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <clientAnnouncementPeriod><sec>0</sec><nanosec>250000000</nanosec></clientAnnouncementPeriod>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- The same on this host only (UDP on 127.0.0.1): what run_mission.sh - -discovery-server uses,
         with its server on 127.0.0.1, so that nothing leaves the host. -->
    <participant profile_name="auv_participant_discovery_server_local">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>auv_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4><address>127.0.0.1</address><port>11811</port></udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <clientAnnouncementPeriod><sec>0</sec><nanosec>250000000</nanosec></clientAnnouncementPeriod>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- auv/state: VehicleState, plant (or bridge) to guidance, MPC and recorder. -->
    <data_writer profile_name="state_writer">
      <qos>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="state_reader">
      <qos>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- auv/target: TargetContact, plant (or bridge) to guidance and recorder. -->
    <data_writer profile_name="target_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="target_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- auv/heading_ref: HeadingReference, guidance to MPC and recorder. -->
    <data_writer profile_name="heading_ref_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="heading_ref_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- auv/rudder: RudderCommand, MPC to plant (or bridge) and recorder. -->
    <data_writer profile_name="rudder_writer">
      <qos>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="rudder_reader">
      <qos>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- auv/event: MissionEvent, every process to the recorder. Rare, and each one matters: the
         last 100 are kept for a reader that (re)starts late. -->
    <data_writer profile_name="event_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="event_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- auv/counters: ProcessCounters, every process to the recorder, about once a second; the
         latest per process (the key is vehicle_id + source) is all that counts. -->
    <data_writer profile_name="counters_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="counters_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- The recorder reads every topic and must not lose a tick: a deep reader history, no deadline. -->
    <data_reader profile_name="recorder_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
  </profiles>
</dds>
