// Line and field helpers shared by the comma-separated raw readers: they turn a bad number into a
// ParseError that names the file, line and field instead of a silent 0.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace afford::raw {

// Where a reader is, for error messages.
struct TextPosition {
  const std::filesystem::path* file;
  int line;
};

// Splits on `sep`, trimming spaces, tabs and a trailing '\r'. A single trailing empty field
// (from a trailing separator, as in the real files) is dropped.
std::vector<std::string_view> split_fields(std::string_view line, char sep = ',');

std::string_view trim(std::string_view s);

double parse_double(std::string_view text, const TextPosition& at, const std::string& field);
int parse_int(std::string_view text, const TextPosition& at, const std::string& field);

// Shortest text that reads back to exactly `v` (std::to_chars), so writers round-trip.
std::string format_double(double v);

// Reads a whole text file; ParseError (line 0) when it cannot be opened.
std::string read_text_file(const std::filesystem::path& file);
// Writes atomically (afford_files: a temporary name, fsync, rename): a reader sees the old file
// or the whole new one. Throws ParseError naming the file and the reason (e.g. a full disk).
void write_text_file(const std::filesystem::path& file, const std::string& text);

// Iterates lines of a text buffer (1-based line numbers), without copying.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool next(std::string_view& line);  // false at the end
  int line_number() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

// The shape of one record of a comma-separated file, for for_each_record.
struct RecordShape {
  static constexpr std::size_t kOpenEnded = std::numeric_limits<std::size_t>::max();
  const char* layout;              // the fields as a user reads them, e.g. "frame,x,y,z,points"
  std::size_t min_fields;
  std::size_t max_fields = kOpenEnded;
  bool end_marker = false;         // the authors' files may end with a line "END": skip it
};

// Calls on_record(fields, position) for every record of `text`: every line but blank ones (and
// "END" when shape.end_marker), after checking its field count, so each reader states its shape
// once and a short or long line is a ParseError naming the file, the line and the layout.
void for_each_record(std::string_view text, const std::filesystem::path& file, const RecordShape& shape,
                     const std::function<void(const std::vector<std::string_view>&, const TextPosition&)>& on_record);

}  // namespace afford::raw
