// Model files (model_file.hpp): the bytes as model.txt, read by load_model with all its checks.
#include "afford_learning/model/model_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = afford::fuzz::write_file(
      "model.txt", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    afford::learning::load_model(file);
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, file.string());
  }
  return 0;
}
