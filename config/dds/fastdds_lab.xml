<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile of the secured lab network (FOOTPAD_DDS=lab; docs/lab_network.md sets the hosts up).
  Every node is a discovery-server client: it finds the other nodes only through the lab's discovery server
  (lab_discovery_server, config/dds/fastdds_lab_server.xml) and talks to them over TCP with TLS, on this host's
  lab address only. No UDP, no multicast, no shared memory: every byte goes through TLS.

  Who may join: only hosts holding a certificate of the lab's CA. Fast DDS 2.14 checks the certificate of the
  side it connects to (verify_mode below) but never asks the side that connects to it for one; the OpenSSL
  configuration that scripts/ros_env.sh loads with this profile (config/dds/openssl_lab.cnf, OPENSSL_CONF)
  makes every accepted TLS connection require a certificate of the lab's CA as well. Without it this profile
  encrypts, but anyone who connects is let in.

  ${...} are environment variables, substituted by Fast DDS when it reads the file; scripts/ros_env.sh sets
  them from FOOTPAD_LAB_CERTS, FOOTPAD_LAB_SERVER and FOOTPAD_LAB_ADDRESS.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lab_tls</transport_id>
        <type>TCPv4</type>
        <interfaceWhiteList>
          <address>${FOOTPAD_LAB_ADDRESS}</address>
        </interfaceWhiteList>
        <!-- 0: each process listens on a free port of its own (announced through the discovery server). -->
        <listening_ports>
          <port>0</port>
        </listening_ports>
        <!-- Small messages (cmd_vel, drive_command) leave at once instead of waiting for Nagle's timer. -->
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
    <participant profile_name="footpad_lab_node" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>lab_tls</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- SUPER_CLIENT: the server sends every participant's endpoints, not only the matching ones, so
                 graph queries (ros2 topic list, count_publishers) see the whole lab as on a plain network. -->
            <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
            <discoveryServersList>
              <!-- The prefix is the server's GUID prefix, fixed in fastdds_lab_server.xml. -->
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <tcpv4>
                      <address>${FOOTPAD_LAB_SERVER_ADDRESS}</address>
                      <physical_port>${FOOTPAD_LAB_SERVER_PORT}</physical_port>
                      <port>${FOOTPAD_LAB_SERVER_PORT}</port>
                    </tcpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
