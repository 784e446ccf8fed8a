// DDS Security: the keystore of tools/security/create_keystore.sh (sros2's layout, signed files),
// the ROS_SECURITY_* rules, and real participants: two afford nodes with credentials talk; a plain
// Fast DDS participant without credentials neither discovers the secured topic nor reads it
// (while it does discover and read an unsecured one); credentials without a grant for a topic are
// refused; Enforce with a missing file stops the process naming the file; Permissive runs
// unsecured. The talker is a separate process (security_peer), configured from the environment.
//
// Domain 160. The keystore is made once per ctest run (the fixture test_runtime_security_keystore)
// into the build folder, or by the first test that finds it missing (a direct run of the binary).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <std_msgs/msg/StringPubSubTypes.h>

#include "../src/security_qos.hpp"
#include "afford_runtime/security.hpp"
#include "afford_runtime/test_watchdog.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/run_command.hpp"
#include "afford_test_support/temp_dir.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using afford::testing::run_command;
using afford::testing::TempDir;
namespace fdds = eprosima::fastdds::dds;
namespace fs = std::filesystem;

extern char** environ;

namespace {

constexpr int kDomain = 160;
const std::string kStringType = "std_msgs::msg::dds_::String_";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

// The keystore every test uses: enclaves /afford (sros2's default grant: everything) and
// /restricted (test/security_policy.xml: read /allowed* only), for domain 160.
const fs::path& keystore() {
  static const fs::path ks = [] {
    const fs::path p = AFFORD_SECURITY_KEYSTORE;
    if (!fs::exists(p / "enclaves/afford/permissions.p7s") || !fs::exists(p / "enclaves/restricted/permissions.p7s")) {
      const auto r = run_command("rm -rf " + quote(p.string()) + " && " + quote(AFFORD_CREATE_KEYSTORE) +
                                 " --domain 160 --policy " + quote(AFFORD_SECURITY_POLICY) + " " +
                                 quote(p.string()) + " /afford");
      if (r.code != 0) ADD_FAILURE() << "create_keystore.sh failed:\n" << r.out;
    }
    return p;
  }();
  return ks;
}

SecurityOptions secure(const fs::path& ks, const std::string& enclave,
                       SecurityStrategy strategy = SecurityStrategy::Enforce) {
  SecurityOptions o;
  o.enable = true;
  o.keystore = ks.string();
  o.enclave_override = enclave;
  o.strategy = strategy;
  return o;
}

SecurityGetEnv env_of(const std::map<std::string, std::string>& m) {
  return [m](const char* n) -> const char* {
    auto it = m.find(n);
    return it == m.end() ? nullptr : it->second.c_str();
  };
}

// A copy of the keystore (links kept) without one of /afford's files.
fs::path keystore_without(const TempDir& tmp, const std::string& file) {
  const fs::path copy = tmp / "keystore";
  fs::copy(keystore(), copy, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  fs::remove(copy / "enclaves/afford" / file);
  return copy;
}

// security_peer in its own process, with ROS_SECURITY_* exactly as given (others unset) and
// ROS_DOMAIN_ID=160. The environment is built before fork(): the child only calls execve.
class Peer {
 public:
  Peer(const std::vector<std::string>& args, const std::map<std::string, std::string>& security_env)
      : log_(tmp_ / "peer.log") {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
      const std::string kv = *e;
      if (kv.rfind("ROS_SECURITY_", 0) != 0 && kv.rfind("ROS_DOMAIN_ID=", 0) != 0) env.push_back(kv);
    }
    env.push_back("ROS_DOMAIN_ID=" + std::to_string(kDomain));
    for (const auto& [k, v] : security_env) env.push_back(k + "=" + v);
    std::vector<std::string> argv{AFFORD_SECURITY_PEER};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv, cenv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    for (auto& e : env) cenv.push_back(e.data());
    cenv.push_back(nullptr);
    const std::string log = log_.string();
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      execve(cargv[0], cargv.data(), cenv.data());
      _exit(127);
    }
  }
  ~Peer() { stop(); }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  // The exit status once it ended by itself within `limit`; -1 if it was still running (then
  // it is stopped).
  int wait_exit(std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(50ms);
    }
    stop();
    return -1;
  }
  std::string output() const { return slurp(log_); }

 private:
  TempDir tmp_{"afford_security_peer"};
  fs::path log_;
  pid_t pid_ = -1;
};

