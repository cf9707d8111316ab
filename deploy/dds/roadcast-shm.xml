<?xml version="1.0" encoding="UTF-8" ?>
<!-- Shared memory only: every RoadCast process on one host, no UDP at all (not even on loopback).
     Discovery runs over shared memory too. For throughput (the replay sends 11,000 frames/s of 270
     agents over it, 3,200 over UDP loopback); a restart after kill -9 is slower to be reached
     again than with the default loopback profile (0.7 to 0.9 s against 0.06 to 0.26 s). Use: a program's dds-profile option, or
     ROADCAST_DDS_PROFILE, naming this file. Processes in other network namespaces still see each other (SHM ignores
     them): give parallel runs distinct domain ids. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadcast_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
        <!-- A restarted participant reuses its predecessor's port; the others find that out by a
             health check of this timeout (Fast DDS's default, 1000 ms, made a restart take 1.6 to
             2.1 s to be reached again; 100 ms, 0.7 to 0.9 s). -->
        <healthy_check_timeout_ms>100</healthy_check_timeout_ms>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="roadcast_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>roadcast_shm</transport_id>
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
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
