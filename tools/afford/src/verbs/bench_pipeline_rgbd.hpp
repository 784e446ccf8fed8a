// `afford bench pipeline --recordings DIR`: the RGB-D path (bringup/assist_rgbd.yaml) end to end,
// in bench_pipeline_rgbd.cpp; bench_pipeline.cpp hands over to it.
#pragma once

#include <string>

namespace afford::cli {

struct RgbdBenchOptions {
  std::string launch_file = "bringup/assist_rgbd.yaml";
  std::string model, recordings, detector;
  double rate = 0;
  int domain = -1;
  double timeout = 1800;
  std::string outputs;   // file for the object tracks and final labels ("" = none)
};

void run_rgbd_pipeline_bench(const RgbdBenchOptions& options);

}  // namespace afford::cli
