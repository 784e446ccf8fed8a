// What the bench verbs read of another process from /proc/PID/status: its memory, in MB.
#pragma once

#include <sys/types.h>

#include <fstream>
#include <string>

namespace afford::cli {

// The field `key` of /proc/PID/status ("VmRSS:" now, "VmHWM:" the peak) in MB; -1 when the
// process or the field cannot be read.
inline double proc_status_mb(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string word;
  while (in >> word) {
    if (word == key) {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return -1;
}

}  // namespace afford::cli
