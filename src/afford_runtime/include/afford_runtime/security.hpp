// DDS Security for a process's participant, switched on as ROS 2 switches it on (rcl reads the
// environment, rmw_fastrtps turns the enclave's files into Fast DDS's builtin plugins: PKI-DH
// authentication, Access-Permissions with signed governance and permissions, AES-GCM-GMAC
// encryption). A keystore is made by tools/security/create_keystore.sh (sros2's layout).
//
//   ROS_SECURITY_ENABLE=true        security on (false or unset: off)
//   ROS_SECURITY_KEYSTORE=DIR       the keystore; the enclave's files are in DIR/enclaves/<enclave>
//   ROS_SECURITY_ENCLAVE_OVERRIDE   the enclave to use instead of the context's (--ros-args
//                                   --enclave NAME, else "/")
//   ROS_SECURITY_STRATEGY=Enforce   a missing keystore, enclave or file stops the process with an
//                                   error naming it; Permissive (or unset): a warning, and the
//                                   participant runs without security (it then meets only other
//                                   unsecured participants)
//   ROS_SECURITY_LOG_FILE, ROS_SECURITY_LOG_PUBLISH, ROS_SECURITY_LOG_VERBOSITY: Fast DDS's
//                                   security event log, as rmw_fastrtps sets it up
//
// Stricter than rcl where a typo would silently turn security off: ROS_SECURITY_ENABLE and
// ROS_SECURITY_STRATEGY values other than the ones above are errors naming the variable (rcl
// takes anything but "true" as off and anything but "Enforce" as Permissive).
#pragma once

#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace afford::runtime {

enum class SecurityStrategy { Permissive, Enforce };

struct SecurityOptions {
  bool enable = false;
  std::string keystore;
  std::string enclave_override;  // empty: the context's enclave
  SecurityStrategy strategy = SecurityStrategy::Permissive;
  std::string log_file;       // ROS_SECURITY_LOG_FILE
  std::string log_publish;    // ROS_SECURITY_LOG_PUBLISH: "", "true" or "false"
  std::string log_verbosity;  // ROS_SECURITY_LOG_VERBOSITY: "", DEBUG, INFO, WARN, ERROR, FATAL
};

using SecurityGetEnv = std::function<const char*(const char*)>;

// Throws std::invalid_argument naming the variable when a value is not understood.
SecurityOptions security_options_from_environment(const SecurityGetEnv& getenv = [](const char* n) {
  return std::getenv(n);
});

// A ROS 2 enclave name: "/" or an absolute namespace (/a/b_2; tokens not starting with a digit).
bool is_valid_enclave_name(const std::string& name);

// What a participant gets: the DDS properties to set (empty when it runs unsecured), the enclave
// and its folder, and what to tell the user.
struct SecuritySetup {
  bool secured = false;
  std::string enclave;      // the enclave used (after the override)
  std::string enclave_dir;  // <keystore>/enclaves/<enclave>
  std::vector<std::pair<std::string, std::string>> properties;  // dds.sec.* name, value
  std::vector<std::string> warnings;  // Permissive fallbacks, said why
  std::string summary;                // for the start-up log line
};

// The enclave's files, as rmw_dds_common::get_security_files finds them (file:// URIs;
// crl.pem when present), and the properties rmw_fastrtps sets. Enforce: std::runtime_error
// naming the variable, folder or file that is missing; Permissive: warnings and an unsecured
// setup. `context_enclave` is the context's enclave (std::invalid_argument if it is not a valid
// name, as is an invalid override).
SecuritySetup resolve_security(const SecurityOptions& options, const std::string& context_enclave);

}  // namespace afford::runtime
