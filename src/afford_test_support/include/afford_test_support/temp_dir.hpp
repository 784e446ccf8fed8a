// afford_test_support::core: a fresh temporary folder for one test, removed (with what is in it)
// when the object goes. Unique per process and object: ctest runs test binaries in parallel.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace afford::testing {

struct TempDir {
  std::filesystem::path path;

  explicit TempDir(const std::string& prefix = "afford_test") {
    static std::atomic<unsigned> serial{0};
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::filesystem::path operator/(const std::string& name) const { return path / name; }
  // Writes `text` to <path>/<name> (binary, as given) and returns that path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return path / name;
  }
};

}  // namespace afford::testing
