#include "afford_runtime/logger.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace afford::runtime {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::Info)};
std::mutex g_out;

const char* label(LogLevel l) {
  switch (l) {
    case LogLevel::Debug: return "DEBUG";
    case LogLevel::Info: return "INFO";
    case LogLevel::Warn: return "WARN";
    case LogLevel::Error: return "ERROR";
    default: return "FATAL";
  }
}
}  // namespace

LogLevel log_level_from_string(const std::string& s) {
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  if (l == "debug") return LogLevel::Debug;
  if (l == "info") return LogLevel::Info;
  if (l == "warn" || l == "warning") return LogLevel::Warn;
  if (l == "error") return LogLevel::Error;
  if (l == "fatal") return LogLevel::Fatal;
  throw std::invalid_argument("log level '" + s + "' is not debug, info, warn, error or fatal");
}

void Logger::log(LogLevel level, const std::string& message) const {
  if (static_cast<int>(level) < g_level.load()) return;
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  std::lock_guard<std::mutex> lock(g_out);
  std::fprintf(stderr, "[%s] [%lld.%09lld] [%s]: %s\n", label(level),
               static_cast<long long>(ns / 1000000000), static_cast<long long>(ns % 1000000000),
               name_.c_str(), message.c_str());
}

void Logger::set_level(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel Logger::level() { return static_cast<LogLevel>(g_level.load()); }

}  // namespace afford::runtime