std::shared_ptr<Context> secured_context(const std::string& enclave) {
  Context::Options o;
  o.domain_id = kDomain;
  return Context::create(std::move(o), secure(keystore(), enclave));
}

std::map<std::string, std::string> peer_security(const fs::path& ks, const std::string& strategy) {
  return {{"ROS_SECURITY_ENABLE", "true"},
          {"ROS_SECURITY_KEYSTORE", ks.string()},
          {"ROS_SECURITY_ENCLAVE_OVERRIDE", "/afford"},
          {"ROS_SECURITY_STRATEGY", strategy}};
}

// An afford subscription counting what it gets.
struct Listener {
  std::shared_ptr<Context> ctx;
  std::shared_ptr<Node> node;
  std::shared_ptr<Subscription<std_msgs::msg::String>> sub;
  std::atomic<int> received{0};
  Spinner spinner;
  Listener(std::shared_ptr<Context> c, const std::string& topic)
      : ctx(c), node(std::make_shared<Node>(c, "security_listener")), spinner(c) {
    sub = node->create_subscription<std_msgs::msg::String>(topic, QoS(10),
                                                           [this](const std_msgs::msg::String&) { ++received; });
    spinner.add(node);
    spinner.start();
  }
};

// A plain Fast DDS participant (default QoS, as any DDS program on this host), optionally with
// security properties; records every writer it discovers.
class RawParticipant : public fdds::DomainParticipantListener {
 public:
  explicit RawParticipant(const SecuritySetup* security = nullptr) {
    fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
    if (security) apply_security(*security, q);
    p_ = fdds::DomainParticipantFactory::get_instance()->create_participant(kDomain, q, this,
                                                                            fdds::StatusMask::none());
    if (!p_) return;
    fdds::TypeSupport(new std_msgs::msg::StringPubSubType()).register_type(p_, kStringType);
    pub_ = p_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    sub_ = p_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~RawParticipant() override {
    if (!p_) return;
    p_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(p_);
  }
  bool ok() const { return p_ && pub_ && sub_; }
  fdds::Topic* topic(const std::string& dds_name) {
    auto& t = topics_[dds_name];
    if (!t) t = p_->create_topic(dds_name, kStringType, fdds::TOPIC_QOS_DEFAULT);
    return t;
  }
  fdds::DataReader* reader(const std::string& dds_name) {
    fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    return sub_->create_datareader(topic(dds_name), q);
  }
  fdds::DataWriter* writer(const std::string& dds_name) {
    return pub_->create_datawriter(topic(dds_name), fdds::DATAWRITER_QOS_DEFAULT);
  }
  bool discovered_writer(const std::string& dds_name) {
    std::lock_guard<std::mutex> lock(m_);
    return writers_.count(dds_name) > 0;
  }
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(m_);
    writers_.insert(info.info.topicName().to_string());
  }

 private:
  fdds::DomainParticipant* p_ = nullptr;
  fdds::Publisher* pub_ = nullptr;
  fdds::Subscriber* sub_ = nullptr;
  std::mutex m_;
  std::set<std::string> writers_;
  std::map<std::string, fdds::Topic*> topics_;
};

int samples_in(fdds::DataReader* r) {
  int n = 0;
  std_msgs::msg::String m;
  fdds::SampleInfo si;
  while (r->take_next_sample(&m, &si) == ReturnCode_t::RETCODE_OK) n += si.valid_data ? 1 : 0;
  return n;
}

}  // namespace

// --- the environment, as rcl reads it -----------------------------------------------------

TEST(SecurityEnvironment, ReadsTheRos2Names) {
  const auto o = security_options_from_environment(env_of({{"ROS_SECURITY_ENABLE", "true"},
                                                           {"ROS_SECURITY_KEYSTORE", "/ks"},
                                                           {"ROS_SECURITY_ENCLAVE_OVERRIDE", "/robot/cam"},
                                                           {"ROS_SECURITY_STRATEGY", "Enforce"}}));
  EXPECT_TRUE(o.enable);
  EXPECT_EQ(o.keystore, "/ks");
  EXPECT_EQ(o.enclave_override, "/robot/cam");
  EXPECT_EQ(o.strategy, SecurityStrategy::Enforce);
  const auto off = security_options_from_environment(env_of({}));
  EXPECT_FALSE(off.enable);
  EXPECT_EQ(off.strategy, SecurityStrategy::Permissive);
  EXPECT_FALSE(resolve_security(off, "/").secured);
  EXPECT_FALSE(security_options_from_environment(env_of({{"ROS_SECURITY_ENABLE", "false"}})).enable);
}

