// The one error type of afford_bag: every failure names the file (or folder) and what is wrong
// with it, e.g. "bag/rec_0.mcap: chunk at byte 4711: zstd: corrupted block".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace afford::bag {

class BagError : public std::runtime_error {
 public:
  BagError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace afford::bag
