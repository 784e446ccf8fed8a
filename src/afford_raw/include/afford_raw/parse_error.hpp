// The one error type of the raw readers: it names the file, the line (1-based, 0 when the problem
// is not on one line) and the field, so a user can open the file and see what is wrong.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace afford::raw {

class ParseError : public std::runtime_error {
 public:
  ParseError(const std::filesystem::path& file, int line, const std::string& field,
             const std::string& problem);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string field_;
};

}  // namespace afford::raw
