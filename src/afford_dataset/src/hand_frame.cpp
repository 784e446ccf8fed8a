#include "afford_dataset/hand_frame.hpp"

#include "flag_file.hpp"

namespace afford::dataset {

namespace {
constexpr detail::FlagFile kRecord{kHandFrameFile, "afford-hand-frame 1", "canonical_hand"};
}  // namespace

void write_hand_frame(const std::filesystem::path& folder, bool canonical_hand) {
  detail::write_flag_file(folder, kRecord, canonical_hand);
}

std::optional<bool> read_hand_frame(const std::filesystem::path& features) {
  return detail::read_flag_file(features, kRecord);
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
