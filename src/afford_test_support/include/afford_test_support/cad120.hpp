// afford_test_support::core. Where tests find the real CAD-120 files: $AFFORD_CAD120_DIR, else ../shared/cad120 beside the
// workspace (compiled in by afford_add_gtest). Tests that need a file call AFFORD_REQUIRE_CAD120
// and are skipped, with a message naming what is missing, when it is absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace afford::testing {

inline std::filesystem::path cad120_dir() {
  if (const char* env = std::getenv("AFFORD_CAD120_DIR"); env && *env) return env;
#ifdef AFFORD_DEFAULT_CAD120_DIR
  return AFFORD_DEFAULT_CAD120_DIR;
#else
  return "../shared/cad120";
#endif
}

inline std::filesystem::path cad120_path(const std::string& relative) {
  return cad120_dir() / relative;
}

}  // namespace afford::testing

// Skips the current test unless <cad120>/relative exists; binds `var` to its full path.
#define AFFORD_REQUIRE_CAD120(var, relative)                                              \
  const std::filesystem::path var = ::afford::testing::cad120_path(relative);             \
  if (!std::filesystem::exists(var))                                                      \
  GTEST_SKIP() << "real CAD-120 data missing: " << var.string()                           \
               << " (set AFFORD_CAD120_DIR or put the data at ../shared/cad120)"
