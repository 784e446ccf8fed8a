// Publisher<T>: a DataWriter on `rt/<fully qualified topic>` for any registered generated type.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "afford_runtime/qos.hpp"
#include "afford_runtime/type_support.hpp"

namespace afford::runtime {

class Context;
using QoSEventCallback = std::function<void(const QoSEvent&)>;

struct PublisherOptions {
  // Deadline missed, liveliness lost, incompatible QoS, matched: called on a Fast DDS thread.
  QoSEventCallback on_event;
};

class PublisherBase {
 public:
  PublisherBase(std::shared_ptr<Context> ctx, const std::string& fq_topic, const TypeInfo& type,
                const QoS& qos, PublisherOptions options);
  virtual ~PublisherBase();
  PublisherBase(const PublisherBase&) = delete;
  PublisherBase& operator=(const PublisherBase&) = delete;

  const std::string& topic_name() const { return topic_; }  // "/a/b"
  const std::string& dds_topic_name() const;                // "rt/a/b"
  size_t subscription_count() const;                        // matched readers
  // Blocks until every matched reader has acknowledged what was written (reliable writers; a
  // best-effort one returns at once), at most `timeout`; false on timeout. As rclcpp's
  // Publisher::wait_for_all_acked: a process that ends right after writing loses what its
  // readers have not acknowledged yet.
  bool wait_for_all_acked(std::chrono::nanoseconds timeout) const;
  // Asserts liveliness for MANUAL_BY_TOPIC writers.
  void assert_liveliness();
  std::string gid() const;  // 32 hex digits

 protected:
  // Serializes and sends; false when the writer refused it (e.g. reliable history full).
  bool write_raw(void* sample);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string topic_;
};

template <class T>
class Publisher : public PublisherBase {
 public:
  Publisher(std::shared_ptr<Context> ctx, const std::string& fq_topic, const QoS& qos,
            PublisherOptions options = {})
      : PublisherBase(std::move(ctx), fq_topic, type_info<T>(), qos, std::move(options)) {}
  // Returns false when the sample could not be sent (logged); never throws for DDS reasons.
  bool publish(const T& msg) { return write_raw(const_cast<T*>(&msg)); }
};

}  // namespace afford::runtime
