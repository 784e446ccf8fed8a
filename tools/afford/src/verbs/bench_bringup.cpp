// `afford bench bringup`: bring-up time of a launch file (bringup/pipeline5.yaml: one container
// with five lifecycle components, a lifecycle manager with autostart) against the 1 s goal and
// against a baseline measured in the same run, the runs of both taking turns.
//
// Pipeline run, measured from outside from the start of the run (the container and manager
// processes, their DDS participants, the components, the launcher's own participant and a fresh
// probing participant of this tool are all created inside the interval) until
//   active:    the probe has received, for every node in the manager's node_names, the
//              transition_event whose goal is Active (the headline figure), and
//   is_active: the probe has seen every container's load_node and the manager's is_active
//              answers it true (every bond formed too).
// Baseline run: the same launch with the components left out of the containers and node_names
// out of the manager, measured as is_active. The same processes start, create their
// participants and are discovered, and the manager, with nothing to manage, is active at once.
// That is what any ROS 2 bring-up of these processes pays (fork/exec, library loading,
// participants, discovery), so the ratios show what loading the components and afford's
// lifecycle sequencing (configure, activate, bonds) add to it.
#include <composition_interfaces/srv/LoadNode.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "afford_launch/launcher.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/names.hpp"
#include "afford_runtime/node.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_bringup_verb {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace rt = afford::runtime;
using afford::cli::ExitError;

constexpr double kGoalSeconds = 1.0;
constexpr auto kGiveUp = 60s;

struct Options {
  int runs = 5;
  bool phases = false;
  std::string launch_file = "bringup/pipeline5.yaml";
  int domain = -1;
};

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What happened when during one run, in ms after its start.
class Timeline {
 public:
  explicit Timeline(Clock::time_point t0) : t0_(t0) {}
  void mark(const std::string& what) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0_).count();
    std::lock_guard<std::mutex> lock(m_);
    events_.emplace_back(ms, what);
  }
  void print() {
    std::lock_guard<std::mutex> lock(m_);
    std::sort(events_.begin(), events_.end());
    for (const auto& [ms, what] : events_) std::printf("  %8.1f ms  %s\n", ms, what.c_str());
  }

 private:
  Clock::time_point t0_;
  std::mutex m_;
  std::vector<std::pair<double, std::string>> events_;
};

// The same launch without what afford's bring-up does beyond starting the processes.
afford::launch::LaunchDescription baseline_of(afford::launch::LaunchDescription d) {
  for (auto& c : d.containers) c.components.clear();
  for (auto& m : d.managers) m.parameters.erase("node_names");
  return d;
}

struct Sample {
  bool up = false;
  double active_s = -1, is_active_s = -1;
};

// What this tool makes at the start of each run, as a launcher makes its own participant then:
// a fresh participant with a transition_event reader for every managed node (an event sent
// before its reader matched the writer is not seen) and clients of every container's load_node
// and of the manager's is_active. Fresh, not made once beforehand: an old participant is slow to
// match a new process's endpoints (often 1-3 s with Fast DDS 2.9, SEDP repairs once a second),
// which swamped both figures and missed transition events.
struct Prober {
  using OnTransition = std::function<void(const std::string& node, uint8_t goal_state)>;
  Prober(const afford::launch::LaunchDescription& d, const std::vector<std::string>& nodes, int domain,
         const OnTransition& on_transition) {
    rt::Context::Options co;
    co.domain_id = domain;
    ctx = rt::Context::create(co);
    rt::NodeOptions no;
    no.start_parameter_services = false;
    no.start_parameter_event_publisher = false;
    node = std::make_shared<rt::Node>(ctx, "bench_bringup", no);
    rt::SubscriptionOptions so;
    so.on_listener_thread = true;
    for (const auto& n : nodes)
      transitions.push_back(node->create_subscription<lifecycle_msgs::msg::TransitionEvent>(
          (n.front() == '/' ? n : "/" + n) + "/transition_event", rt::QoS(10),
          [on_transition, n](const lifecycle_msgs::msg::TransitionEvent& e) { on_transition(n, e.goal_state().id()); },
          so));
    const auto& manager = d.managers.front();
    is_active = node->create_client<std_srvs::srv::Trigger>(
        rt::fully_qualified_node_name(manager.name_space, manager.name) + "/is_active");
    for (const auto& c : d.containers)
      load_node.push_back(node->create_client<composition_interfaces::srv::LoadNode>(
          rt::fully_qualified_node_name(c.name_space, c.name) + "/_container/load_node"));
  }
  std::shared_ptr<rt::Context> ctx;
  std::shared_ptr<rt::Node> node;
  std::vector<std::shared_ptr<void>> transitions;
  std::shared_ptr<rt::Client<std_srvs::srv::Trigger>> is_active;
  std::vector<std::shared_ptr<rt::Client<composition_interfaces::srv::LoadNode>>> load_node;
};

