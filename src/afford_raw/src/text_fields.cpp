#include "afford_raw/text_fields.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "afford_files/atomic_write.hpp"
#include "afford_raw/parse_error.hpp"

namespace afford::raw {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  line = trim(line);
  std::size_t start = 0;
  while (true) {
    const std::size_t p = line.find(sep, start);
    if (p == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      break;
    }
    out.push_back(trim(line.substr(start, p - start)));
    start = p + 1;
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();
  return out;
}

double parse_double(std::string_view text, const TextPosition& at, const std::string& field) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    throw ParseError(*at.file, at.line, field, "expected a number, got '" + std::string(text) + "'");
  return v;
}

int parse_int(std::string_view text, const TextPosition& at, const std::string& field) {
  text = trim(text);
  int v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw ParseError(*at.file, at.line, field, "expected an integer, got '" + std::string(text) + "'");
  return v;
}

std::string format_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParseError(file, 0, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text_file(const std::filesystem::path& file, const std::string& text) {
  try {
    files::write_file_atomically(file, text);
  } catch (const files::FileWriteError& e) {
    throw ParseError(file, 0, "", "cannot write: " + e.reason());
  }
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t e = text_.find('\n', pos_);
  if (e == std::string_view::npos) e = text_.size();
  line = text_.substr(pos_, e - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = e + 1;
  ++line_;
  return true;
}

void for_each_record(std::string_view text, const std::filesystem::path& file, const RecordShape& shape,
                     const std::function<void(const std::vector<std::string_view>&, const TextPosition&)>& on_record) {
  LineCursor cur(text);
  std::string_view line;
  while (cur.next(line)) {
    const TextPosition at{&file, cur.line_number()};
    const auto trimmed = trim(line);
    if (trimmed.empty() || (shape.end_marker && trimmed == "END")) continue;
    const auto fields = split_fields(line);
    const std::size_t n = fields.size();
    if (n < shape.min_fields || n > shape.max_fields) {
      const std::string expected =
          shape.min_fields == shape.max_fields
              ? std::to_string(shape.min_fields) + " fields (" + shape.layout + ")"
              : "at least " + std::to_string(shape.min_fields) + " fields (" + shape.layout + ")";
      throw ParseError(file, at.line, "", "expected " + expected + ", got " + std::to_string(n) + " fields");
    }
    on_record(fields, at);
  }
}

}  // namespace afford::raw
