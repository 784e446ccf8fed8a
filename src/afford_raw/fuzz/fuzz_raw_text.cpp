// The raw recording tree's text files (afford_raw): the first byte picks the parser, the rest is
// the file. Each parse_* takes the text and the name its errors must name.
#include <string>
#include <string_view>

#include "afford_raw/global_transform.hpp"
#include "afford_raw/label_files.hpp"
#include "afford_raw/object_centroids.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/segmentation_files.hpp"
#include "afford_raw/skeleton.hpp"
#include "fuzz_support.hpp"

namespace raw = afford::raw;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string name = "fuzz-input.txt";
  try {
    switch (data[0] % 8) {
      case 0: raw::parse_skeleton(text, name); break;
      case 1: raw::parse_object_track(text, name); break;
      case 2: raw::parse_activity_labels(text, name); break;
      case 3: raw::parse_labeling(text, name); break;
      case 4: raw::parse_segmentation(text, name); break;
      case 5: raw::parse_segment_labels(text, name); break;
      case 6: raw::parse_global_transform(text, name); break;
      case 7: raw::parse_centroids(text, name); break;
    }
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, name);
  }
  return 0;
}