TEST(SecurityEnvironment, ValuesThatWouldSilentlyTurnSecurityOffAreErrors) {
  for (const auto& [var, value] : std::vector<std::pair<std::string, std::string>>{
           {"ROS_SECURITY_ENABLE", "1"}, {"ROS_SECURITY_ENABLE", "True"},
           {"ROS_SECURITY_STRATEGY", "enforce"}, {"ROS_SECURITY_LOG_VERBOSITY", "LOUD"},
           {"ROS_SECURITY_LOG_PUBLISH", "yes"}}) {
    try {
      security_options_from_environment(env_of({{var, value}}));
      ADD_FAILURE() << var << "=" << value << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(var), std::string::npos) << e.what();
    }
  }
}

TEST(SecurityEnvironment, EnclaveNamesAreRos2Namespaces) {
  for (const char* good : {"/", "/afford", "/robot/camera_1"}) EXPECT_TRUE(is_valid_enclave_name(good)) << good;
  for (const char* bad : {"", "afford", "/afford/", "//a", "/1cam", "/a b", "/a-b"}) {
    EXPECT_FALSE(is_valid_enclave_name(bad)) << bad;
  }
  EXPECT_THROW(parse_arguments({"--ros-args", "--enclave", "robot"}), std::invalid_argument);
  EXPECT_NO_THROW(parse_arguments({"--ros-args", "-e", "/robot"}));
  auto o = secure("/ks", "no_slash");
  EXPECT_THROW(resolve_security(o, "/"), std::invalid_argument);
}

