#include "afford_dataset/hand_frame.hpp"

#include <fstream>

#include "afford_dataset/error.hpp"
#include "afford_files/atomic_write.hpp"

namespace afford::dataset {

namespace fs = std::filesystem;

namespace {
const char* const kMagic = "afford-hand-frame 1";
const char* const kKey = "canonical_hand: ";

fs::path file_of(const fs::path& features) {
  std::error_code ec;
  const fs::path dir = fs::is_directory(features, ec) ? features : features.parent_path();
  return dir / kHandFrameFile;
}
}  // namespace

void write_hand_frame(const fs::path& folder, bool canonical_hand) {
  const fs::path file = folder / kHandFrameFile;
  try {
    files::write_file_atomically(file, std::string(kMagic) + "\n" + kKey +
                                           hand_frame_word(canonical_hand) + "\n");
  } catch (const files::FileWriteError& e) {
    throw Error(file.string(), "", "cannot write the hand frame: " + e.reason());
  }
}

std::optional<bool> read_hand_frame(const fs::path& features) {
  const fs::path file = file_of(features);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  std::string magic, line;
  if (!in || !std::getline(in, magic)) throw Error(file.string(), "", "unreadable or empty");
  if (magic != kMagic) throw Error(file.string(), "", "expected '" + std::string(kMagic) + "' on line 1, found '" + magic.substr(0, 40) + "'");
  if (!std::getline(in, line) || line.rfind(kKey, 0) != 0)
    throw Error(file.string(), "", "line 2 must be '" + std::string(kKey) + "yes' or '" + kKey + "no'");
  const std::string value = line.substr(std::string(kKey).size());
  if (value == "yes") return true;
  if (value == "no") return false;
  throw Error(file.string(), "", "canonical_hand must be yes or no, found '" + value.substr(0, 40) + "'");
}

std::string hand_frame_word(std::optional<bool> canonical_hand) {
  if (!canonical_hand) return "unknown";
  return *canonical_hand ? "yes" : "no";
}

std::string hand_frame_meaning(std::optional<bool> canonical_hand) {
  if (!canonical_hand) return "no hand frame recorded";
  return *canonical_hand ? "each segment mirrored so that the right hand leads"
                         : "the frames as recorded, left and right hands as they are";
}

}  // namespace afford::dataset
