#include "afford_launch/launcher.hpp"

#include <composition_interfaces/srv/LoadNode.h>
#include <composition_interfaces/srv/LoadNodePubSubTypes.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <future>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "afford_composition/component_index.hpp"
#include "afford_runtime/names.hpp"
#include "afford_runtime/node.hpp"
#include "afford_runtime/ros_types.hpp"

namespace afford::launch {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::vector<std::string> dirs;
  for (const auto& p : composition::component_prefixes()) dirs.push_back(p + "/bin");
  if (const char* path = std::getenv("PATH")) {
    std::stringstream ss(path);
    std::string d;
    while (std::getline(ss, d, ':')) dirs.push_back(d);
  }
  for (const auto& d : dirs) {
    const fs::path f = fs::path(d) / name;
    if (access(f.c_str(), X_OK) == 0) return f.string();
  }
  throw std::runtime_error("program '" + name + "' not found in any install prefix or $PATH");
}

Launcher::Launcher(LaunchDescription d, std::function<void(const std::string&)> log)
    : d_(std::move(d)), log_(std::move(log)) {}

Launcher::~Launcher() { stop(); }

void Launcher::say(const std::string& m) const {
  if (log_) log_(m);
  else std::cerr << "[launch] " << m << std::endl;
}

pid_t Launcher::spawn(Child& c) {
  std::vector<char*> argv;
  for (auto& a : c.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed for " + c.name);
  if (pid == 0) {
    setpgid(0, 0);  // its own group: tear-down signals the whole subtree
    execv(argv[0], argv.data());
    std::cerr << "[launch] cannot execute " << argv[0] << "\n";
    _exit(127);
  }
  setpgid(pid, pid);
  c.pid = pid;
  say("started " + c.name + " [pid " + std::to_string(pid) + "]: " + c.argv[0]);
  return pid;
}

namespace {
composition_interfaces::srv::LoadNode_Request load_request(const ContainerSpec& c, const ComponentSpec& comp) {
  composition_interfaces::srv::LoadNode_Request req;
  req.package_name(comp.package);
  req.plugin_name(comp.plugin);
  req.node_name(comp.name);
  const std::string ns = comp.name_space.empty() ? c.name_space : comp.name_space;
  req.node_namespace(ns);
  for (const auto& [from, to] : comp.remaps) req.remap_rules().push_back(from + ":=" + to);
  const std::string fqn = runtime::fully_qualified_node_name(ns, comp.name.empty() ? "x" : comp.name);
  runtime::ParameterOverrides params;
  for (const auto& f : comp.parameter_files)
    for (auto& [k, v] : runtime::load_parameter_file(f, fqn)) params[k] = v;
  for (const auto& [k, v] : comp.inline_parameters) params[k] = v;
  for (const auto& [k, v] : params) {
    rcl_interfaces::msg::Parameter p;
    p.name(k);
    p.value(runtime::to_msg(v));
    req.parameters().push_back(p);
  }
  return req;
}
}  // namespace

void Launcher::load_components(int only) {
  using LoadNode = composition_interfaces::srv::LoadNode;
  constexpr auto kDiscovery = 20s, kReplies = 30s;
  auto wanted = [&](size_t i) { return only < 0 || static_cast<int>(i) == only; };
  bool any = false;
  for (size_t i = 0; i < d_.containers.size(); ++i)
    any = any || (wanted(i) && !d_.containers[i].components.empty());
  if (!any) return;
  // Parameter files are read (and their errors reported) before anything is sent.
  std::vector<std::vector<LoadNode::Request>> requests;
  for (size_t i = 0; i < d_.containers.size(); ++i) {
    requests.emplace_back();
    if (!wanted(i)) continue;
    for (const auto& comp : d_.containers[i].components)
      requests.back().push_back(load_request(d_.containers[i], comp));
  }
  runtime::Context::Options o;
  auto ctx = runtime::Context::create(o);
  runtime::NodeOptions no;
  no.start_parameter_services = false;
  no.start_parameter_event_publisher = false;
  auto node = std::make_shared<runtime::Node>(ctx, "launch_" + std::to_string(getpid()), no);
  std::vector<std::shared_ptr<runtime::Client<LoadNode>>> clients;
  std::vector<std::string> names;
  for (const auto& c : d_.containers) {
    names.push_back(runtime::fully_qualified_node_name(c.name_space, c.name));
    clients.push_back(node->create_client<LoadNode>(names.back() + "/_container/load_node"));
  }
  // All containers are discovered in parallel (one deadline), then every request is sent at
  // once: a container serves its requests in the order sent (file order), and their round
  // trips overlap instead of adding up.
  const auto found_by = std::chrono::steady_clock::now() + kDiscovery;
  for (size_t i = 0; i < clients.size(); ++i) {
    if (requests[i].empty()) continue;
    const auto left = std::max<std::chrono::nanoseconds>(found_by - std::chrono::steady_clock::now(), 0ns);
    if (!clients[i]->wait_for_service(left))
      throw std::runtime_error("container " + names[i] + " did not offer load_node within " +
                               std::to_string(kDiscovery.count()) + " s");
  }
  std::vector<std::vector<std::shared_future<LoadNode::Response>>> replies(clients.size());
  for (size_t i = 0; i < clients.size(); ++i) {
    for (size_t k = 0; k < requests[i].size(); ++k) {
      int64_t seq = -1;
      replies[i].push_back(clients[i]->async_send_request(requests[i][k], &seq));
      if (seq < 0)
        throw std::runtime_error("load_node of " + d_.containers[i].components[k].plugin + " into " +
                                 names[i] + ": the request could not be sent");
    }
  }
  const auto answered_by = std::chrono::steady_clock::now() + kReplies;
  for (size_t i = 0; i < clients.size(); ++i) {
    for (size_t k = 0; k < replies[i].size(); ++k) {
      const auto& comp = d_.containers[i].components[k];
      const std::string what = "load_node of " + comp.plugin + " into " + names[i];
      if (replies[i][k].wait_until(answered_by) != std::future_status::ready)
        throw std::runtime_error(what + ": no reply within " + std::to_string(kReplies.count()) + " s");
      const auto& r = replies[i][k].get();
      if (!r.success()) throw std::runtime_error(what + ": " + r.error_message());
      say("loaded " + comp.plugin + " as " + r.full_node_name() + " into " + names[i]);
    }
  }
}

void Launcher::start(int domain_id) {
  if (domain_id >= 0) setenv("ROS_DOMAIN_ID", std::to_string(domain_id).c_str(), 1);
  try {
    // Every process at once, as ros2 launch does: a lifecycle manager waits (discovery_timeout)
    // until its nodes' services appear, so it need not wait for the components to be loaded,
    // and the processes' start-up and discovery overlap.
    for (size_t i = 0; i < d_.containers.size(); ++i) {
      const auto& c = d_.containers[i];
      std::vector<std::string> argv{find_executable("afford_component_container"), "--executor",
                                    c.executor};
      argv.insert(argv.end(), c.arguments.begin(), c.arguments.end());
      argv.insert(argv.end(), {"--ros-args", "-r", "__node:=" + c.name, "-r", "__ns:=" + c.name_space});
      Child ch{c.name, argv, -1, c.respawn, false, static_cast<int>(i)};
      children_.push_back(ch);
      spawn(children_.back());
    }
    for (const auto& p : d_.processes) {
      Child ch{p.name, p.cmd, -1, p.respawn, p.shutdown_on_exit};
      ch.argv[0] = find_executable(ch.argv[0]);
      children_.push_back(ch);
      spawn(children_.back());
    }
    for (const auto& m : d_.managers) {
      Child ch{m.name, {find_executable("afford_lifecycle_manager"), "--ros-args", "-r",
                        "__node:=" + m.name, "-r", "__ns:=" + m.name_space}};
      for (const auto& [k, v] : m.parameters) {
        ch.argv.push_back("-p");
        ch.argv.push_back(k + ":=" + v.to_string());
      }
      children_.push_back(ch);
      spawn(children_.back());
    }
    load_components();
  } catch (...) {
    stop();
    throw;
  }
}

void Launcher::supervise() {
  while (!stop_) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      for (auto& c : children_) {
        if (c.pid != pid) continue;
        c.pid = -1;
        std::string how = WIFEXITED(status) ? "exited with code " + std::to_string(WEXITSTATUS(status))
                          : WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                                : "stopped";
        say("process " + c.name + " [pid " + std::to_string(pid) + "] " + how);
        if (c.shutdown_on_exit && !stop_) {
          exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
          say(c.name + " has on_exit: shutdown: stopping the launch (exit status " +
              std::to_string(exit_code_) + ")");
          stop_ = true;
        } else if (c.respawn && !stop_) {
          std::this_thread::sleep_for(500ms);
          spawn(c);
          if (c.container >= 0) {
            try {
              load_components(c.container);
            } catch (const std::exception& e) {
              say("respawned " + c.name + " but could not load its components: " + e.what());
            }
          }
        }
      }
      continue;
    }
    std::this_thread::sleep_for(20ms);
  }
}

void Launcher::stop(std::chrono::milliseconds grace) {
  stop_ = true;
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
    if (it->pid <= 0) continue;
    kill(-it->pid, SIGINT);
    const auto until = std::chrono::steady_clock::now() + grace;
    bool gone = false;
    while (std::chrono::steady_clock::now() < until) {
      if (waitpid(it->pid, nullptr, WNOHANG) == it->pid) {
        gone = true;
        break;
      }
      std::this_thread::sleep_for(10ms);
    }
    if (!gone) {
      say(it->name + " did not exit within " + std::to_string(grace.count()) + " ms of SIGINT: SIGKILL");
      kill(-it->pid, SIGKILL);
      waitpid(it->pid, nullptr, 0);
    }
    kill(-it->pid, SIGKILL);  // anything the child left in its group
    say("stopped " + it->name);
    it->pid = -1;
  }
}

}  // namespace afford::launch
