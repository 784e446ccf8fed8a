// The authors' text feature format (text_format.hpp): the input holds up to three files split
// at kPartSeparator: segment file 1, segment file 2, the temporal file 1_2. The harness writes them
// under data/ with the video file that names them (relative paths, as the reader accepts) and
// reads the video file.
#include <string>

#include "afford_dataset/text_format.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fz = afford::fuzz;
  fz::clear_scratch();
  const auto parts = fz::split(std::string_view(reinterpret_cast<const char*>(data), size), fz::kPartSeparator);
  std::string video;
  if (parts.size() >= 3) {
    video = "2 1\n../data/0100000001_1.txt\n../data/0100000001_2.txt\n../data/0100000001_1_2.txt\n";
    fz::write_file("data/0100000001_2.txt", parts[1]);
    fz::write_file("data/0100000001_1_2.txt", parts[2]);
  } else {
    video = "1 0\n../data/0100000001_1.txt\n";
  }
  fz::write_file("data/0100000001_1.txt", parts[0]);
  const auto video_file = fz::write_file("segments/0100000001.txt", video);
  try {
    afford::dataset::read_text_video(video_file);
  } catch (const std::exception& e) {
    // The reader names the file it was reading: the video file or one it names.
    fz::require_named(e, "0100000001");
  }
  return 0;
}
