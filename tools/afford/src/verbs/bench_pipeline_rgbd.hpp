// `afford bench pipeline --recordings DIR`: the RGB-D path (bringup/assist_rgbd.yaml) end to end,
// in bench_pipeline_rgbd.cpp; bench_pipeline.cpp hands over to it.
#pragma once

#include <sys/types.h>

#include <fstream>
#include <string>

namespace afford::cli {

// Shared by both pipeline benches.
constexpr double kPaperEndToEndFps = 16.0;   // paper: RGB-D to labels, features included, 2.93 GHz CPU

// VmHWM of a process in MB (-1 when it cannot be read).
inline double peak_rss_mb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return -1;
}

struct RgbdBenchOptions {
  std::string launch_file = "bringup/assist_rgbd.yaml";
  std::string model, recordings, detector;
  double rate = 0;
  int domain = -1;
  double timeout = 1800;
};

void run_rgbd_pipeline_bench(const RgbdBenchOptions& options);

}  // namespace afford::cli
