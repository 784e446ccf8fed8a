// How a process's DomainParticipant is configured for discovery: Fast DDS XML profiles, loaded
// the way Fast DDS loads them, then the ROS 2 environment settings a user of another robot sets,
// applied as rmw_fastrtps applies them. Kept apart from Context so each rule has a unit test.
//
// Order (first that applies gives the base QoS):
//   1. participant profile "afford_participant" (from $FASTRTPS_DEFAULT_PROFILES_FILE,
//      ./DEFAULT_FASTRTPS_PROFILES.xml, or a file the program loaded itself);
//   2. a participant profile marked is_default_profile="true" in those files (rmw_fastrtps uses it);
//   3. built-in: this host only (shared memory + UDPv4 on 127.0.0.1).
// Then, on top:
//   ROS_LOCALHOST_ONLY=1 (Humble): transports become shared memory + UDPv4 on 127.0.0.1 whatever
//     the profile says; ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS are ignored (as rcl).
//   ROS_AUTOMATIC_DISCOVERY_RANGE (Jazzy): OFF no discovery at all; LOCALHOST no multicast,
//     unicast announcements to 127.0.0.1 and the static peers; SUBNET multicast on every interface
//     (the built-in base is opened to the network; a profile is left as it is); SYSTEM_DEFAULT the
//     base untouched. Unset: the base untouched (afford's default is this host, not the subnet).
//   ROS_STATIC_PEERS (Jazzy): ';'-separated hosts, added as initial peers under LOCALHOST, SUBNET
//     or an unset range. With the built-in base, UDPv4 is opened to every interface so the peers
//     can be reached, and announcements go to 127.0.0.1 and the peers only (LOCALHOST's rule).
#pragma once

#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace afford::runtime {

enum class DiscoveryRange { Off, Localhost, Subnet, SystemDefault };

// What the environment says about discovery.
struct ProfileFile {
  std::string path;
  std::string named_by;  // what pointed at it, for error messages
};
struct DiscoveryEnvironment {
  // $FASTRTPS_DEFAULT_PROFILES_FILE if set, then ./DEFAULT_FASTRTPS_PROFILES.xml if that file
  // exists and SKIP_DEFAULT_XML_FILE is not 1: the files Fast DDS itself would load.
  std::vector<ProfileFile> profile_files;
  bool localhost_only = false;                // ROS_LOCALHOST_ONLY=1
  std::optional<DiscoveryRange> range;        // ROS_AUTOMATIC_DISCOVERY_RANGE, unset when empty
  std::vector<std::string> static_peers;      // ROS_STATIC_PEERS, empty entries dropped
};

using GetEnv = std::function<const char*(const char*)>;

// Throws std::invalid_argument naming the variable when a value is not understood
// (ROS_AUTOMATIC_DISCOVERY_RANGE other than OFF/LOCALHOST/SUBNET/SYSTEM_DEFAULT, a static peer
// longer than 255 characters).
DiscoveryEnvironment read_discovery_environment(const GetEnv& getenv = [](const char* n) {
  return std::getenv(n);
});

struct ParticipantQosChoice {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  std::string source;                  // e.g. "profile 'afford_participant' from <file>"
  std::vector<std::string> applied;    // the environment settings that changed it, said why
  std::vector<std::string> warnings;   // settings that were ignored, and why
};

// Loads env.profile_files into Fast DDS's profile manager (std::runtime_error naming the file
// when it is missing, unreadable or not valid Fast DDS XML), then picks and adjusts the QoS as the
// file comment says. Static peers are resolved to IPv4 here (std::invalid_argument naming the
// peer when it does not resolve).
ParticipantQosChoice choose_participant_qos(const DiscoveryEnvironment& env);

// One line for the start-up log: the transports and the interfaces each listens on, and how
// discovery announces itself, e.g. "UDPv4 on every interface (10.0.0.2, 127.0.0.1) + shared
// memory; discovery: multicast 239.255.0.1:7400".
std::string describe_network(const eprosima::fastdds::dds::DomainParticipantQos& qos, int domain_id);

}  // namespace afford::runtime