// The runs of one benchmark and what their transition events say.
class Observer {
 public:
  Observer(const Options& o, const afford::launch::LaunchDescription& d)
      : domain_(o.domain), names_(d.managers.front().parameters.at("node_names").get<std::vector<std::string>>()) {}

  // One run of `d`: from its start until it is up (see the file's comment); the launcher's
  // destructor stops every process of the run before this returns.
  Sample measure(const afford::launch::LaunchDescription& d, bool pipeline, bool phases) {
    const auto t0 = Clock::now();
    Timeline tl(t0);
    {
      std::lock_guard<std::mutex> lock(m_);
      active_at_.clear();
      timeline_ = &tl;
    }
    Sample s;
    // The pipeline's node names in both runs: the baseline makes the same readers.
    Prober probe(d, names_, domain_, [this](const std::string& n, uint8_t goal) { on_transition(n, goal); });
    afford::launch::Launcher l(d, [&](const std::string& msg) { tl.mark("launch: " + msg.substr(0, msg.find(" [pid"))); });
    l.start(domain_);  // a pipeline's start returns when its components are loaded
    bool containers = false;
    while (!containers && Clock::now() - t0 < kGiveUp)
      containers = std::all_of(probe.load_node.begin(), probe.load_node.end(),
                               [](const auto& c) { return c->wait_for_service(100ms); });
    if (containers) tl.mark("every container's load_node discovered");
    bool seen = false, answered = false;
    while (containers && !s.up && Clock::now() - t0 < kGiveUp) {
      if (!probe.is_active->wait_for_service(100ms)) continue;
      if (!seen) tl.mark("is_active service discovered");
      seen = true;
      // The manager answers in a few ms; a reply sent before the manager has discovered our
      // reply reader is lost, so ask again soon.
      const auto reply = probe.is_active->call(std_srvs::srv::Trigger_Request(), 250ms);
      s.up = reply && reply->success();
      if (reply && !answered) tl.mark("is_active answers (first reply)");
      answered = answered || reply;
      if (!s.up) std::this_thread::sleep_for(2ms);
    }
    s.is_active_s = seconds_since(t0);
    tl.mark(s.up ? "is_active answers true" : "given up");
    {
      std::lock_guard<std::mutex> lock(m_);
      timeline_ = nullptr;
      if (pipeline && active_at_.size() == names_.size()) {
        Clock::time_point last = t0;
        for (const auto& [n, t] : active_at_) last = std::max(last, t);
        s.active_s = std::chrono::duration<double>(last - t0).count();
      }
    }
    if (phases) tl.print();
    return s;
  }

  std::size_t nodes() const { return names_.size(); }

 private:
  // On a listener thread of the current run's prober.
  void on_transition(const std::string& n, uint8_t goal) {
    using afford::lifecycle::state::kActive;
    using afford::lifecycle::state::kInactive;
    if (goal != kInactive && goal != kActive) return;
    std::lock_guard<std::mutex> lock(m_);
    if (!timeline_) return;
    timeline_->mark(n + (goal == kActive ? " active" : " configured"));
    if (goal == kActive) active_at_.emplace(n, Clock::now());
  }

  int domain_;
  std::vector<std::string> names_;
  // Written by the transition_event callbacks (listener threads), read by the run loop.
  std::mutex m_;
  Timeline* timeline_ = nullptr;  // the current run's
  std::map<std::string, Clock::time_point> active_at_;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}
