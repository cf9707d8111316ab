<?xml version="1.0" encoding="UTF-8" ?>
<!-- Shared memory only: every RoadCast process on one host, no UDP at all (not even on loopback).
     Discovery runs over shared memory too. Use: --dds-profile deploy/dds/roadcast-shm.xml or
     ROADCAST_DDS_PROFILE. Processes in other network namespaces still see each other (SHM ignores
     them): give parallel runs distinct domain ids. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="roadcast_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_shm</transport_id>
        </userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
