// CAD120.mat (MATLAB v5): the bytes as a file, read by read_mat (libmatio for the small
// variables, our own zlib reader for X and Xt).
#include "afford_dataset/mat_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = afford::fuzz::write_file(
      "CAD120.mat", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    afford::dataset::read_mat(file);
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, file.string());
  }
  return 0;
}
