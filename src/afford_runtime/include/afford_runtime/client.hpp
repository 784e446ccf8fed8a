// Client<Srv>: sends requests on `rq/<name>Request` and matches replies on `rr/<name>Reply` by
// related_sample_identity (rmw_fastrtps's scheme), so it talks to a stock ROS 2 service.
// Replies are handled on Fast DDS's listener thread, so a blocking call() works without an
// executor spinning, even from inside another callback.
#pragma once

#include <chrono>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "afford_runtime/qos.hpp"
#include "afford_runtime/type_support.hpp"

namespace afford::runtime {

class Context;

class ClientBase {
 public:
  ClientBase(std::shared_ptr<Context> ctx, const std::string& fq_name, const TypeInfo& request,
             const TypeInfo& response, const QoS& qos);
  virtual ~ClientBase();
  ClientBase(const ClientBase&) = delete;
  ClientBase& operator=(const ClientBase&) = delete;

  const std::string& service_name() const { return name_; }
  // A server's request reader and reply writer are both matched.
  bool service_is_ready() const;
  bool wait_for_service(std::chrono::nanoseconds timeout) const;
  // GUIDs of the request writer and the reply reader (for ros_discovery_info, as rmw_fastrtps).
  std::string request_writer_gid() const;
  std::string reply_reader_gid() const;

 protected:
  // Writes the request; returns its sequence number, or -1 when the write failed. Called with
  // the pending-map lock held so that a fast reply finds its promise.
  int64_t send_raw(void* request);
  // Takes one reply; false when none is left. `seq` is the request it answers; replies meant
  // for other clients are skipped.
  bool take_reply(void* response, int64_t* seq);
  // Detaches the listener; the derived class calls it first thing in its destructor.
  void stop();
  virtual void on_replies() = 0;
  std::mutex pending_mutex_;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string name_;
};

template <class Srv>
class Client : public ClientBase {
 public:
  using Request = typename Srv::Request;
  using Response = typename Srv::Response;

  Client(std::shared_ptr<Context> ctx, const std::string& fq_name, const QoS& qos)
      : ClientBase(std::move(ctx), fq_name, type_info<Request>(), type_info<Response>(), qos) {}
  ~Client() override { stop(); }

  // The future holds the reply; it is broken (std::future_error) if the request could not be
  // sent. A reply that never comes leaves it unset: wait on it with a timeout.
  std::shared_future<Response> async_send_request(const Request& req, int64_t* seq_out = nullptr) {
    std::promise<Response> p;
    auto f = p.get_future().share();
    std::lock_guard<std::mutex> lock(pending_mutex_);
    const int64_t seq = send_raw(const_cast<Request*>(&req));
    if (seq >= 0) pending_.emplace(seq, std::move(p));  // else p dies: broken promise
    if (seq_out) *seq_out = seq;
    return f;
  }

  // Blocking call: the reply, or nullopt when none came within `timeout` (server gone, slow).
  std::optional<Response> call(const Request& req, std::chrono::nanoseconds timeout) {
    int64_t seq = -1;
    auto f = async_send_request(req, &seq);
    if (seq < 0) return std::nullopt;
    if (f.wait_for(timeout) != std::future_status::ready) {
      remove_pending_request(seq);
      return std::nullopt;
    }
    return f.get();
  }

  void remove_pending_request(int64_t seq) {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    pending_.erase(seq);
  }
  size_t pending_count() {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    return pending_.size();
  }

 protected:
  void on_replies() override {
    while (true) {
      Response resp;
      int64_t seq = 0;
      if (!take_reply(&resp, &seq)) return;
      std::lock_guard<std::mutex> lock(pending_mutex_);
      auto it = pending_.find(seq);
      if (it == pending_.end()) continue;  // timed out already, or a duplicate
      it->second.set_value(std::move(resp));
      pending_.erase(it);
    }
  }

 private:
  std::map<int64_t, std::promise<Response>> pending_;
};

}  // namespace afford::runtime
