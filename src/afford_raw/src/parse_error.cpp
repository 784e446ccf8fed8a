#include "afford_raw/parse_error.hpp"

namespace afford::raw {

namespace {
std::string compose(const std::filesystem::path& file, int line, const std::string& field,
                    const std::string& problem) {
  std::string m = file.string();
  if (line > 0) m += ":" + std::to_string(line);
  m += ": ";
  if (!field.empty()) m += field + ": ";
  return m + problem;
}
}  // namespace

ParseError::ParseError(const std::filesystem::path& file, int line, const std::string& field,
                       const std::string& problem)
    : std::runtime_error(compose(file, line, field, problem)), file_(file), line_(line),
      field_(field) {}

}  // namespace afford::raw
