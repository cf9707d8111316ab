<?xml version="1.0" encoding="UTF-8" ?>
<!-- RoadCast's default DDS profile: loopback only. Every RoadCast program loads it explicitly and
     stops if it cannot (Fast DDS would otherwise fall back to defaults that multicast out of the
     network interface). Transports: UDPv4 bound to 127.0.0.1 plus shared memory; discovery by
     unicast to 127.0.0.1 only. Buffers tuned per ../shared/DDS-NOTES.md. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <!-- The default (4) finds only ~5 participants per host by unicast discovery. -->
        <maxInitialPeersRange>20</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>roadcast_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
        <maxInitialPeersRange>20</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="roadcast_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_shm</transport_id>
          <transport_id>roadcast_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator/>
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
