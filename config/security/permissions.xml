<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS-Security permissions of the AUV system: each process may publish and subscribe only the
     topics of its interface (least privilege); every process reports on auv/event and auv/counters,
     which the recorder reads (and the plant at start-up: the recorder's last tick written tells
     a restarted plant that a flight is in progress); every rule is for the vehicle partitions vehicle_* (each vehicle's
     processes publish and subscribe in the partition vehicle_<id>); the vehicle sides (plant, bridge) also read auv/state and
     auv/heading_ref at start-up, to see whether a flight of their vehicle is already in progress. Subjects are the RFC 2253 form of the certificates
     that scripts/make_security.sh issues ("/O=AUV pipeline tracker/CN=<process>").
     scripts/make_security.sh signs this file with the CA (S/MIME) into permissions.p7s. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="auv_plant">
      <subject_name>CN=auv_plant,O=AUV pipeline tracker</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>auv/state</topic><topic>auv/target</topic><topic>auv/event</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></publish>
        <subscribe><topics><topic>auv/rudder</topic><topic>auv/state</topic><topic>auv/heading_ref</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <grant name="auv_bridge">
      <subject_name>CN=auv_bridge,O=AUV pipeline tracker</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>auv/state</topic><topic>auv/target</topic><topic>auv/event</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></publish>
        <subscribe><topics><topic>auv/rudder</topic><topic>auv/state</topic><topic>auv/heading_ref</topic></topics><partitions><partition>vehicle_*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <grant name="auv_guidance">
      <subject_name>CN=auv_guidance,O=AUV pipeline tracker</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>auv/heading_ref</topic><topic>auv/event</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></publish>
        <subscribe><topics><topic>auv/state</topic><topic>auv/target</topic></topics><partitions><partition>vehicle_*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <grant name="auv_mpc">
      <subject_name>CN=auv_mpc,O=AUV pipeline tracker</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>auv/rudder</topic><topic>auv/event</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></publish>
        <subscribe><topics><topic>auv/state</topic><topic>auv/heading_ref</topic></topics><partitions><partition>vehicle_*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <grant name="auv_recorder">
      <subject_name>CN=auv_recorder,O=AUV pipeline tracker</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>auv/event</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></publish>
        <subscribe><topics><topic>auv/state</topic><topic>auv/target</topic><topic>auv/heading_ref</topic><topic>auv/rudder</topic><topic>auv/event</topic><topic>auv/counters</topic></topics><partitions><partition>vehicle_*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
