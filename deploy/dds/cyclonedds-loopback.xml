<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS on loopback only, for consumers built with Cyclone (CYCLONEDDS_URI=file://...).
     Cyclone also multicasts out of the network interface by default (docs/topics.md, "DDS profiles"). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
