// Which participant QoS a Context gets from the environment alone: FASTRTPS_DEFAULT_PROFILES_FILE
// and ./DEFAULT_FASTRTPS_PROFILES.xml (never loaded explicitly here), broken or missing files,
// ROS_LOCALHOST_ONLY, ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_STATIC_PEERS, and the start-up log line.
//
// Fast DDS loads its default profiles once per process and keeps every profile it parsed, so each
// case runs in a forked child of a parent that never touches Fast DDS.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "../src/participant_qos.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastdds::rtps;
namespace fs = std::filesystem;

namespace {

constexpr int kDomain = 109;
const std::string kNetworkXml = std::string(AFFORD_CONFIG_DIR) + "/fastdds_network.xml";

struct ChildResult {
  bool passed = false;
  std::string failure;  // what the child said went wrong
  std::string log;      // its stderr
};

// Runs `body` in a forked child with `env` set (empty value: unset) and the working folder
// `cwd` (empty: unchanged). `body` returns "" when its checks hold, else what failed.
ChildResult in_child(const std::map<std::string, std::string>& env,
                     const std::function<std::string()>& body, const std::string& cwd = "") {
  const std::string log = (fs::temp_directory_path() / ("afford_pqos_" + std::to_string(getpid()) + ".log")).string();
  int fds[2];
  if (pipe(fds) != 0) return {false, "pipe failed", ""};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const int err = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, STDERR_FILENO);
    for (const char* v : {"FASTRTPS_DEFAULT_PROFILES_FILE", "ROS_LOCALHOST_ONLY",
                          "ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_STATIC_PEERS", "SKIP_DEFAULT_XML_FILE"}) {
      unsetenv(v);
    }
    for (const auto& [k, v] : env) {
      if (v.empty()) unsetenv(k.c_str()); else setenv(k.c_str(), v.c_str(), 1);
    }
    std::string failure;
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) failure = "cannot enter " + cwd;
    if (failure.empty()) {
      try {
        failure = body();
      } catch (const std::exception& e) {
        failure = std::string("exception: ") + e.what();
      }
    }
    if (write(fds[1], failure.data(), failure.size()) < 0) _exit(3);
    _exit(failure.empty() ? 0 : 1);
  }
  close(fds[1]);
  ChildResult r;
  char buf[4096];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) r.failure.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.passed = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!WIFEXITED(status)) r.failure += " (child died with signal " + std::to_string(WTERMSIG(status)) + ")";
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.log = ss.str();
  std::remove(log.c_str());
  return r;
}

#define EXPECT_CHILD_PASSES(r) EXPECT_TRUE((r).passed) << (r).failure << "\n--- child's stderr:\n" << (r).log

std::shared_ptr<Context> context() {
  Context::Options o;
  o.domain_id = kDomain;
  return Context::create(o);
}

// The UDPv4 transports of a live participant: their white lists ("" when open to every interface).
std::vector<std::string> udp_white_lists(const fdds::DomainParticipantQos& q) {
  std::vector<std::string> out;
  if (q.transport().use_builtin_transports) out.push_back("");
  for (const auto& t : q.transport().user_transports) {
    if (auto u = std::dynamic_pointer_cast<frtps::UDPv4TransportDescriptor>(t)) {
      std::string w;
      for (const auto& a : u->interfaceWhiteList) w += (w.empty() ? "" : ",") + a;
      out.push_back(w);
    }
  }
  return out;
}

std::string expect_udp(const std::shared_ptr<Context>& ctx, const std::string& white_list) {
  const auto lists = udp_white_lists(ctx->participant()->get_qos());
  if (lists.size() != 1 || lists[0] != white_list) {
    std::string got;
    for (const auto& l : lists) got += "[" + l + "]";
    return "UDPv4 white lists " + got + ", expected [" + white_list + "]";
  }
  return "";
}

std::vector<std::string> initial_peers(const fdds::DomainParticipantQos& q) {
  std::vector<std::string> out;
  for (const auto& l : q.wire_protocol().builtin.initialPeersList) {
    out.push_back(eprosima::fastrtps::rtps::IPLocator::ip_to_string(l));
  }
  return out;
}

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("afford_pqos_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

}  // namespace

