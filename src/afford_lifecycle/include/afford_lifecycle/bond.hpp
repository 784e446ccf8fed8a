// A bond (ros/bond_core's protocol, as nav2 uses it): both ends publish bond/msg/Status on
// topic `bond` every heartbeat_period with the bond's id (the managed node's name), their own
// instance_id and active=true. A side is "formed" once it has heard the peer, and "broken" when
// the peer has been silent for heartbeat_timeout or said active=false. The heartbeat runs on a
// thread of its own and the status arrives on Fast DDS's listener thread, so a bond keeps beating
// (and watching) even while the node's executor is busy.
// The DDS endpoints are made once, in the constructor, and the bond is started and stopped as
// the node activates and deactivates: a new reader takes a discovery round trip to match, which
// would otherwise delay (or, under load, time out) every activation.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "afford_runtime/node.hpp"

namespace bond::msg {
class Status;
}

namespace afford::lifecycle {

class Bond {
 public:
  struct Options {
    std::chrono::duration<double> heartbeat_period{0.1};
    std::chrono::duration<double> heartbeat_timeout{4.0};
  };
  // `on_broken` runs on the bond's thread, once per start(); keep it short (set a flag, notify).
  Bond(runtime::Node& node, const std::string& topic, const std::string& id, Options options,
       std::function<void()> on_broken = {});
  ~Bond();  // stop(), then ends the thread
  // Starts beating and watching afresh (not formed, not broken).
  void start();
  // Stops; with `say_goodbye` the peer gets active=false (bond_core's breakBond).
  void stop(bool say_goodbye = true);
  bool is_running() const { return running_; }
  Bond(const Bond&) = delete;
  Bond& operator=(const Bond&) = delete;

  const std::string& id() const { return id_; }
  bool is_formed() const { return formed_; }
  bool is_broken() const { return broken_; }
  bool wait_until_formed(std::chrono::nanoseconds timeout);
  // How long the peer has been silent (0 before it was heard).
  std::chrono::milliseconds silence() const;

 private:
  void on_status(const bond::msg::Status& s);
  void beat(bool active);
  void loop();

  std::string id_;
  std::string instance_id_;
  Options options_;
  std::function<void()> on_broken_;
  std::shared_ptr<void> pub_, sub_;  // type-erased so that this header needs no bond types
  std::function<void(bool)> publish_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::chrono::steady_clock::time_point last_heard_{};
  std::atomic<bool> formed_{false}, broken_{false}, stop_{false}, running_{false};
  bool reported_ = false;
  bool beat_now_ = false;
  std::thread thread_;
};

}  // namespace afford::lifecycle
