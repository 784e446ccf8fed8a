#include "participant_qos.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/RTPSParticipantAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/TCPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/TCPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPFinder.h>
#include <fastrtps/utils/IPLocator.h>

namespace afford::runtime {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::rtps::IPFinder;
using eprosima::fastrtps::rtps::IPLocator;

namespace {

constexpr const char* kProfile = "afford_participant";
constexpr size_t kMaxPeerLength = 255;  // rcl's RMW_DISCOVERY_OPTIONS_STATIC_PEERS_MAX_LENGTH - 1

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool has_afford_profile() {
  dds::DomainParticipantQos q;
  return dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(kProfile, q) ==
         ReturnCode_t::RETCODE_OK;
}

void load_profile_file(const ProfileFile& f) {
  const std::string where = "Fast DDS profile file '" + f.path + "' (named by " + f.named_by + ")";
  std::error_code ec;
  if (!std::filesystem::exists(f.path, ec)) throw std::runtime_error(where + " does not exist");
  if (!std::filesystem::is_regular_file(f.path, ec)) throw std::runtime_error(where + " is not a file");
  if (!std::ifstream(f.path).good()) throw std::runtime_error(where + " cannot be read");
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(f.path) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(where + " is not valid Fast DDS XML (Fast DDS's XMLPARSER error says where)");
  }
}

// afford's two transport sets: this host only (the built-in default, config/fastdds_localhost.xml
// written out) or every interface (config/fastdds_network.xml). Shared memory in both: 8 MiB
// segments leave room for a few RGB-D frames in flight.
void use_transports(dds::DomainParticipantQos& q, bool every_interface) {
  q.transport().use_builtin_transports = false;
  q.transport().user_transports.clear();
  auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
  shm->segment_size(8 * 1024 * 1024);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  if (!every_interface) udp->interfaceWhiteList.emplace_back("127.0.0.1");
  q.transport().user_transports.push_back(shm);
  q.transport().user_transports.push_back(udp);
}

rtps::Locator_t ipv4_locator(const std::string& address) {
  rtps::Locator_t l;  // UDPv4, port 0: Fast DDS tries every participant's well-known port
  IPLocator::setIPv4(l, address);
  return l;
}

// rmw_fastrtps resolves each peer and takes its first IPv4 address.
rtps::Locator_t resolve_peer(const std::string& peer) {
  const auto found = IPLocator::resolveNameDNS(peer).first;
  if (found.empty()) {
    throw std::invalid_argument("ROS_STATIC_PEERS: '" + peer + "' does not resolve to an IPv4 address");
  }
  return ipv4_locator(*found.begin());
}

// rmw_fastrtps's LOCALHOST rule: no multicast listening (a unicast locator stops Fast DDS from
// adding its default multicast one); announcements to the peers, then to 127.0.0.1.
void unicast_discovery_to(dds::DomainParticipantQos& q, const std::vector<rtps::Locator_t>& peers) {
  auto& b = q.wire_protocol().builtin;
  b.metatrafficMulticastLocatorList.clear();
  b.metatrafficUnicastLocatorList.push_back(rtps::Locator_t());
  for (const auto& p : peers) b.initialPeersList.push_back(p);
  b.initialPeersList.push_back(ipv4_locator("127.0.0.1"));
}

std::vector<std::string> local_ipv4() {
  std::vector<IPFinder::info_IP> ips;
  IPFinder::getIPs(&ips, true);
  std::vector<std::string> out;
  for (const auto& ip : ips) {
    if (ip.type == IPFinder::IP4 || ip.type == IPFinder::IP4_LOCAL) out.push_back(ip.name);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string on_interfaces(const char* kind, const std::vector<std::string>& white_list) {
  if (!white_list.empty()) return std::string(kind) + " on " + join(white_list, ", ");
  return std::string(kind) + " on every interface (" + join(local_ipv4(), ", ") + ")";
}

std::string locator_string(const rtps::Locator_t& l) {
  std::string s = IPLocator::ip_to_string(l);
  if (l.port != 0) s += ":" + std::to_string(l.port);
  return s;
}

}  // namespace

DiscoveryEnvironment read_discovery_environment(const GetEnv& getenv) {
  auto value = [&](const char* name) -> std::string {
    const char* v = getenv(name);
    return v ? v : "";
  };
  DiscoveryEnvironment env;
  if (const std::string f = value("FASTRTPS_DEFAULT_PROFILES_FILE"); !f.empty()) {
    env.profile_files.push_back({f, "FASTRTPS_DEFAULT_PROFILES_FILE"});
  }
  std::error_code ec;
  if (value("SKIP_DEFAULT_XML_FILE") != "1" &&
      std::filesystem::exists("DEFAULT_FASTRTPS_PROFILES.xml", ec)) {
    env.profile_files.push_back(
        {"DEFAULT_FASTRTPS_PROFILES.xml", "its presence in the working folder " +
                                              std::filesystem::current_path(ec).string()});
  }
  env.localhost_only = value("ROS_LOCALHOST_ONLY") == "1";  // rcl: "1" enables, anything else not
  const std::string range = value("ROS_AUTOMATIC_DISCOVERY_RANGE");
  if (range == "OFF") {
    env.range = DiscoveryRange::Off;
  } else if (range == "LOCALHOST") {
    env.range = DiscoveryRange::Localhost;
  } else if (range == "SUBNET") {
    env.range = DiscoveryRange::Subnet;
  } else if (range == "SYSTEM_DEFAULT") {
    env.range = DiscoveryRange::SystemDefault;
  } else if (!range.empty()) {
    throw std::invalid_argument("ROS_AUTOMATIC_DISCOVERY_RANGE='" + range +
                                "' is not OFF, LOCALHOST, SUBNET or SYSTEM_DEFAULT");
  }
  const std::string peers = value("ROS_STATIC_PEERS");
  size_t start = 0;
  while (start <= peers.size()) {
    const size_t end = std::min(peers.find(';', start), peers.size());
    const std::string peer = trim(peers.substr(start, end - start));
    if (peer.size() > kMaxPeerLength) {
      throw std::invalid_argument("ROS_STATIC_PEERS: '" + peer + "' is longer than " +
                                  std::to_string(kMaxPeerLength) + " characters");
    }
    if (!peer.empty()) env.static_peers.push_back(peer);
    start = end + 1;
  }
  return env;
}

ParticipantQosChoice choose_participant_qos(const DiscoveryEnvironment& env) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  ParticipantQosChoice out;

  // Fast DDS's profiles are process-wide: remember which file gave ours, for later contexts.
  static std::mutex mutex;
  static std::string profile_origin;
  std::lock_guard<std::mutex> lock(mutex);

  // Fast DDS asks for a named profile only after load_profiles(), which create_participant()
  // would call too late for us: load the files first, ourselves, so that a missing or broken
  // file is an error that names it rather than a silent fall back to this host.
  std::string profile_from;
  if (has_afford_profile()) {
    profile_from = profile_origin.empty() ? "a file this program loaded" : profile_origin;
  }
  for (const auto& f : env.profile_files) {
    load_profile_file(f);
    if (profile_from.empty() && has_afford_profile()) profile_from = profile_origin = f.path;
  }
  factory->load_profiles();  // Fast DDS's own step (the files above are parsed once only)

  bool built_in = false;
  if (!profile_from.empty()) {
    factory->get_participant_qos_from_profile(kProfile, out.qos);
    out.source = std::string("profile '") + kProfile + "' from " + profile_from;
  } else if (!(factory->get_default_participant_qos() == dds::PARTICIPANT_QOS_DEFAULT)) {
    out.qos = factory->get_default_participant_qos();
    std::vector<std::string> files;
    for (const auto& f : env.profile_files) files.push_back(f.path);
    out.source = "the default participant profile (is_default_profile) of " +
                 (files.empty() ? std::string("a file this program loaded") : join(files, ", "));
  } else {
    built_in = true;
    out.qos = dds::PARTICIPANT_QOS_DEFAULT;
    use_transports(out.qos, false);
    out.source = "built-in (this host only; FASTRTPS_DEFAULT_PROFILES_FILE=config/fastdds_network.xml "
                 "opens it to the network)";
  }

  auto& builtin = out.qos.wire_protocol().builtin;
  auto resolved_peers = [&] {
    std::vector<rtps::Locator_t> out;
    for (const auto& p : env.static_peers) out.push_back(resolve_peer(p));
    return out;
  };
  auto add_peers = [&] {
    for (const auto& l : resolved_peers()) builtin.initialPeersList.push_back(l);
  };
  const std::string peers = join(env.static_peers, ", ");

  if (env.localhost_only) {
    // Humble's rmw_fastrtps: UDPv4 on 127.0.0.1 and shared memory, whatever the profile said.
    // (It appends them to the profile's transports; replacing them is what "only" means.)
    use_transports(out.qos, false);
    out.applied.push_back("ROS_LOCALHOST_ONLY=1: shared memory and UDPv4 on 127.0.0.1 only");
    if (env.range || !env.static_peers.empty()) {
      out.warnings.push_back(
          "ROS_LOCALHOST_ONLY=1 wins: ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS are ignored");
    }
    return out;
  }
  if (!env.range) {
    if (!env.static_peers.empty()) {
      if (built_in) {
        use_transports(out.qos, true);
        unicast_discovery_to(out.qos, resolved_peers());
        out.applied.push_back("ROS_STATIC_PEERS=" + peers +
                              ": UDPv4 on every interface, announced to the peers and 127.0.0.1 only");
      } else {
        add_peers();
        out.applied.push_back("ROS_STATIC_PEERS=" + peers + ": added to the profile's initial peers");
      }
    }
    return out;
  }
  switch (*env.range) {
    case DiscoveryRange::Off:
      builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::NONE;
      out.applied.push_back("ROS_AUTOMATIC_DISCOVERY_RANGE=OFF: no discovery");
      if (!env.static_peers.empty()) {
        out.warnings.push_back("ROS_AUTOMATIC_DISCOVERY_RANGE=OFF: ROS_STATIC_PEERS is ignored");
      }
      break;
    case DiscoveryRange::Localhost:
      if (built_in && !env.static_peers.empty()) use_transports(out.qos, true);
      unicast_discovery_to(out.qos, resolved_peers());
      out.applied.push_back(std::string("ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: no multicast, ") +
                            "announced to " + (peers.empty() ? "" : peers + " and ") + "127.0.0.1");
      break;
    case DiscoveryRange::Subnet:
      if (built_in) use_transports(out.qos, true);
      add_peers();
      out.applied.push_back(std::string("ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET: ") +
                            (built_in ? "UDPv4 on every interface, multicast discovery" : "profile kept") +
                            (peers.empty() ? "" : ", initial peers " + peers));
      break;
    case DiscoveryRange::SystemDefault:
      out.applied.push_back("ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT: left as the profile says");
      if (!env.static_peers.empty()) {
        out.warnings.push_back("ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT: ROS_STATIC_PEERS is ignored");
      }
      break;
  }
  return out;
}

std::string describe_network(const dds::DomainParticipantQos& qos, int domain_id) {
  namespace ft = eprosima::fastdds::rtps;
  std::vector<std::string> transports;
  if (qos.transport().use_builtin_transports) {
    transports.push_back(on_interfaces("UDPv4", {}));
    transports.push_back("shared memory");
  }
  for (const auto& t : qos.transport().user_transports) {
    if (auto u4 = std::dynamic_pointer_cast<ft::UDPv4TransportDescriptor>(t)) {
      transports.push_back(on_interfaces("UDPv4", u4->interfaceWhiteList));
    } else if (auto u6 = std::dynamic_pointer_cast<ft::UDPv6TransportDescriptor>(t)) {
      transports.push_back(on_interfaces("UDPv6", u6->interfaceWhiteList));
    } else if (auto t4 = std::dynamic_pointer_cast<ft::TCPv4TransportDescriptor>(t)) {
      transports.push_back(on_interfaces("TCPv4", t4->interfaceWhiteList));
    } else if (auto t6 = std::dynamic_pointer_cast<ft::TCPv6TransportDescriptor>(t)) {
      transports.push_back(on_interfaces("TCPv6", t6->interfaceWhiteList));
    } else if (std::dynamic_pointer_cast<ft::SharedMemTransportDescriptor>(t)) {
      transports.push_back("shared memory");
    } else {
      transports.push_back("a custom transport");
    }
  }
  std::string out = "listens on " + (transports.empty() ? std::string("nothing") : join(transports, " + "));

  const auto& b = qos.wire_protocol().builtin;
  using P = rtps::DiscoveryProtocol_t;
  switch (b.discovery_config.discoveryProtocol) {
    case P::NONE: return out + "; discovery: off";
    case P::SIMPLE: break;
    default: return out + "; discovery: Fast DDS discovery server (see the profile)";
  }
  std::vector<std::string> multicast;
  if (b.metatrafficMulticastLocatorList.empty() && b.metatrafficUnicastLocatorList.empty()) {
    multicast.push_back("239.255.0.1:" + std::to_string(qos.wire_protocol().port.getMulticastPort(
                                             static_cast<uint32_t>(domain_id))));
  } else {
    for (const auto& l : b.metatrafficMulticastLocatorList) multicast.push_back(locator_string(l));
  }
  std::vector<std::string> peers;
  for (const auto& l : b.initialPeersList) peers.push_back(locator_string(l));
  out += "; discovery: " + (multicast.empty() ? std::string("no multicast") : "multicast " + join(multicast, ", "));
  out += peers.empty() ? "" : ", announced to " + join(peers, ", ");
  return out;
}

}  // namespace afford::runtime