double maximum(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

void run(const Options& o) {
  const auto pipeline = afford::launch::load_launch_file(o.launch_file);
  if (pipeline.managers.size() != 1)
    throw ExitError{2, o.launch_file + ": needs exactly one lifecycle_manager (it has " +
                           std::to_string(pipeline.managers.size()) + ")"};
  if (!pipeline.managers.front().parameters.count("node_names"))
    throw ExitError{2, o.launch_file + ": its lifecycle_manager has no node_names"};
  const auto baseline = baseline_of(pipeline);
  Observer observer(o, pipeline);

  const std::string load_before = load_average();
  std::vector<double> base, actives, is_actives;
  int failed = 0;
  for (int r = 1; r <= o.runs; ++r) {
    // Baseline first, then the pipeline, in every run: both see the same load.
    if (o.phases) std::printf("run %d, baseline:\n", r);
    const Sample b = observer.measure(baseline, false, o.phases);
    if (o.phases) std::printf("run %d, pipeline:\n", r);
    Sample p = observer.measure(pipeline, true, o.phases);
    if (!b.up || !p.up) {
      ++failed;
      std::printf("run %d: NOT up within %lld s (baseline %s, pipeline %s)\n", r,
                  static_cast<long long>(kGiveUp.count()), b.up ? "up" : "not up", p.up ? "up" : "not up");
      std::fflush(stdout);
      continue;
    }
    const bool missed = p.active_s < 0;
    // A transition_event sent before our reader matched its writer is not seen.
    if (missed) p.active_s = p.is_active_s;
    std::printf("run %d: baseline up after %.3f s; all %zu active after %.3f s%s, is_active after %.3f s\n", r,
                b.is_active_s, observer.nodes(), p.active_s,
                missed ? " (an Active transition_event was missed: its is_active time)" : "", p.is_active_s);
    std::fflush(stdout);
    base.push_back(b.is_active_s);
    actives.push_back(p.active_s);
    is_actives.push_back(p.is_active_s);
  }
  if (failed) throw ExitError{1, std::to_string(failed) + " of " + std::to_string(o.runs) + " runs did not come up"};
  const double mb = median(base), ma = median(actives), mi = median(is_actives);
  std::printf("bring-up of %s (%zu components), N = %d:\n", o.launch_file.c_str(), observer.nodes(), o.runs);
  std::printf("  baseline (same processes, no components): median %.3f s, max %.3f s\n", mb, maximum(base));
  std::printf("  all active:  median %.3f s, max %.3f s = %.2fx the baseline, %.2fx the %.0f s goal (%s)\n", ma,
              maximum(actives), ma / mb, ma / kGoalSeconds, kGoalSeconds, ma < kGoalSeconds ? "met" : "NOT met");
  std::printf("  is_active:   median %.3f s, max %.3f s = %.2fx the baseline\n", mi, maximum(is_actives), mi / mb);
  std::printf("  load average (1, 5, 15 min) before %s, after %s\n", load_before.c_str(), load_average().c_str());
}

void add_bench_bringup(CLI::App& root) {
  auto* cmd = afford::cli::bench_command(root)->add_subcommand(
      "bringup",
      "Bring-up time of a launch file (default: 5 lifecycle components in one container) until\n"
      "every node's Active transition event and until the manager's is_active answers true,\n"
      "against the 1 s goal and a baseline of the same run: the same processes without components\n"
      "and with nothing to manage (processes, participants, discovery: what any ROS 2 bring-up\n"
      "pays), so the ratio is what loading and lifecycle sequencing add. Runs of both take turns;\n"
      "prints each run, median and max, the ratios and the load average");
  auto o = std::make_shared<Options>();
  cmd->add_option("--runs", o->runs, "Runs of the baseline and of the pipeline")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--phases", o->phases,
                "Also print, per run, when each process was started and each component loaded, "
                "configured and active (ms after the start)");
  cmd->add_option("--launch", o->launch_file, "Launch file with exactly one lifecycle_manager")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  cmd->add_option("--domain", o->domain, "ROS_DOMAIN_ID (default: inherited)");
  cmd->callback([o] {
    try {
      run(*o);
    } catch (const ExitError&) {
      throw;
    } catch (const std::exception& e) {
      throw ExitError{1, std::string("bench bringup: ") + e.what()};
    }
  });
}

AFFORD_REGISTER_VERB("bench bringup", add_bench_bringup);

}  // namespace bench_bringup_verb
