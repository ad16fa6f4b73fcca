<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS (0.10, Debian's cyclonedds) reading or writing the AUV topics next to the Fast DDS
  processes of the default profile (config/qos/auv_qos.xml, auv_participant): DDS on this host
  only, UDP on 127.0.0.1, discovery by unicast, no multicast, no shared memory.
    CYCLONEDDS_URI=file://$PWD/config/interop/cyclonedds.xml  your_cyclone_program
  How the two find each other: Fast DDS's default profile sends its participant announcements
  (SPDP) to 127.0.0.1 on the well-known unicast ports of participant indices 0..63 (port
  7410 + 250 domain + 2 index; maxInitialPeersRange 64) and listens on the port of its own index.
  Cyclone must therefore (1) take a participant index in that range and listen on its port
  (ParticipantIndex auto: the first free one), and (2) announce itself to the same ports of
  127.0.0.1 (Peers, probed up to MaxAutoParticipantIndex). The loopback interface is used although
  it has no MULTICAST flag (multicast="true" lets Cyclone accept it), with multicast itself off.
  Types: the unmodified idl/auv_msgs.idl through Cyclone's idlc; every type is @final, which both
  vendors put on the wire as XCDR1. Readers join the DDS partition of the vehicle (vehicle_1, or
  the wildcard vehicle_*). With the network profile (auv_participant_network: multicast discovery
  on every interface) use Cyclone's defaults on that interface instead.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
