// metadata.yaml (metadata.hpp): parse_metadata of the bytes; what parses must print and parse
// again (format_metadata is what `reindex` writes).
#include "afford_bag/metadata.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  afford::bag::BagMetadata metadata;
  try {
    metadata = afford::bag::parse_metadata(text, "metadata.yaml");
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, "metadata.yaml");
    return 0;
  }
  const std::string printed = afford::bag::format_metadata(metadata);
  try {
    afford::bag::parse_metadata(printed, "printed metadata.yaml");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "afford-fuzz: format_metadata's output does not parse: %s\n%s\n", e.what(),
                 printed.c_str());
    std::abort();
  }
  return 0;
}
