<?xml version="1.0" encoding="UTF-8"?>
<!--
  The one setting that opens afford's discovery to the robot network:
    export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/fastdds_network.xml
  Participants then discover and talk over UDP multicast/unicast on every interface (plus shared
  memory between processes on the same host), like a stock ROS 2 node with Fast DDS. Keep
  ROS_DOMAIN_ID equal on every robot that should see each other. To restrict it to one NIC,
  add an <interfaceWhiteList> with that address to afford_udp_all; to reach robots where
  multicast is blocked, set ROS_STATIC_PEERS="host1;host2" (or list them under <initialPeersList>).
  Each participant logs at start-up which profile it uses and where it listens.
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
        <transport_id>afford_udp_all</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="afford_participant">
      <rtps>
        <userTransports>
          <transport_id>afford_shm</transport_id>
          <transport_id>afford_udp_all</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <!-- Example DDS QoS profiles a Publisher/Subscription can name with QoS::fastdds_profile. -->
    <data_writer profile_name="afford_reliable_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="afford_reliable_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
    </data_reader>
  </profiles>
</dds>
