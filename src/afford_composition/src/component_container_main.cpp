// afford_component_container: an empty container process; load components into it with
// `afford component load` or a launch file. Options (before or after --ros-args):
//   --executor single|multi|isolated   (default single; rclcpp's component_container,
//                                       component_container_mt, component_container_isolated)
//   --threads N                        (multi: threads, default one per core)
//   --keep-memory SECONDS              (default 5; 0 = off; else >= 0.1): every SECONDS give freed heap pages
//                                       back and claim Fast DDS's shared-memory segments whole,
//                                       so bursts leave the RSS flat (memory_keeper.hpp)
// The node is named ComponentManager unless remapped (--ros-args -r __node:=my_container).
#include <malloc.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "afford_composition/component_manager.hpp"
#include "afford_composition/memory_keeper.hpp"

namespace {

// Camera pipelines allocate and free frame-sized buffers (images of 0.6-0.9 MB, point clouds of
// up to 15 MB) many times a frame. With glibc's defaults each one above the (dynamic) mmap
// threshold is mapped and unmapped, and a freed heap top beyond 128 KB is trimmed, so every frame
// pays page faults on fresh pages: a fifth of the RGB-D container's time (`afford bench pipeline
// --recordings`). Fixed thresholds keep those buffers in the heap for reuse. One arena: a thread's
// own arena gives the free end of its heap back only beyond the trim threshold, and malloc_trim
// does not trim it, so a burst received on Fast DDS's threads stayed resident (36 MB after a
// 300 ms stall, `afford bench soak`); the main arena's end is trimmed by the MemoryKeeper.
// GLIBC_TUNABLES in the environment, when set, is left to decide instead.
void keep_frame_buffers_in_the_heap() {
  if (std::getenv("GLIBC_TUNABLES")) return;
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_ARENA_MAX, 1);
}

// "--keep-memory 2.5": 0 (off) or seconds >= 0.1, or an error naming the option and the value.
// A positive period under 0.1 s is refused: each round walks /proc/self/maps and trims the heap,
// so such a period is a busy loop (one under 1 ms would be 0 ms: no wait at all).
double seconds_option(const std::string& option, const std::string& value) {
  std::size_t used = 0;
  double s = -1;
  try {
    s = std::stod(value, &used);
  } catch (const std::exception&) {
  }
  if (used != value.size() || !(s == 0 || s >= 0.1))
    throw std::invalid_argument(option + " takes 0 (off) or seconds >= 0.1, not '" + value + "'");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  keep_frame_buffers_in_the_heap();
  try {
    auto ctx = afford::runtime::Context::create(argc, argv);
    auto kind = afford::composition::ExecutorKind::Single;
    size_t threads = 0;
    double keep_memory_s = 5.0;
    const auto& rest = ctx->arguments().unparsed;
    for (size_t i = 0; i < rest.size(); ++i) {
      if (rest[i] == "--executor" && i + 1 < rest.size()) {
        kind = afford::composition::executor_kind_from_string(rest[++i]);
      } else if (rest[i] == "--threads" && i + 1 < rest.size()) {
        threads = std::stoul(rest[++i]);
      } else if (rest[i] == "--keep-memory" && i + 1 < rest.size()) {
        keep_memory_s = seconds_option("--keep-memory", rest[++i]);
      } else if (rest[i] == "--help" || rest[i] == "-h") {
        std::cout << "usage: afford_component_container [--executor single|multi|isolated] "
                     "[--threads N] [--keep-memory SECONDS (default 5, 0 = off, else >= 0.1)] [--ros-args ...]\n";
        return 0;
      } else {
        throw std::invalid_argument("unknown argument '" + rest[i] + "' (see --help)");
      }
    }
    std::unique_ptr<afford::composition::MemoryKeeper> keeper;
    if (keep_memory_s > 0) {
      afford::composition::MemoryKeeperOptions options;
      options.period = std::chrono::milliseconds(static_cast<long>(keep_memory_s * 1000));
      keeper = std::make_unique<afford::composition::MemoryKeeper>(options);
    }
    auto manager = std::make_shared<afford::composition::ComponentManager>(ctx, kind, threads);
    manager->spin();
  } catch (const std::exception& e) {
    std::cerr << "afford_component_container: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
