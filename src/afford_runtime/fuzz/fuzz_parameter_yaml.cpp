// ROS 2 parameter files (parameter.hpp): the bytes as params.yaml, read for a node in a
// namespace (so the wildcard, plain-name and namespaced keys all apply), then each value printed.
#include "afford_runtime/parameter.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = afford::fuzz::write_file(
      "params.yaml", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    for (const auto& [name, value] : afford::runtime::load_parameter_file(file.string(), "/ns/node")) {
      (void)value.to_string();
    }
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, file.string());
  }
  return 0;
}
