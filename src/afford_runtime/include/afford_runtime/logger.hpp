// A named logger per node, printing rclcpp's console format to stderr:
//   [INFO] [1700000000.123456789] [robot.camera]: message
#pragma once

#include <string>

namespace afford::runtime {

enum class LogLevel { Debug = 10, Info = 20, Warn = 30, Error = 40, Fatal = 50 };

// Parses "debug", "info", "warn", "error", "fatal" (any case); throws std::invalid_argument.
LogLevel log_level_from_string(const std::string& s);

class Logger {
 public:
  explicit Logger(std::string name = "afford") : name_(std::move(name)) {}
  const std::string& name() const { return name_; }
  Logger get_child(const std::string& suffix) const { return Logger(name_ + "." + suffix); }

  void log(LogLevel level, const std::string& message) const;
  void debug(const std::string& m) const { log(LogLevel::Debug, m); }
  void info(const std::string& m) const { log(LogLevel::Info, m); }
  void warn(const std::string& m) const { log(LogLevel::Warn, m); }
  void error(const std::string& m) const { log(LogLevel::Error, m); }

  // The process-wide threshold (from --ros-args --log-level); messages below it are dropped.
  static void set_level(LogLevel level);
  static LogLevel level();

 private:
  std::string name_;
};

}  // namespace afford::runtime
