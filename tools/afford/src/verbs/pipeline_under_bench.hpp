// What both pipeline benches (bench_pipeline.cpp: real features; bench_pipeline_rgbd.cpp: RGB-D)
// share: a launch file run without its processes (the bench is its own report), an observer node
// in the container's namespace to subscribe with before the launch starts, the container's pid
// for its peak RSS, and the paper's end-to-end figure they are printed against.
#pragma once

#include <sys/types.h>

#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "afford_launch/launcher.hpp"
#include "afford_runtime/node.hpp"
#include "verbs/proc_status.hpp"

namespace afford::cli {

constexpr double kPaperEndToEndFps = 16.0;   // paper: RGB-D to labels, features included, 2.93 GHz CPU

class PipelineUnderBench {
 public:
  PipelineUnderBench(const std::string& launch_file, const std::map<std::string, std::string>& arguments,
                     int domain, const std::string& observer_name)
      : description_(launch::load_launch_file(launch_file, arguments)), domain_(domain) {
    description_.processes.clear();
    if (description_.containers.empty()) throw std::runtime_error(launch_file + ": no container to measure");
    runtime::Context::Options co;
    co.domain_id = domain;
    context_ = runtime::Context::create(co);
    runtime::NodeOptions no;
    no.name_space = description_.containers.front().name_space;
    no.start_parameter_services = false;
    observer_ = std::make_shared<runtime::Node>(context_, observer_name, no);
  }

  // Subscribe here before start(), so that nothing published is missed.
  runtime::Node& observer() { return *observer_; }

  void start() {
    launcher_ = std::make_unique<launch::Launcher>(
        description_, [](const std::string& m) { std::cerr << "[launch] " << m << "\n"; });
    launcher_->start(domain_);
    for (const auto& c : launcher_->children())
      if (c.name == description_.containers.front().name) container_ = c.pid;
  }

  // The container's peak RSS so far (read before stop()).
  double container_peak_rss_mb() const { return container_ > 0 ? proc_status_mb(container_, "VmHWM:") : -1; }

  void stop() {
    if (launcher_) launcher_->stop();
  }

 private:
  launch::LaunchDescription description_;
  int domain_;
  std::shared_ptr<runtime::Context> context_;
  std::shared_ptr<runtime::Node> observer_;
  std::unique_ptr<launch::Launcher> launcher_;
  pid_t container_ = -1;
};

}  // namespace afford::cli
