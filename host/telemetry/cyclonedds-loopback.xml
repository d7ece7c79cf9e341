<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback only: for the tests and for a publisher and its subscribers on one machine. Nothing leaves lo:
     no multicast; discovery by unicast to 127.0.0.1 over the participant indices 0-19 (at most 20 participants
     per domain on this machine). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>19</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
