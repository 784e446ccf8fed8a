#include "afford_raw/global_transform.hpp"

#include <cmath>

#include <stdexcept>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

Eigen::Matrix4d parse_global_transform(std::string_view text, const std::filesystem::path& file) {
  Eigen::Matrix4d m;
  LineCursor cur(text);
  std::string_view line;
  int row = 0;
  while (cur.next(line)) {
    const TextPosition at{&file, cur.line_number()};
    if (trim(line).empty()) continue;
    if (row == 4) throw ParseError(file, at.line, "", "more than 4 rows");
    const auto f = split_fields(line);
    if (f.size() != 4) throw ParseError(file, at.line, "row " + std::to_string(row + 1),
                                        "expected 4 values, got " + std::to_string(f.size()));
    for (int c = 0; c < 4; ++c)
      m(row, c) = parse_double(f[c], at, "row " + std::to_string(row + 1) + " column " + std::to_string(c + 1));
    ++row;
  }
  if (row != 4) throw ParseError(file, cur.line_number(), "", "truncated: " + std::to_string(row) + " of 4 rows");
  if (std::abs(m(3, 0)) > 1e-9 || std::abs(m(3, 1)) > 1e-9 || std::abs(m(3, 2)) > 1e-9 || std::abs(m(3, 3) - 1) > 1e-9)
    throw ParseError(file, 4, "row 4", "not a homogeneous transform (last row must be 0,0,0,1)");
  return m;
}

Eigen::Matrix4d read_global_transform(const std::filesystem::path& file) {
  return parse_global_transform(read_text_file(file), file);
}

void write_global_transform(const Eigen::Matrix4d& t, const std::filesystem::path& file) {
  std::string out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out += (c ? "," : "") + format_double(t(r, c));
    out += "\n";
  }
  write_text_file(file, out);
}

std::filesystem::path global_transform_path(const std::filesystem::path& dir, const std::string& id) {
  return dir / (id + "_globalTransform.txt");
}

std::map<std::string, Eigen::Matrix4d> read_global_transforms(const std::filesystem::path& tree) {
  if (!std::filesystem::exists(tree)) throw std::invalid_argument(tree.string() + ": no such calibration folder");
  std::map<std::string, Eigen::Matrix4d> out;
  for (const auto& e : find_recordings(tree)) {
    const auto t = global_transform_path(e.folder, e.label.id);
    if (std::filesystem::exists(t)) out[e.label.id] = read_global_transform(t);
  }
  return out;
}

}  // namespace afford::raw
