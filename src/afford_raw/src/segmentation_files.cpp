#include "afford_raw/segmentation_files.hpp"

#include "afford_raw/label_files.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

std::vector<VideoSegmentation> parse_segmentation(std::string_view text, const std::filesystem::path& file) {
  std::vector<VideoSegmentation> out;
  LineCursor cur(text);
  std::string_view line;
  while (cur.next(line)) {
    const TextPosition at{&file, cur.line_number()};
    if (trim(line).empty()) continue;
    const auto parts = split_fields(line, ';');
    VideoSegmentation v;
    require_video_id(parts[0], at);
    v.id = std::string(parts[0]);
    if (parts.size() < 2) throw ParseError(file, at.line, "", "video " + v.id + " has no segments");
    for (std::size_t s = 1; s < parts.size(); ++s) {
      const std::string field = "segment " + std::to_string(s);
      const auto colon = parts[s].find(':');
      if (colon == std::string_view::npos)
        throw ParseError(file, at.line, field, "expected <n>:<frames>, got '" + std::string(parts[s]) + "'");
      const int n = parse_int(parts[s].substr(0, colon), at, field + " number");
      if (n != static_cast<int>(s))
        throw ParseError(file, at.line, field, "segments must be numbered 1,2,... in order; got " + std::to_string(n));
      std::vector<int> frames;
      for (auto f : split_fields(parts[s].substr(colon + 1))) {
        const int fr = parse_int(f, at, field + " frame");
        if (fr < 1) throw ParseError(file, at.line, field, "frame numbers start at 1, got " + std::to_string(fr));
        frames.push_back(fr);
      }
      v.segments.push_back(std::move(frames));
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<VideoSegmentation> read_segmentation(const std::filesystem::path& file) {
  return parse_segmentation(read_text_file(file), file);
}

std::string format_segmentation(const std::vector<VideoSegmentation>& videos) {
  std::string out;
  for (const auto& v : videos) {
    out += v.id + ";";
    for (std::size_t s = 0; s < v.segments.size(); ++s) {
      out += std::to_string(s + 1) + ":";
      for (std::size_t i = 0; i < v.segments[s].size(); ++i)
        out += (i ? "," : "") + std::to_string(v.segments[s][i]);
      out += ";";
    }
    out += "\n";
  }
  return out;
}

void write_segmentation(const std::vector<VideoSegmentation>& videos, const std::filesystem::path& file) {
  write_text_file(file, format_segmentation(videos));
}

std::vector<SegmentLabel> parse_segment_labels(std::string_view text, const std::filesystem::path& file) {
  std::vector<SegmentLabel> out;
  const RecordShape shape{"id,seg,subactivity,affordances...", 3};
  for_each_record(text, file, shape, [&](const std::vector<std::string_view>& f, const TextPosition& at) {
    SegmentLabel l;
    require_video_id(f[0], at);
    l.id = std::string(f[0]);
    l.segment = parse_int(f[1], at, "seg");
    if (l.segment < 1) throw ParseError(file, at.line, "seg", "segment numbers start at 1");
    if (f[2].empty()) throw ParseError(file, at.line, "subactivity", "empty");
    l.sub_activity = std::string(f[2]);
    for (std::size_t i = 3; i < f.size(); ++i) {
      if (f[i].empty()) throw ParseError(file, at.line, "affordance of object " + std::to_string(i - 2), "empty");
      l.affordances.emplace_back(f[i]);
    }
    out.push_back(std::move(l));
  });
  return out;
}

std::vector<SegmentLabel> read_segment_labels(const std::filesystem::path& file) {
  return parse_segment_labels(read_text_file(file), file);
}

std::string format_segment_labels(const std::vector<SegmentLabel>& labels) {
  std::string out;
  for (const auto& l : labels) {
    out += l.id + "," + std::to_string(l.segment) + "," + l.sub_activity;
    for (const auto& a : l.affordances) out += "," + a;
    out += "\n";
  }
  return out;
}

void write_segment_labels(const std::vector<SegmentLabel>& labels, const std::filesystem::path& file) {
  write_text_file(file, format_segment_labels(labels));
}

}  // namespace afford::raw
