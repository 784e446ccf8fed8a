#include "afford_raw/label_files.hpp"

#include <cctype>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

bool is_video_id(std::string_view id) {
  if (id.size() != 10) return false;
  for (char c : id) if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

void require_video_id(std::string_view id, const TextPosition& at) {
  if (!is_video_id(id))
    throw ParseError(*at.file, at.line, "id", "expected a 10-digit video id, got '" + std::string(id) + "'");
}

namespace {
void check_name(std::string_view s, const TextPosition& at, const std::string& field) {
  if (s.empty()) throw ParseError(*at.file, at.line, field, "empty");
}
}  // namespace

std::vector<ActivityLabel> parse_activity_labels(std::string_view text, const std::filesystem::path& file) {
  std::vector<ActivityLabel> out;
  const RecordShape shape{"id,activity,subject,1:object,...", 3, RecordShape::kOpenEnded, true};
  for_each_record(text, file, shape, [&](const std::vector<std::string_view>& f, const TextPosition& at) {
    ActivityLabel a;
    require_video_id(f[0], at);
    a.id = std::string(f[0]);
    check_name(f[1], at, "activity");
    a.activity = std::string(f[1]);
    if (f[2].substr(0, 7) != "subject")
      throw ParseError(file, at.line, "subject", "expected subject<N>, got '" + std::string(f[2]) + "'");
    a.subject = parse_int(f[2].substr(7), at, "subject");
    for (std::size_t i = 3; i < f.size(); ++i) {
      const std::string field = "object " + std::to_string(i - 2);
      const auto colon = f[i].find(':');
      if (colon == std::string_view::npos)
        throw ParseError(file, at.line, field, "expected k:type, got '" + std::string(f[i]) + "'");
      const int k = parse_int(f[i].substr(0, colon), at, field + " index");
      if (k != static_cast<int>(i) - 2)
        throw ParseError(file, at.line, field, "objects must be numbered 1,2,... in order; got " + std::to_string(k));
      const auto type = trim(f[i].substr(colon + 1));
      check_name(type, at, field + " type");
      a.object_types.emplace_back(type);
    }
    out.push_back(std::move(a));
  });
  return out;
}

std::vector<ActivityLabel> read_activity_labels(const std::filesystem::path& file) {
  return parse_activity_labels(read_text_file(file), file);
}

std::string format_activity_labels(const std::vector<ActivityLabel>& labels) {
  std::string out;
  for (const auto& a : labels) {
    out += a.id + "," + a.activity + ",subject" + std::to_string(a.subject) + ",";
    for (std::size_t k = 0; k < a.object_types.size(); ++k)
      out += std::to_string(k + 1) + ":" + a.object_types[k] + ",";
    out += "\n";
  }
  return out;
}

void write_activity_labels(const std::vector<ActivityLabel>& labels, const std::filesystem::path& file) {
  write_text_file(file, format_activity_labels(labels));
}

std::vector<LabeledInterval> parse_labeling(std::string_view text, const std::filesystem::path& file) {
  std::vector<LabeledInterval> out;
  const RecordShape shape{"id,start,end,subactivity,affordances...", 4, RecordShape::kOpenEnded, true};
  for_each_record(text, file, shape, [&](const std::vector<std::string_view>& f, const TextPosition& at) {
    LabeledInterval l;
    require_video_id(f[0], at);
    l.id = std::string(f[0]);
    l.start_frame = parse_int(f[1], at, "startFrame");
    l.end_frame = parse_int(f[2], at, "endFrame");
    if (l.start_frame < 1 || l.end_frame < l.start_frame)
      throw ParseError(file, at.line, "endFrame", "bad frame range " + std::to_string(l.start_frame) + ".." +
                       std::to_string(l.end_frame));
    check_name(f[3], at, "subactivity");
    l.sub_activity = std::string(f[3]);
    for (std::size_t i = 4; i < f.size(); ++i) {
      check_name(f[i], at, "affordance of object " + std::to_string(i - 3));
      l.affordances.emplace_back(f[i]);
    }
    out.push_back(std::move(l));
  });
  return out;
}

std::vector<LabeledInterval> read_labeling(const std::filesystem::path& file) {
  return parse_labeling(read_text_file(file), file);
}

std::string format_labeling(const std::vector<LabeledInterval>& intervals) {
  std::string out;
  for (const auto& l : intervals) {
    out += l.id + "," + std::to_string(l.start_frame) + "," + std::to_string(l.end_frame) + "," + l.sub_activity;
    for (const auto& a : l.affordances) out += "," + a;
    out += "\n";
  }
  return out;
}

void write_labeling(const std::vector<LabeledInterval>& intervals, const std::filesystem::path& file) {
  write_text_file(file, format_labeling(intervals));
}

}  // namespace afford::raw
