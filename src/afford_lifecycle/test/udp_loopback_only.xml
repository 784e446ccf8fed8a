<?xml version="1.0" encoding="UTF-8"?>
<!--
  UDP on 127.0.0.1 only, no shared memory: the profile of the managed node that the manager test
  kills with SIGKILL and starts again. Fast DDS 2.9's shared-memory transport does not recover a
  port whose process died without closing it: the new process reuses the dead one's port and
  the peers' writes to it are partly lost (eProsima/Fast-DDS issues 5053 and 2811, the fix
  proposed in pull request 4737), which made the respawn test fail 2 runs in 25 here and 0 in
  25 over UDP. The test is about the manager, not that defect.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="udp_loopback_only" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
