<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile of the lab network's discovery server (lab_discovery_server loads it; FOOTPAD_DDS=lab,
  docs/lab_network.md). The server is a participant of ours in SERVER role: it listens with TLS on
  FOOTPAD_LAB_SERVER (address:port) and tells each node where the others are. Data does not pass through it.
  Transport and TLS settings match config/dds/fastdds_lab.xml (a test checks that they stay the same); only the
  port differs: the server listens on the fixed port every node dials.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lab_tls</transport_id>
        <type>TCPv4</type>
        <interfaceWhiteList>
          <address>${FOOTPAD_LAB_SERVER_ADDRESS}</address>
        </interfaceWhiteList>
        <listening_ports>
          <port>${FOOTPAD_LAB_SERVER_PORT}</port>
        </listening_ports>
        <enable_tcp_nodelay>true</enable_tcp_nodelay>
        <tls>
          <verify_file>${FOOTPAD_LAB_CERTS}/ca.pem</verify_file>
          <cert_chain_file>${FOOTPAD_LAB_CERTS}/host.pem</cert_chain_file>
          <private_key_file>${FOOTPAD_LAB_CERTS}/host.key</private_key_file>
          <verify_mode>
            <verify>VERIFY_PEER</verify>
          </verify_mode>
          <options>
            <option>DEFAULT_WORKAROUNDS</option>
            <option>NO_COMPRESSION</option>
            <option>NO_SSLV2</option>
            <option>NO_SSLV3</option>
            <option>NO_TLSV1</option>
            <option>NO_TLSV1_1</option>
          </options>
        </tls>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="footpad_lab_discovery_server" is_default_profile="true">
      <rtps>
        <!-- Fixed GUID prefix: the clients name their server by it (Fast DDS' default for server id 0). -->
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <userTransports>
          <transport_id>lab_tls</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <tcpv4>
                <address>${FOOTPAD_LAB_SERVER_ADDRESS}</address>
                <physical_port>${FOOTPAD_LAB_SERVER_PORT}</physical_port>
                <port>${FOOTPAD_LAB_SERVER_PORT}</port>
              </tcpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
