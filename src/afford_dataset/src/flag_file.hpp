// The two-line records a features folder carries beside CAD120.mat (hand_frame.txt,
// body_units.txt): a version line, then "<key>: yes" or "<key>: no". Private to afford_dataset.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace afford::dataset::detail {

struct FlagFile {
  const char* file;   // name in the folder
  const char* magic;  // line 1
  const char* key;    // line 2: "<key>: yes|no"
};

void write_flag_file(const std::filesystem::path& folder, const FlagFile& f, bool value);
// std::nullopt when the folder (or the folder of a file in it) has no such file; Error naming
// the file for a malformed one.
std::optional<bool> read_flag_file(const std::filesystem::path& features, const FlagFile& f);

}  // namespace afford::dataset::detail
