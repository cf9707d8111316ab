<?xml version="1.0" encoding="UTF-8" ?>
<!-- OPT-IN deployment profile for a vehicle network of two computers, filled in for RoadCast's own
     test hosts (tests/integration/two_hosts_test.sh): host A at 10.77.0.1, which also runs the
     Fast DDS Discovery Server (fast-discovery-server -i 0 -l 10.77.0.1 -p 11811 -b: with its
     backup, a restarted server still knows everyone; docs/hosts.md, "More than one host"), and host B at
     10.77.0.2, joined by one link. Every program on either host loads this same file (an address
     whitelisted that a host does not have is ignored there).
     On a real vehicle: put each computer's address on the vehicle network in interfaceWhiteList
     and the server's address (and port) in discoveryServersList; a second server for redundancy
     is a second RemoteServer (run with its own -i). Nothing is multicast: each participant is a
     discovery CLIENT that meets the others through the server, then talks to them directly, so
     matched endpoints keep their data flowing while the server is down or restarting. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_udp_vehicle</transport_id>
        <type>UDPv4</type>
        <!-- 127.0.0.1 beside the link's addresses: Fast DDS sends to a participant on its own host
             at 127.0.0.1 (the server answers its host's clients there), so a host's programs must
             listen on loopback too. -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
          <address>10.77.0.1</address>
          <address>10.77.0.2</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="roadcast_participant">
      <rtps>
        <!-- UDP alone, as the loopback profile (roadcast-loopback.xml says why); roadcast-shm.xml
             shows the shared-memory transport to add for throughput between one host's programs. -->
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_udp_vehicle</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <!-- The prefix fast-discovery-server -i 0 takes. -->
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>10.77.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- How often a client calls on a server it has not met yet (Fast DDS's default
                 0.45 s): a program started before the server meets it sooner. -->
            <clientAnnouncementPeriod>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </clientAnnouncementPeriod>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>100000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator/>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
