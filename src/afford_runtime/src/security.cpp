// ROS_SECURITY_* -> the dds.sec.* properties of Fast DDS's builtin security plugins, as rcl
// (security.c: rcl_get_security_options_from_environment, rcl_get_secure_root) and rmw_fastrtps
// (participant.cpp, rmw_security_logging.cpp; rmw_dds_common's get_security_files) do it.
#include "afford_runtime/security.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>

namespace afford::runtime {
namespace fs = std::filesystem;

namespace {

std::string env_or_empty(const SecurityGetEnv& getenv, const char* name) {
  const char* v = getenv(name);
  return v ? std::string(v) : std::string();
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

// rmw_fastrtps's mapping of ROS severities to Fast DDS's security log levels.
const std::map<std::string, std::string>& verbosity_levels() {
  static const std::map<std::string, std::string> m{{"DEBUG", "DEBUG_LEVEL"},
                                                    {"INFO", "INFORMATIONAL_LEVEL"},
                                                    {"WARN", "WARNING_LEVEL"},
                                                    {"ERROR", "ERROR_LEVEL"},
                                                    {"FATAL", "EMERGENCY_LEVEL"}};
  return m;
}

// rmw_dds_common::get_security_files: the attribute, its file in the enclave folder.
struct SecurityFile {
  const char* property;
  const char* file;
};
const SecurityFile kRequired[] = {
    {"dds.sec.auth.builtin.PKI-DH.identity_ca", "identity_ca.cert.pem"},
    {"dds.sec.auth.builtin.PKI-DH.identity_certificate", "cert.pem"},
    {"dds.sec.auth.builtin.PKI-DH.private_key", "key.pem"},
    {"dds.sec.access.builtin.Access-Permissions.permissions_ca", "permissions_ca.cert.pem"},
    {"dds.sec.access.builtin.Access-Permissions.governance", "governance.p7s"},
    {"dds.sec.access.builtin.Access-Permissions.permissions", "permissions.p7s"},
};

}  // namespace

bool is_valid_enclave_name(const std::string& name) {
  static const std::regex re("/|(/[A-Za-z_][A-Za-z0-9_]*)+");
  return std::regex_match(name, re);
}

SecurityOptions security_options_from_environment(const SecurityGetEnv& getenv) {
  SecurityOptions o;
  const std::string enable = env_or_empty(getenv, "ROS_SECURITY_ENABLE");
  if (enable == "true") {
    o.enable = true;
  } else if (!enable.empty() && enable != "false") {
    throw std::invalid_argument("ROS_SECURITY_ENABLE='" + enable +
                                "' is neither true nor false (security stays off only when it is "
                                "false or unset)");
  }
  const std::string strategy = env_or_empty(getenv, "ROS_SECURITY_STRATEGY");
  if (strategy == "Enforce") {
    o.strategy = SecurityStrategy::Enforce;
  } else if (strategy.empty() || strategy == "Permissive") {
    o.strategy = SecurityStrategy::Permissive;
  } else {
    throw std::invalid_argument("ROS_SECURITY_STRATEGY='" + strategy +
                                "' is neither Enforce nor Permissive");
  }
  o.keystore = env_or_empty(getenv, "ROS_SECURITY_KEYSTORE");
  o.enclave_override = env_or_empty(getenv, "ROS_SECURITY_ENCLAVE_OVERRIDE");
  o.log_file = env_or_empty(getenv, "ROS_SECURITY_LOG_FILE");
  o.log_publish = env_or_empty(getenv, "ROS_SECURITY_LOG_PUBLISH");
  o.log_verbosity = env_or_empty(getenv, "ROS_SECURITY_LOG_VERBOSITY");
  if (!o.log_publish.empty() && o.log_publish != "true" && o.log_publish != "false") {
    throw std::invalid_argument("ROS_SECURITY_LOG_PUBLISH='" + o.log_publish +
                                "' is not a supported value (use 'true' or 'false')");
  }
  if (!o.log_verbosity.empty() && !verbosity_levels().count(upper(o.log_verbosity))) {
    throw std::invalid_argument("ROS_SECURITY_LOG_VERBOSITY='" + o.log_verbosity +
                                "' is not a supported verbosity (use FATAL, ERROR, WARN, INFO, or DEBUG)");
  }
  return o;
}

SecuritySetup resolve_security(const SecurityOptions& o, const std::string& context_enclave) {
  if (!is_valid_enclave_name(context_enclave)) {
    throw std::invalid_argument("enclave '" + context_enclave +
                                "' is not a valid enclave name (an absolute ROS namespace such as /afford)");
  }
  if (!o.enclave_override.empty() && !is_valid_enclave_name(o.enclave_override)) {
    throw std::invalid_argument("ROS_SECURITY_ENCLAVE_OVERRIDE='" + o.enclave_override +
                                "' is not a valid enclave name (an absolute ROS namespace such as /afford)");
  }
  SecuritySetup s;
  s.enclave = o.enclave_override.empty() ? context_enclave : o.enclave_override;
  if (!o.enable) {
    s.summary = "security off";
    return s;
  }
  const bool enforce = o.strategy == SecurityStrategy::Enforce;
  // Enforce: the problem stops the process; Permissive: it is said, and security is off.
  auto problem = [&](const std::string& what) {
    if (enforce) throw std::runtime_error("ROS_SECURITY_STRATEGY=Enforce: " + what);
    s.warnings.push_back("ROS_SECURITY_STRATEGY=Permissive: " + what +
                         "; running WITHOUT security (only unsecured participants will be met)");
    s.properties.clear();
    s.summary = "security off (Permissive: enclave " + s.enclave + " unusable)";
    return s;
  };
  if (o.keystore.empty()) return problem("ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set");
  fs::path dir = fs::path(o.keystore) / "enclaves";
  if (s.enclave != "/") dir /= s.enclave.substr(1);
  s.enclave_dir = dir.string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return problem("enclave " + s.enclave + ": the folder " + s.enclave_dir + " does not exist (keystore " +
                   o.keystore + "; make it with tools/security/create_keystore.sh " + o.keystore + " " +
                   s.enclave + ")");
  }
  auto uri = [&](const char* file) { return "file://" + fs::absolute(dir / file, ec).generic_string(); };
  std::vector<std::string> missing;
  for (const auto& f : kRequired) {
    if (!fs::is_regular_file(dir / f.file, ec)) missing.push_back((dir / f.file).string());
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    return problem("enclave " + s.enclave + " lacks " + list);
  }
  // rmw_fastrtps_shared_cpp/src/participant.cpp, in its order.
  auto& p = s.properties;
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back(kRequired[0].property, uri(kRequired[0].file));
  p.emplace_back(kRequired[1].property, uri(kRequired[1].file));
  p.emplace_back(kRequired[2].property, uri(kRequired[2].file));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back(kRequired[3].property, uri(kRequired[3].file));
  p.emplace_back(kRequired[4].property, uri(kRequired[4].file));
  p.emplace_back(kRequired[5].property, uri(kRequired[5].file));
  if (fs::is_regular_file(dir / "crl.pem", ec)) p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri("crl.pem"));
  // rmw_security_logging.cpp.
  if (!o.log_file.empty() || !o.log_publish.empty() || !o.log_verbosity.empty()) {
    p.emplace_back("dds.sec.log.plugin", "builtin.DDS_LogTopic");
  }
  if (!o.log_file.empty()) p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.log_file", o.log_file);
  if (!o.log_publish.empty()) p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.distribute", o.log_publish);
  if (!o.log_verbosity.empty()) {
    p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.logging_level", verbosity_levels().at(upper(o.log_verbosity)));
  }
  s.secured = true;
  s.summary = "security on: enclave " + s.enclave + " (" + s.enclave_dir + "), " +
              (enforce ? "Enforce" : "Permissive") +
              ", PKI-DH authentication, Access-Permissions, AES-GCM-GMAC";
  return s;
}

}  // namespace afford::runtime
