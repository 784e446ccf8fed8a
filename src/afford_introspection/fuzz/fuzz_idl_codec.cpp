// The CLI's codec (idl_codec.hpp), driven by the IDL files of interfaces/: byte 0 picks the
// direction (even: YAML text -> from_yaml, as `afford topic pub` reads it; odd: CDR bytes ->
// to_yaml, as `afford topic echo` prints them), byte 1 the type (every message, request and
// response, in name order). YAML that encodes must decode back (to_yaml of from_yaml's bytes).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "idl_codec.hpp"

namespace {

namespace fs = std::filesystem;
namespace idl = afford::introspection::idl;

std::vector<std::string> type_names() {
  std::vector<std::string> names;
  for (const auto& pkg : fs::directory_iterator(AFFORD_INTERFACES_DIR)) {
    for (const char* sub : {"msg", "srv"}) {
      if (!fs::is_directory(pkg.path() / sub)) continue;
      for (const auto& f : fs::directory_iterator(pkg.path() / sub)) {
        if (f.path().extension() != ".idl") continue;
        const std::string base = pkg.path().filename().string() + "/" + sub + "/" + f.path().stem().string();
        if (std::string(sub) == "srv") {
          names.push_back(base + "_Request");
          names.push_back(base + "_Response");
        } else {
          names.push_back(base);
        }
      }
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto names = type_names();
  static idl::Registry registry({AFFORD_INTERFACES_DIR});
  if (size < 2) return 0;
  const std::string& name = names[data[1] % names.size()];
  const idl::Struct& type = registry.get(name);  // the repository's own IDL: must parse
  if (data[0] % 2 == 0) {
    const std::string text(reinterpret_cast<const char*>(data) + 2, size - 2);
    YAML::Node node;
    try {
      node = YAML::Load(text);
    } catch (const YAML::Exception&) {
      return 0;  // not YAML: yaml-cpp's to refuse, not the codec's
    }
    std::vector<uint8_t> cdr;
    try {
      cdr = idl::from_yaml(registry, type, node);
    } catch (const std::runtime_error&) {
      return 0;  // refused, naming the field (the codec's tests check the messages)
    }
    try {
      idl::to_yaml(registry, type, cdr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "afford-fuzz: %s: from_yaml's bytes do not decode: %s\n", name.c_str(), e.what());
      std::abort();
    }
  } else {
    try {
      idl::to_yaml(registry, type, std::vector<uint8_t>(data + 2, data + size));
    } catch (const std::runtime_error&) {
      return 0;
    }
  }
  return 0;
}
