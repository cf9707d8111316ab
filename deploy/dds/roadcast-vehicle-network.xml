<?xml version="1.0" encoding="UTF-8" ?>
<!-- OPT-IN deployment profile for a real vehicle network: UDPv4 on the vehicle's interface plus
     shared memory, discovery by unicast to the listed peers (no multicast). Never the default:
     edit VEHICLE_INTERFACE_ADDRESS and the peers for your vehicle, then name the file with the
     programs' dds-profile option (or ROADCAST_DDS_PROFILE). Left as
     is, the placeholders do not parse as addresses and the program stops. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_udp_vehicle</transport_id>
        <type>UDPv4</type>
        <!-- 127.0.0.1 beside the host's own address: Fast DDS sends to a participant on its own
             host at 127.0.0.1, so a host's programs must listen on loopback too. -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
          <address>VEHICLE_INTERFACE_ADDRESS</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>20</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>roadcast_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
        <!-- A restarted participant is reached again sooner (roadcast-shm.xml says how much). -->
        <healthy_check_timeout_ms>100</healthy_check_timeout_ms>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="roadcast_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_shm</transport_id>
          <transport_id>roadcast_udp_vehicle</transport_id>
        </userTransports>
        <builtin>
          <!-- As on loopback: announcements every 0.1 s let a restarted participant find the others
               within half a second (Fast DDS's default, 3 s, cost restarts up to 3 s). Lengthen it
               on a large network if the discovery traffic matters more. -->
          <discovery_config>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>100000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator/>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <!-- This host's own programs, then one locator per other host of the vehicle network
                 that runs RoadCast or its consumers. -->
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
            <locator>
              <udpv4>
                <address>PEER_HOST_ADDRESS</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
