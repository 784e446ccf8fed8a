<?xml version="1.0" encoding="UTF-8"?>
<!--
  afford's default discovery, written out: this host only (shared memory + UDP on 127.0.0.1).
  The runtime uses exactly this when no profile is loaded, so loading this file changes nothing;
  it is the template to start from. Domain: ROS_DOMAIN_ID.
    export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/fastdds_localhost.xml
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>afford_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>afford_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="afford_participant">
      <rtps>
        <userTransports>
          <transport_id>afford_shm</transport_id>
          <transport_id>afford_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