TEST(ParticipantQos, WithoutSettingsTheParticipantStaysOnThisHost) {
  auto r = in_child({}, [] { return expect_udp(context(), "127.0.0.1"); });
  EXPECT_CHILD_PASSES(r);
  EXPECT_NE(r.log.find("built-in (this host only"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("UDPv4 on 127.0.0.1"), std::string::npos) << r.log;
}

TEST(ParticipantQos, TheVariableAloneOpensTheNetworkAndTheLogSaysSo) {
  auto r = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", kNetworkXml}}, [] {
    auto ctx = context();
    const auto q = ctx->participant()->get_qos();
    bool shm = false;
    for (const auto& t : q.transport().user_transports) {
      shm |= std::dynamic_pointer_cast<frtps::SharedMemTransportDescriptor>(t) != nullptr;
    }
    if (!shm) return std::string("no shared-memory transport");
    if (auto e = expect_udp(ctx, ""); !e.empty()) return e;
    return expect_udp(context(), "");  // a second context of the process: same profile
  });
  EXPECT_CHILD_PASSES(r);
  // One line per participant: which profile, from which file, and where it listens.
  const std::string from = "profile 'afford_participant' from " + kNetworkXml + ";";
  size_t lines = 0;
  for (size_t at = r.log.find(from); at != std::string::npos; at = r.log.find(from, at + 1)) ++lines;
  EXPECT_EQ(lines, 2u) << "two contexts, two lines naming the file:\n" << r.log;
  EXPECT_NE(r.log.find("listens on shared memory + UDPv4 on every interface ("), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("discovery: multicast 239.255.0.1:" + std::to_string(7400 + 250 * kDomain)),
            std::string::npos) << r.log;
}

TEST(ParticipantQos, DefaultProfilesFileInTheWorkingFolderIsLoaded) {
  std::ifstream in(kNetworkXml);
  std::stringstream xml;
  xml << in.rdbuf();
  const fs::path dir = fs::path(write_file("DEFAULT_FASTRTPS_PROFILES.xml", xml.str())).parent_path();
  auto r = in_child({}, [] { return expect_udp(context(), ""); }, dir.string());
  EXPECT_CHILD_PASSES(r);
  EXPECT_NE(r.log.find("profile 'afford_participant' from DEFAULT_FASTRTPS_PROFILES.xml"), std::string::npos) << r.log;
  // SKIP_DEFAULT_XML_FILE=1 tells Fast DDS (and us) to leave it alone.
  auto skipped = in_child({{"SKIP_DEFAULT_XML_FILE", "1"}}, [] { return expect_udp(context(), "127.0.0.1"); },
                          dir.string());
  EXPECT_CHILD_PASSES(skipped);
  fs::remove_all(dir);
}

TEST(ParticipantQos, AMissingProfilesFileIsAnErrorThatNamesIt) {
  const std::string missing = "/nonexistent/afford/profiles.xml";
  auto r = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", missing}}, [&] {
    try {
      context();
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (what.find(missing) != std::string::npos && what.find("does not exist") != std::string::npos &&
          what.find("FASTRTPS_DEFAULT_PROFILES_FILE") != std::string::npos) {
        return std::string();
      }
      return "error does not name the file and the variable: " + what;
    }
    return std::string("a context was made (silent fall back)");
  });
  EXPECT_CHILD_PASSES(r);
}

TEST(ParticipantQos, ProfilesXmlThatDoesNotParseIsAnErrorThatNamesIt) {
  const std::string broken = write_file("broken.xml", "<dds><profiles><participant profile_name=\"x\">");
  const std::string bad_element = write_file(
      "bad_element.xml",
      "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>"
      "<participant profile_name=\"afford_participant\"><rtps><noSuchElement/></rtps></participant>"
      "</profiles></dds>");
  for (const auto& file : {broken, bad_element}) {
    auto r = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", file}}, [&] {
      try {
        context();
      } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        if (what.find(file) != std::string::npos && what.find("not valid") != std::string::npos) return std::string();
        return "error does not name the file: " + what;
      }
      return std::string("a context was made (silent fall back)");
    });
    EXPECT_CHILD_PASSES(r) << file;
  }
  fs::remove_all(fs::path(broken).parent_path());
}

TEST(ParticipantQos, AFileWithADefaultParticipantProfileIsHonouredAsRmwFastrtpsDoes) {
  const std::string file = write_file(
      "default_profile.xml",
      "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>"
      "<transport_descriptors><transport_descriptor><transport_id>udp_lo</transport_id><type>UDPv4</type>"
      "<interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList></transport_descriptor>"
      "</transport_descriptors>"
      "<participant profile_name=\"theirs\" is_default_profile=\"true\"><rtps>"
      "<userTransports><transport_id>udp_lo</transport_id></userTransports>"
      "<useBuiltinTransports>false</useBuiltinTransports>"
      "<builtin><initialPeersList><locator><udpv4><address>127.0.0.1</address></udpv4></locator>"
      "</initialPeersList></builtin></rtps></participant></profiles></dds>");
  auto r = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", file}}, [] {
    auto ctx = context();
    const auto q = ctx->participant()->get_qos();
    if (q.transport().user_transports.size() != 1) return std::string("not the file's single transport");
    return expect_udp(ctx, "127.0.0.1");
  });
  EXPECT_CHILD_PASSES(r);
  EXPECT_NE(r.log.find("the default participant profile (is_default_profile) of " + file), std::string::npos) << r.log;
  fs::remove_all(fs::path(file).parent_path());
}

