// One bag storage file (storage.hpp): the bytes as AFFORD_FUZZ_STORAGE_FILE (fuzz_bag_mcap:
// .mcap, fuzz_bag_sqlite: .db3; open_storage decides by content either way), opened and read to
// the end, then rewound and read again: damage inside the file must become problems(), the same
// messages both times; only a file that is no bag at all may throw.
#include "afford_bag/bag_error.hpp"
#include "afford_bag/storage.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fz = afford::fuzz;
  fz::clear_scratch();
  const auto file = fz::write_file(AFFORD_FUZZ_STORAGE_FILE,
                                   std::string_view(reinterpret_cast<const char*>(data), size));
  std::unique_ptr<afford::bag::StorageReader> reader;
  try {
    reader = afford::bag::open_storage(file);
  } catch (const afford::bag::BagError& e) {
    fz::require_named(e, file.string());
    return 0;
  }
  afford::bag::BagMessage message;
  std::size_t first = 0, second = 0;
  while (reader->read_next(message)) ++first;
  reader->rewind();
  while (reader->read_next(message)) ++second;
  if (first != second) {
    std::fprintf(stderr, "afford-fuzz: %zu messages, then %zu after rewind\n", first, second);
    std::abort();
  }
  return 0;
}
