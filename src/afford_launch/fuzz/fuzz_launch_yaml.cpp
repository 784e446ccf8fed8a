// Launch files (launch_file.hpp): the bytes as launch.yaml, loaded with one launch argument
// given (so both declared defaults and given values are substituted).
#include "afford_launch/launch_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = afford::fuzz::write_file(
      "launch.yaml", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    afford::launch::load_launch_file(file.string(), {{"model", "results/models/fold1"}});
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, file.string());
  }
  return 0;
}
