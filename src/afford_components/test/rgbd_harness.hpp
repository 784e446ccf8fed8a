// Shared by the RGB-D stage tests: simulated recordings written for the test, a context on a
// test domain with nodes spun by one executor, inboxes that keep what a topic delivered.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "afford_runtime/executor.hpp"
#include "afford_simulator/simulator.hpp"
#include "afford_test_support/temp_dir.hpp"
#include "afford_test_support/wait_until.hpp"

namespace rgbd_test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// One activity's videos for the chosen subject styles (0..3 = subjects 1, 3, 4, 5), PNG RGB-D for
// the first `image_frames` frames, in a folder of this process's that goes when the process ends
// (tests kept every simulated folder in /tmp before: dozens a full run).
inline fs::path simulate(const std::string& name, std::vector<int> styles, int image_frames = 0,
                         const std::string& activity = "microwaving_food") {
  static const afford::testing::TempDir root("afford_rgbd_recordings");
  const fs::path out = root / name;
  fs::remove_all(out);
  afford::simulator::DatasetOptions o;
  o.activities = {afford::simulator::activity_by_name(activity)};
  const auto all = afford::simulator::default_styles();
  for (int s : styles) o.styles.push_back(all[s]);
  o.rgbd = image_frames > 0 ? afford::simulator::RgbdOutput::Png : afford::simulator::RgbdOutput::None;
  o.rgbd_max_frames = image_frames;
  afford::simulator::simulate_dataset(out, o);
  return out;
}

template <typename T>
struct Inbox {
  std::mutex mutex;
  std::vector<std::pair<T, std::chrono::steady_clock::time_point>> got;
  std::shared_ptr<afford::runtime::Subscription<T>> sub;
  void listen(afford::runtime::Node& node, const std::string& topic, const afford::runtime::QoS& qos) {
    afford::runtime::SubscriptionOptions o;
    o.on_listener_thread = true;
    sub = node.create_subscription<T>(topic, qos, [this](const T& m) {
      std::lock_guard<std::mutex> lock(mutex);
      got.emplace_back(m, std::chrono::steady_clock::now());
    }, o);
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return got.size();
  }
};

// A context, a collector node and an executor spinning the nodes added, in one namespace.
struct Bench {
  std::shared_ptr<afford::runtime::Context> ctx;
  std::string ns;
  std::shared_ptr<afford::runtime::Node> collector;
  std::unique_ptr<afford::runtime::Executor> executor;
  std::thread spinner;

  explicit Bench(int domain) {
    afford::runtime::Context::Options co;
    co.domain_id = domain;
    ctx = afford::runtime::Context::create(co);
    ns = "/rgbd_test_" + std::to_string(::getpid());
    collector = std::make_shared<afford::runtime::Node>(ctx, "collector", options());
    executor = std::make_unique<afford::runtime::Executor>(ctx, 1);
  }
  afford::runtime::NodeOptions options(afford::runtime::ParameterOverrides params = {}) const {
    afford::runtime::NodeOptions o;
    o.name_space = ns;
    o.parameter_overrides = std::move(params);
    return o;
  }
  template <typename N>
  std::shared_ptr<N> add(afford::runtime::ParameterOverrides params) {
    auto n = std::make_shared<N>(ctx, options(std::move(params)));
    executor->add_node(n);
    return n;
  }
  void spin() { spinner = std::thread([this] { executor->spin(); }); }
  ~Bench() {
    executor->cancel();
    if (spinner.joinable()) spinner.join();
    ctx->shutdown("test over");
  }
};

inline bool wait_for(const std::function<bool()>& done, std::chrono::seconds limit) {
  return afford::testing::wait_until(done, limit);
}

}  // namespace rgbd_test
