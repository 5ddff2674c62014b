<?xml version="1.0" encoding="UTF-8"?>
<!--
  config/dds/fastdds_localhost.xml without shared memory (a test keeps the two the same otherwise), for the
  nodes that run real-time (realtime_priority > 0: the camera loop's sim_node, camera_emulator, pose_tracker,
  mocap_tracker), which scripts/lib/stack.sh's stack_realtime starts with it. Fast DDS' shared-memory transport
  takes locks shared between processes; a real-time writer waiting for one held by a normal-priority process
  waits for everything that preempts that one (priority inversion): with shared memory the real-time camera
  loop stalled 289-374 ms in 7 of 8 runs of 30 s (load 2.7-5.4), without it in none of 4 (longest 27-62 ms;
  alternated at the same load 2.7-2.9: 341 and 297 ms against 29 and 30 ms; docs/pose_tracking.md).
  Peers that have shared memory talk to these nodes over UDP on 127.0.0.1.
  scripts/ros_env.sh loads it through FASTDDS_DEFAULT_PROFILES_FILE. To reach robots on a real network,
  set FOOTPAD_DDS=network before sourcing scripts/ros_env.sh (see README, "DDS").
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>loopback_udpv4</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Unicast discovery probes only this many participant ids per peer; a fleet stack has dozens. -->
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="footpad_localhost_realtime" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>loopback_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