TEST(ParticipantQos, RosLocalhostOnlyKeepsANetworkProfileOnThisHost) {
  auto r = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", kNetworkXml}, {"ROS_LOCALHOST_ONLY", "1"},
                     {"ROS_STATIC_PEERS", "10.1.2.3"}},
                    [] {
                      auto ctx = context();
                      if (!initial_peers(ctx->participant()->get_qos()).empty()) return std::string("peers kept");
                      return expect_udp(ctx, "127.0.0.1");
                    });
  EXPECT_CHILD_PASSES(r);
  EXPECT_NE(r.log.find("ROS_LOCALHOST_ONLY=1 wins"), std::string::npos) << r.log;
  // Only "1" enables it, as in rcl.
  auto zero = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", kNetworkXml}, {"ROS_LOCALHOST_ONLY", "0"}},
                       [] { return expect_udp(context(), ""); });
  EXPECT_CHILD_PASSES(zero);
}

TEST(ParticipantQos, DiscoveryRangeOffTurnsDiscoveryOff) {
  auto r = in_child({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}, {"ROS_STATIC_PEERS", "10.1.2.3"}}, [] {
    auto ctx = context();
    const auto& d = ctx->participant()->get_qos().wire_protocol().builtin.discovery_config;
    return d.discoveryProtocol == eprosima::fastrtps::rtps::DiscoveryProtocol_t::NONE
               ? std::string()
               : std::string("discovery protocol is not NONE");
  });
  EXPECT_CHILD_PASSES(r);
  EXPECT_NE(r.log.find("discovery: off"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("ROS_STATIC_PEERS is ignored"), std::string::npos) << r.log;
}

TEST(ParticipantQos, DiscoveryRangeLocalhostAnnouncesByUnicastToLocalhostAndThePeers) {
  auto r = in_child({{"FASTRTPS_DEFAULT_PROFILES_FILE", kNetworkXml},
                     {"ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"},
                     {"ROS_STATIC_PEERS", "10.1.2.3; 10.1.2.4"}},
                    [] {
                      auto ctx = context();
                      const auto q = ctx->participant()->get_qos();
                      if (!q.wire_protocol().builtin.metatrafficMulticastLocatorList.empty()) {
                        return std::string("still listens to multicast");
                      }
                      const auto peers = initial_peers(q);
                      const std::vector<std::string> want{"10.1.2.3", "10.1.2.4", "127.0.0.1"};
                      if (peers != want) return std::string("initial peers are not 10.1.2.3, 10.1.2.4, 127.0.0.1");
                      return expect_udp(ctx, "");  // the profile's transports are kept
                    });
  EXPECT_CHILD_PASSES(r);
  EXPECT_NE(r.log.find("no multicast, announced to"), std::string::npos) << r.log;
}

TEST(ParticipantQos, DiscoveryRangeSubnetOpensTheBuiltInDefault) {
  auto r = in_child({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"}}, [] { return expect_udp(context(), ""); });
  EXPECT_CHILD_PASSES(r);
  auto system_default = in_child({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "SYSTEM_DEFAULT"}},
                                 [] { return expect_udp(context(), "127.0.0.1"); });
  EXPECT_CHILD_PASSES(system_default);
}

TEST(ParticipantQos, StaticPeersAloneReachThePeersFromTheBuiltInDefault) {
  auto r = in_child({{"ROS_STATIC_PEERS", "10.1.2.3"}}, [] {
    auto ctx = context();
    const std::vector<std::string> want{"10.1.2.3", "127.0.0.1"};
    if (initial_peers(ctx->participant()->get_qos()) != want) return std::string("initial peers are not 10.1.2.3, 127.0.0.1");
    return expect_udp(ctx, "");
  });
  EXPECT_CHILD_PASSES(r);
}

TEST(ParticipantQos, AnUnknownDiscoveryRangeIsAnErrorThatNamesTheVariable) {
  auto r = in_child({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "subnet"}}, [] {
    try {
      context();
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      return what.find("ROS_AUTOMATIC_DISCOVERY_RANGE='subnet'") != std::string::npos ? std::string() : what;
    }
    return std::string("accepted");
  });
  EXPECT_CHILD_PASSES(r);
}

TEST(ParticipantQos, ReadsTheEnvironmentAsRclDoes) {
  std::map<std::string, std::string> vars{{"ROS_STATIC_PEERS", "a;;b ; c;"}, {"ROS_LOCALHOST_ONLY", "true"}};
  auto get = [&](const char* n) -> const char* {
    auto it = vars.find(n);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
  auto env = read_discovery_environment(get);
  EXPECT_EQ(env.static_peers, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_FALSE(env.localhost_only);  // only "1"
  EXPECT_FALSE(env.range.has_value());
  vars["ROS_STATIC_PEERS"] = std::string(256, 'x');
  EXPECT_THROW(read_discovery_environment(get), std::invalid_argument);
}
