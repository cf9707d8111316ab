<?xml version="1.0" encoding="UTF-8" ?>
<!-- The Fast DDS Discovery Server's own transport, loopback only: what roadcast-discovery-server.service
     loads by default (fast-discovery-server -x), so that the server listens on 127.0.0.1 alone
     (without a whitelist Fast DDS binds its port on every address) and nothing it sends leaves
     this host. The clients reach it through a profile that names it (roadcast-two-hosts.xml).
     On a vehicle network (OPT-IN): copy this file, add the host's address on the vehicle network
     to interfaceWhiteList (keep 127.0.0.1: the server answers its own host's clients there), and
     name the copy as ROADCAST_DISCOVERY_PROFILE and that address as ROADCAST_DISCOVERY_ADDRESS in
     /etc/roadcast/roadcast.env. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_discovery_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="roadcast_discovery_server" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>roadcast_discovery_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
