// The hand frame a features folder was computed in, recorded beside its CAD120.mat so that a model
// trained on it is never fed features of the other convention. The paper's features (Table 1)
// name the left and the right hand; `afford featurize` by default sees each segment in a
// canonical frame where the right hand leads (a left-handed person's segments mirrored,
// afford_features/handedness.hpp), with --recorded-hands the frames as recorded, as the authors'
// code. Bits of one convention read by a model of the other are the same size and layout, so
// nothing else would notice.
//
// File `hand_frame.txt` in the features folder:
//   afford-hand-frame 1
//   canonical_hand: yes        (or: no)
// A folder without it (the released CAD-120 features, or one written before the file existed)
// has no recorded frame: std::nullopt, which no check refuses.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace afford::dataset {

inline constexpr const char* kHandFrameFile = "hand_frame.txt";

// Writes `folder`/hand_frame.txt. Throws dataset::Error when it cannot be written.
void write_hand_frame(const std::filesystem::path& folder, bool canonical_hand);

// The recorded frame of a features folder, or of the folder of a file in it (CAD120.mat);
// std::nullopt when there is no hand_frame.txt. Throws dataset::Error naming the file for a
// malformed one.
std::optional<bool> read_hand_frame(const std::filesystem::path& features);

// "yes" / "no" / "unknown": the manifest's and the messages' words for a recorded frame.
std::string hand_frame_word(std::optional<bool> canonical_hand);
// What the words mean, for error messages.
std::string hand_frame_meaning(std::optional<bool> canonical_hand);

}  // namespace afford::dataset
