#include "afford_raw/skeleton.hpp"

#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

namespace {
constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "HEAD", "NECK", "TORSO", "LEFT_SHOULDER", "LEFT_ELBOW", "RIGHT_SHOULDER", "RIGHT_ELBOW",
    "LEFT_HIP", "LEFT_KNEE", "RIGHT_HIP", "RIGHT_KNEE", "LEFT_HAND", "RIGHT_HAND", "LEFT_FOOT",
    "RIGHT_FOOT"};

std::string field_name(int value_index) {  // value_index 0-based after the frame number
  if (value_index < kNumOrientedJoints * 14) {
    const int j = value_index / 14, k = value_index % 14;
    static const char* parts[] = {"orientation[0]", "orientation[1]", "orientation[2]",
                                  "orientation[3]", "orientation[4]", "orientation[5]",
                                  "orientation[6]", "orientation[7]", "orientation[8]",
                                  "orientation confidence", "x", "y", "z", "position confidence"};
    return std::string(kJointNames[j]) + " " + parts[k];
  }
  const int r = value_index - kNumOrientedJoints * 14;
  static const char* parts[] = {"x", "y", "z", "position confidence"};
  return std::string(kJointNames[kNumOrientedJoints + r / 4]) + " " + parts[r % 4];
}
}  // namespace

std::string_view joint_name(int joint) {
  return joint >= 0 && joint < kNumJoints ? kJointNames[joint] : std::string_view("?");
}

int Skeleton::index_of(int frame) const {
  // Frames are usually 1..n in order: try the direct guess first.
  const int guess = frame - (frames.empty() ? 0 : frames.front().frame);
  if (guess >= 0 && guess < static_cast<int>(frames.size()) && frames[guess].frame == frame) return guess;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].frame == frame) return static_cast<int>(i);
  return -1;
}

Skeleton parse_skeleton(std::string_view text, const std::filesystem::path& file) {
  Skeleton s;
  LineCursor cur(text);
  std::string_view line;
  bool ended = false;
  while (cur.next(line)) {
    const TextPosition at{&file, cur.line_number()};
    if (trim(line).empty()) continue;
    if (ended) throw ParseError(file, at.line, "", "data after the END line");
    if (trim(line) == "END") { ended = true; continue; }
    const auto f = split_fields(line);
    if (static_cast<int>(f.size()) != 1 + kSkeletonValuesPerLine)
      throw ParseError(file, at.line, "", "expected frame number and " +
                       std::to_string(kSkeletonValuesPerLine) + " values, got " +
                       std::to_string(f.size()) + " fields");
    SkeletonFrame fr;
    fr.frame = parse_int(f[0], at, "frame");
    if (!s.frames.empty() && fr.frame <= s.frames.back().frame)
      throw ParseError(file, at.line, "frame", "frame numbers must increase (" +
                       std::to_string(fr.frame) + " after " + std::to_string(s.frames.back().frame) + ")");
    auto value = [&](int idx) { return parse_double(f[1 + idx], at, field_name(idx)); };
    for (int j = 0; j < kNumOrientedJoints; ++j) {
      auto& js = fr.joints[j];
      const int base = j * 14;
      for (int e = 0; e < 9; ++e) js.orientation(e / 3, e % 3) = value(base + e);
      js.orientation_confidence = value(base + 9);
      js.position = {value(base + 10), value(base + 11), value(base + 12)};
      js.position_confidence = value(base + 13);
    }
    for (int j = 0; j < kNumPositionJoints; ++j) {
      auto& js = fr.joints[kNumOrientedJoints + j];
      const int base = kNumOrientedJoints * 14 + j * 4;
      js.position = {value(base), value(base + 1), value(base + 2)};
      js.position_confidence = value(base + 3);
    }
    s.frames.push_back(fr);
  }
  if (!ended) throw ParseError(file, cur.line_number(), "", "truncated: no END line");
  return s;
}

Skeleton read_skeleton(const std::filesystem::path& file) {
  return parse_skeleton(read_text_file(file), file);
}

std::string format_skeleton(const Skeleton& s) {
  std::string out;
  out.reserve(s.frames.size() * 1400);
  for (const auto& fr : s.frames) {
    out += std::to_string(fr.frame);
    auto put = [&](double v) { out += ','; out += format_double(v); };
    for (int j = 0; j < kNumOrientedJoints; ++j) {
      const auto& js = fr.joints[j];
      for (int e = 0; e < 9; ++e) put(js.orientation(e / 3, e % 3));
      put(js.orientation_confidence);
      for (int e = 0; e < 3; ++e) put(js.position[e]);
      put(js.position_confidence);
    }
    for (int j = kNumOrientedJoints; j < kNumJoints; ++j) {
      const auto& js = fr.joints[j];
      for (int e = 0; e < 3; ++e) put(js.position[e]);
      put(js.position_confidence);
    }
    out += ",\n";  // trailing comma, as in the dataset
  }
  out += "END\n";
  return out;
}

void write_skeleton(const Skeleton& s, const std::filesystem::path& file) {
  write_text_file(file, format_skeleton(s));
}

}  // namespace afford::raw
