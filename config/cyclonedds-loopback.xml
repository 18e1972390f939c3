<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on this machine only: the loopback interface, no multicast, the one peer
     127.0.0.1 (discovery then probes the ports of participant indices 0..MaxAutoParticipantIndex
     there). Tests and make test use it; docs/distributed.md has the config for several machines. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