TEST(SecurityEnvironment, TheEnclaveFilesBecomeFastDdsProperties) {
  const auto s = resolve_security(secure(keystore(), "/afford"), "/");
  ASSERT_TRUE(s.secured) << s.summary;
  EXPECT_EQ(s.enclave, "/afford");
  std::map<std::string, std::string> p(s.properties.begin(), s.properties.end());
  EXPECT_EQ(p["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(p["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(p["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  const std::string dir = "file://" + fs::absolute(keystore() / "enclaves/afford").generic_string();
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_ca"], dir + "/identity_ca.cert.pem");
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_certificate"], dir + "/cert.pem");
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.private_key"], dir + "/key.pem");
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions_ca"], dir + "/permissions_ca.cert.pem");
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.governance"], dir + "/governance.p7s");
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions"], dir + "/permissions.p7s");
  EXPECT_EQ(p.count("dds.sec.log.plugin"), 0u);
  auto logged = secure(keystore(), "/afford");
  logged.log_verbosity = "warn";
  std::map<std::string, std::string> lp;
  for (const auto& kv : resolve_security(logged, "/").properties) lp.insert(kv);
  EXPECT_EQ(lp["dds.sec.log.plugin"], "builtin.DDS_LogTopic");
  EXPECT_EQ(lp["dds.sec.log.builtin.DDS_LogTopic.logging_level"], "WARNING_LEVEL");
}

TEST(SecurityEnvironment, EnforceNamesWhatIsMissing) {
  TempDir tmp("afford_security");
  const fs::path ks = keystore_without(tmp, "permissions.p7s");
  auto expect_error = [](const SecurityOptions& o, const std::string& named) {
    try {
      resolve_security(o, "/");
      ADD_FAILURE() << "no error; expected one naming " << named;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("Enforce"), std::string::npos) << e.what();
    }
  };
  expect_error(secure(ks, "/afford"), (ks / "enclaves/afford/permissions.p7s").string());
  expect_error(secure(ks, "/nobody"), (ks / "enclaves/nobody").string());
  expect_error(secure("", "/afford"), "ROS_SECURITY_KEYSTORE");
  // Permissive: the same problems are warnings, and the participant runs unsecured.
  const auto s = resolve_security(secure(ks, "/afford", SecurityStrategy::Permissive), "/");
  EXPECT_FALSE(s.secured);
  EXPECT_TRUE(s.properties.empty());
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("permissions.p7s"), std::string::npos) << s.warnings[0];
}

// --- the keystore script ------------------------------------------------------------------

TEST(Keystore, HasSros2sLayoutAndSignedFiles) {
  const fs::path ks = keystore();
  for (const char* f : {"public/ca.cert.pem", "public/identity_ca.cert.pem", "public/permissions_ca.cert.pem",
                        "private/ca.key.pem", "private/identity_ca.key.pem", "private/permissions_ca.key.pem",
                        "enclaves/governance.xml", "enclaves/governance.p7s"}) {
    EXPECT_TRUE(fs::is_regular_file(ks / f)) << f;
  }
  for (const char* e : {"afford", "restricted"}) {
    for (const char* f : {"cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem",
                          "governance.p7s", "permissions.xml", "permissions.p7s"}) {
      EXPECT_TRUE(fs::is_regular_file(ks / "enclaves" / e / f)) << e << "/" << f;
    }
    EXPECT_TRUE(fs::is_symlink(ks / "enclaves" / e / "governance.p7s")) << e;
    const std::string dir = quote((ks / "enclaves" / e).string());
    const std::string ca = quote((ks / "public/ca.cert.pem").string());
    auto r = run_command("openssl verify -CAfile " + ca + " " + dir + "/cert.pem");
    EXPECT_EQ(r.code, 0) << r.out;
    r = run_command("openssl x509 -noout -subject -in " + dir + "/cert.pem");
    EXPECT_NE(r.out.find(std::string("CN = /") + e), std::string::npos) << r.out;
    r = run_command("openssl smime -verify -text -CAfile " + ca + " -in " + dir + "/permissions.p7s -out /dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
  }
  const std::string gov = slurp(ks / "enclaves/governance.xml");
  EXPECT_NE(gov.find("<id>160</id>"), std::string::npos);
  EXPECT_NE(gov.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(gov.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  // The restricted grant: reading /allowed* (mangled rt/), the graph topic, nothing else.
  const std::string perm = slurp(ks / "enclaves/restricted/permissions.xml");
  EXPECT_NE(perm.find("<subject_name>CN=/restricted</subject_name>"), std::string::npos) << perm;
  EXPECT_NE(perm.find("<topic>rt/allowed*</topic>"), std::string::npos) << perm;
  EXPECT_NE(perm.find("<topic>ros_discovery_info</topic>"), std::string::npos) << perm;
  EXPECT_NE(perm.find("<default>DENY</default>"), std::string::npos) << perm;
  EXPECT_EQ(perm.find("rt/*"), std::string::npos) << perm;
  EXPECT_NE(slurp(ks / "enclaves/afford/permissions.xml").find("<topic>rt/*</topic>"), std::string::npos);
}

TEST(Keystore, BadInputIsNamed) {
  TempDir tmp("afford_keystore_bad");
  const std::string script = quote(AFFORD_CREATE_KEYSTORE);
  const std::string ks = quote((tmp / "ks").string());
  auto r = run_command(script + " " + ks + " robot");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("'robot' is not an enclave name"), std::string::npos) << r.out;
  r = run_command(script + " --policy " + quote((tmp / "none.xml").string()) + " " + ks);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("none.xml"), std::string::npos) << r.out;
  const auto broken = tmp.write("broken.xml", "<policy><enclaves>");
  r = run_command(script + " --policy " + quote(broken.string()) + " " + ks);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("broken.xml"), std::string::npos) << r.out;
  r = run_command(script + " --domain 999 " + ks);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("999"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(tmp / "ks/enclaves")) << "a refused run must not make a keystore";
  // Permissions for another domain than the keystore's governance: refused, none re-issued.
  const fs::path copy = keystore_without(tmp, "nothing");
  const std::string before = slurp(copy / "enclaves/afford/permissions.xml");
  r = run_command(script + " --domain 161 " + quote(copy.string()) + " /afford");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("governance is for domain 160, not 161"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(copy / "enclaves/afford/permissions.xml"), before);
}

// --- real participants --------------------------------------------------------------------

TEST(SecureGraph, NodesWithCredentialsTalk) {
  const std::string topic = unique_topic();
  // The talker's enclave comes from its command line, as `ros2 run ... --enclave` gives it.
  auto env = peer_security(keystore(), "Enforce");
  env.erase("ROS_SECURITY_ENCLAVE_OVERRIDE");
  Peer talker({topic, "--ros-args", "--enclave", "/afford"}, env);
  Listener listener(secured_context("/afford"), topic);
  EXPECT_TRUE(listener.ctx->secured());
  EXPECT_TRUE(wait_until([&] { return listener.received >= 3; }, 30s)) << talker.output();
  EXPECT_NE(talker.output().find("secured=1 enclave=/afford"), std::string::npos) << talker.output();
}

TEST(SecureGraph, PlainParticipantNeitherDiscoversNorReadsSecuredTopics) {
  const std::string secret = unique_topic("secret"), open = unique_topic("open");
  Peer secured({secret}, peer_security(keystore(), "Enforce"));
  Peer unsecured({open}, {});  // the control: what a plain participant does see
  Listener proof(secured_context("/afford"), secret);
  RawParticipant plain;
  ASSERT_TRUE(plain.ok());
  auto* secret_reader = plain.reader("rt" + secret);
  auto* open_reader = plain.reader("rt" + open);
  ASSERT_TRUE(secret_reader && open_reader);
  int open_samples = 0, secret_samples = 0;
  EXPECT_TRUE(wait_until([&] {
    open_samples += samples_in(open_reader);
    secret_samples += samples_in(secret_reader);
    return open_samples >= 3 && proof.received >= 3;
  }, 30s)) << "open samples " << open_samples << ", secured listener " << proof.received << "\n"
           << secured.output() << unsecured.output();
  EXPECT_TRUE(plain.discovered_writer("rt" + open));
  // The secured talker has been publishing all along; give it 2 s more.
  std::this_thread::sleep_for(2s);
  secret_samples += samples_in(secret_reader);
  EXPECT_EQ(secret_samples, 0);
  EXPECT_FALSE(plain.discovered_writer("rt" + secret));
  fdds::SubscriptionMatchedStatus matched;
  secret_reader->get_subscription_matched_status(matched);
  EXPECT_EQ(matched.total_count, 0);
}

TEST(SecureGraph, CredentialsWithoutAGrantAreRefused) {
  const std::string secret = unique_topic("secret");
  Peer talker({secret}, peer_security(keystore(), "Enforce"));
  const auto restricted = resolve_security(secure(keystore(), "/restricted"), "/");
  ASSERT_TRUE(restricted.secured);
  RawParticipant p(&restricted);
  ASSERT_TRUE(p.ok()) << "the restricted enclave's credentials were refused";
  // Its grant: reading /allowed*. The control is allowed; the secret topic is not, either way.
  EXPECT_NE(p.reader("rt/allowed_" + std::to_string(getpid())), nullptr);
  EXPECT_EQ(p.reader("rt" + secret), nullptr);
  EXPECT_EQ(p.writer("rt" + secret), nullptr);
  EXPECT_EQ(p.writer("rt/allowed_" + std::to_string(getpid())), nullptr);  // read only
}

TEST(SecureGraph, EnforceWithAMissingFileStopsNamingIt) {
  TempDir tmp("afford_security");
  const fs::path ks = keystore_without(tmp, "key.pem");
  Peer talker({unique_topic()}, peer_security(ks, "Enforce"));
  EXPECT_EQ(talker.wait_exit(30s), 1) << talker.output();
  EXPECT_NE(talker.output().find((ks / "enclaves/afford/key.pem").string()), std::string::npos) << talker.output();
}

TEST(SecureGraph, PermissiveWithAMissingFileRunsUnsecured) {
  TempDir tmp("afford_security");
  const fs::path ks = keystore_without(tmp, "key.pem");
  const std::string topic = unique_topic();
  Peer talker({topic}, peer_security(ks, "Permissive"));
  Listener plain(make_context(kDomain), topic);  // no security: it meets the Permissive talker
  EXPECT_TRUE(wait_until([&] { return plain.received >= 3; }, 30s)) << talker.output();
  const std::string out = talker.output();
  EXPECT_NE(out.find("secured=0"), std::string::npos) << out;
  EXPECT_NE(out.find("WITHOUT security"), std::string::npos) << out;
  EXPECT_NE(out.find("key.pem"), std::string::npos) << out;
}
