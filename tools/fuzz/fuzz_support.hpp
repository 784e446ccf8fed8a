// What every libFuzzer harness shares: the fuzzer's bytes as a file (for APIs that take a path),
// input split into parts, and the rule every harness enforces on errors.
//
// The rule: bad input may only be refused with an exception whose message names the input (the
// file or name the harness passed); anything else (a crash, a sanitizer report, an exception
// that escapes, or one that names nothing, such as std::stoi's "stoi") aborts, so libFuzzer
// keeps the input as a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace afford::fuzz {

// A folder of this process's own (removed at exit), where harnesses write their input files.
inline const std::filesystem::path& scratch_dir() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      const char* tmp = std::getenv("TMPDIR");
      path = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
             ("afford-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static Dir dir;
  return dir.path;
}

// Writes `bytes` to scratch_dir()/relative (its folders created) and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& relative, std::string_view bytes) {
  const auto path = scratch_dir() / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// Empties scratch_dir() (between inputs that write several files).
inline void clear_scratch() {
  for (const auto& entry : std::filesystem::directory_iterator(scratch_dir())) {
    std::filesystem::remove_all(entry.path());
  }
}

// The separator of the harnesses whose input is several files: a line no real file holds,
// written into their dictionaries (`"\x0a=====\x0a"`) so the fuzzer finds it, and used by the
// seeds that join real files the same way.
inline constexpr std::string_view kPartSeparator = "\n=====\n";

// The input split at each occurrence of `separator`.
inline std::vector<std::string_view> split(std::string_view input, std::string_view separator) {
  std::vector<std::string_view> parts;
  for (;;) {
    const auto at = input.find(separator);
    if (at == std::string_view::npos) {
      parts.push_back(input);
      return parts;
    }
    parts.push_back(input.substr(0, at));
    input.remove_prefix(at + separator.size());
  }
}

// The rule above, for an exception caught from a call given `name`.
inline void require_named(const std::exception& e, const std::string& name) {
  const std::string what = e.what();
  if (what.find(name) == std::string::npos) {
    std::fprintf(stderr, "afford-fuzz: error does not name the input '%s': %s\n", name.c_str(),
                 what.c_str());
    std::abort();
  }
}

}  // namespace afford::fuzz
