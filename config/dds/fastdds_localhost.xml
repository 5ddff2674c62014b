<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile that keeps all of footpad_robot's DDS traffic on this machine: UDPv4 only on 127.0.0.1,
  discovery by unicast to 127.0.0.1 (no multicast), plus shared memory between local processes.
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
      <transport_descriptor>
        <transport_id>shared_memory</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="footpad_localhost_only" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>loopback_udpv4</transport_id>
          <transport_id>shared_memory</transport_id>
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
