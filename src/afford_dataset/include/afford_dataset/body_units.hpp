// The units a features folder's skeleton and motion features were computed in, recorded beside
// its CAD120.mat (as hand_frame.hpp records the hand frame) so that a model trained on one is
// never fed the other: `afford featurize` by default measures in millimetres and frames as
// recorded, as the authors' code; with --body-units positions on the body in units of the
// person's upper-body size and motion in units of their hand pace
// (afford_features/body_units.hpp). Both give bits of the same layout, so nothing else would notice.
//
// File `body_units.txt` in the features folder:
//   afford-body-units 1
//   canonical_body: yes        (or: no)
// A folder without it (the released CAD-120 features, or one written before the file existed,
// whose features are in millimetres) has no record: std::nullopt, which no check refuses.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace afford::dataset {

inline constexpr const char* kBodyUnitsFile = "body_units.txt";

// Writes `folder`/body_units.txt. Throws dataset::Error when it cannot be written.
void write_body_units(const std::filesystem::path& folder, bool canonical_body);

// The recorded units of a features folder, or of the folder of a file in it (CAD120.mat);
// std::nullopt when there is no body_units.txt. Throws dataset::Error naming the file for a
// malformed one.
std::optional<bool> read_body_units(const std::filesystem::path& features);

// What the words (hand_frame_word's yes / no / unknown) mean, for error messages.
std::string body_units_meaning(std::optional<bool> canonical_body);

}  // namespace afford::dataset
