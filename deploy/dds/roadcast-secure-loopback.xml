<?xml version="1.0" encoding="UTF-8" ?>
<!-- RoadCast's secure DDS profile: the loopback-only profile (roadcast-loopback.xml: UDPv4 bound
     to 127.0.0.1, unicast discovery to 127.0.0.1, no shared memory) with DDS Security's builtin
     plugins: PKI-DH authentication, Access-Permissions access control, AES-GCM-GMAC crypto. What
     each topic gets (signed or encrypted) is the keystore's governance, who may do what its
     permissions (roadcast-keystore, docs/security.md, "Security").
     The files are not named here: a program given a keystore (its keystore flag, or
     ROADCAST_KEYSTORE) checks its identity's certificate, key, governance and permissions and adds
     them to this profile itself; a profile that names them, or a keystore with a profile that lacks
     these plugins, stops the program at start. A keystore picks this profile unless the DDS profile
     flag or ROADCAST_DDS_PROFILE names another.
     Its participant profile has a name of its own (roadcast_secure_participant), so that one
     process can run a plain and a secured participant (the load test does), and a deployment's
     file may define both.
     Fast DDS turns data sharing off for secured endpoints; RoadCast's types are unbounded, so no
     profile of RoadCast shares data in the first place: security costs no zero-copy path here. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_secure_udp_loopback</transport_id>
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

    <participant profile_name="roadcast_secure_participant">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property>
              <name>dds.sec.auth.plugin</name>
              <value>builtin.PKI-DH</value>
            </property>
            <property>
              <name>dds.sec.access.plugin</name>
              <value>builtin.Access-Permissions</value>
            </property>
            <property>
              <name>dds.sec.crypto.plugin</name>
              <value>builtin.AES-GCM-GMAC</value>
            </property>
          </properties>
        </propertiesPolicy>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_secure_udp_loopback</transport_id>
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
