<?xml version="1.0" encoding="UTF-8" ?>
<!-- RoadCast's default DDS profile: loopback only. Every RoadCast program loads it explicitly and
     stops if it cannot (Fast DDS would otherwise fall back to defaults that multicast out of the
     network interface). Transport: UDPv4 bound to 127.0.0.1; discovery by unicast to 127.0.0.1
     only. Buffers tuned as docs/topics.md ("DDS profiles") says.
     No shared memory here, on purpose: a participant restarted after kill -9 reuses its
     predecessor's shared-memory port, and the others took 1.6 to 2.1 s (0.7 to 0.9 s with a
     100 ms port health check) to reach it again, against 0.06 to 0.26 s over UDP (faults_test);
     latency at 10 Hz is the same (load test, p50 7.7 vs 8.5 ms at 270 agents) and the Lyft
     scene still runs at 200 frames/s through every stage. roadcast-shm.xml keeps shared memory
     for throughput beyond that. -->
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
    </transport_descriptors>

    <participant profile_name="roadcast_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <!-- Discovery fast enough for restarts: a running participant answers a new one's first
               announcement at once, but that answer can come before the newcomer listens (most
               often on a busy machine), and then the newcomer learns of it only from its next
               periodic announcement: every 3 s by Fast DDS's default, so restarts lost their first
               1.6 to 2.9 s. Every 0.1 s here: a new participant has its first sample within 0.5 s
               (health_test's Discovery cases), at a few hundred bytes per peer and announcement. -->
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
