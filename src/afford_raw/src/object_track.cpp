#include "afford_raw/object_track.hpp"

#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

int ObjectTrack::index_of(int frame) const {
  const int guess = frame - (frames.empty() ? 0 : frames.front().frame);
  if (guess >= 0 && guess < static_cast<int>(frames.size()) && frames[guess].frame == frame) return guess;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].frame == frame) return static_cast<int>(i);
  return -1;
}

ObjectTrack parse_object_track(std::string_view text, const std::filesystem::path& file) {
  static const char* names[] = {"x1", "y1", "x2", "y2", "t1", "t2", "t3", "t4", "t5", "t6"};
  ObjectTrack t;
  const RecordShape shape{"frame,objId,x1,y1,x2,y2,t1..t6", 12, 12, true};
  for_each_record(text, file, shape, [&](const std::vector<std::string_view>& f, const TextPosition& at) {
    ObjectFrame o;
    o.frame = parse_int(f[0], at, "frame");
    o.object_id = parse_int(f[1], at, "objId");
    for (int i = 0; i < 4; ++i) o.box[i] = parse_double(f[2 + i], at, names[i]);
    for (int i = 0; i < 6; ++i) o.transform[i] = parse_double(f[6 + i], at, names[4 + i]);
    if (!t.frames.empty() && o.frame <= t.frames.back().frame)
      throw ParseError(file, at.line, "frame", "frame numbers must increase");
    t.frames.push_back(o);
  });
  return t;
}

ObjectTrack read_object_track(const std::filesystem::path& file) {
  return parse_object_track(read_text_file(file), file);
}

std::string format_object_track(const ObjectTrack& t) {
  std::string out;
  for (const auto& o : t.frames) {
    out += std::to_string(o.frame) + "," + std::to_string(o.object_id);
    for (double v : o.box) out += "," + format_double(v);
    for (double v : o.transform) out += "," + format_double(v);
    out += "\n";
  }
  return out;
}

void write_object_track(const ObjectTrack& t, const std::filesystem::path& file) {
  write_text_file(file, format_object_track(t));
}

std::filesystem::path object_track_path(const std::filesystem::path& dir, const std::string& id, int k) {
  return dir / (id + "_obj" + std::to_string(k) + ".txt");
}

std::filesystem::path truth_track_path(const std::filesystem::path& dir, const std::string& id, int k) {
  return dir / "objects" / (id + "_obj" + std::to_string(k) + "_truth.txt");
}

}  // namespace afford::raw
