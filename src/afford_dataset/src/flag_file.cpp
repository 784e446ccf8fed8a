#include "flag_file.hpp"

#include <fstream>

#include "afford_dataset/error.hpp"
#include "afford_files/atomic_write.hpp"

namespace afford::dataset::detail {

namespace fs = std::filesystem;

namespace {
fs::path file_of(const fs::path& features, const char* name) {
  std::error_code ec;
  const fs::path dir = fs::is_directory(features, ec) ? features : features.parent_path();
  return dir / name;
}
}  // namespace

void write_flag_file(const fs::path& folder, const FlagFile& f, bool value) {
  const fs::path file = folder / f.file;
  try {
    files::write_file_atomically(file, std::string(f.magic) + "\n" + f.key + ": " + (value ? "yes" : "no") + "\n");
  } catch (const files::FileWriteError& e) {
    throw Error(file.string(), "", std::string("cannot write the ") + f.key + " record: " + e.reason());
  }
}

std::optional<bool> read_flag_file(const fs::path& features, const FlagFile& f) {
  const fs::path file = file_of(features, f.file);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  std::string magic, line;
  const std::string key = std::string(f.key) + ": ";
  if (!in || !std::getline(in, magic)) throw Error(file.string(), "", "unreadable or empty");
  if (magic != f.magic)
    throw Error(file.string(), "", "expected '" + std::string(f.magic) + "' on line 1, found '" + magic.substr(0, 40) + "'");
  if (!std::getline(in, line) || line.rfind(key, 0) != 0)
    throw Error(file.string(), "", "line 2 must be '" + key + "yes' or '" + key + "no'");
  const std::string value = line.substr(key.size());
  if (value == "yes") return true;
  if (value == "no") return false;
  throw Error(file.string(), "", std::string(f.key) + " must be yes or no, found '" + value.substr(0, 40) + "'");
}

}  // namespace afford::dataset::detail
