// Subscription delivery, all of it: a sample reaches the callback (SubscriptionBase::dispatch)
// on one of three paths, all taking through take_raw():
//  - listener thread (SubscriptionOptions::on_listener_thread): Fast DDS's thread drains the
//    reader in on_data_available, without an executor;
//  - in place: a spinning executor lends a Fast DDS receive thread one of its callback slots
//    (detail::DispatchGate, dispatch.hpp) when one is free and the callback group is free, and
//    that thread drains the reader itself (no thread hand-off per message);
//  - executor: otherwise the listener marks the subscription notified and wakes the executor,
//    whose thread calls take_work() for one sample at a time.
// The threading rules and the lock order are in the README ("Threads").
#include <chrono>
#include <mutex>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "afford_runtime/logger.hpp"
#include "afford_runtime/subscription.hpp"
#include "dispatch.hpp"
#include "endpoint.hpp"

namespace afford::runtime {
namespace dds = eprosima::fastdds::dds;
using detail::deadline;
using detail::incompatible;

namespace {
// The subscription listener whose on_data_available this thread is in (nullptr otherwise): a
// subscription destroyed there (its callback dropped the last reference) must not delete its
// DataReader from inside that reader's own listener.
thread_local const void* t_listener = nullptr;
const void*& listener_in_progress() { return t_listener; }
}  // namespace

struct SubscriptionBase::Impl : dds::DataReaderListener, detail::EndpointCore<SubscriptionOptions> {
  using EndpointCore::EndpointCore;
  dds::DataReader* reader = nullptr;
  std::mutex reason_mutex;
  std::string last_reason;
  SubscriptionBase* owner = nullptr;
  // Set by the listener when data arrives, cleared by the executor before it takes: idle
  // subscriptions cost the executor an atomic load instead of a take() per wake-up.
  std::atomic<bool> notified{true};
  std::mutex drain_mutex;  // detach() waits for a listener-thread delivery in progress
  // Listener-thread delivery starts only once the derived object exists (attach()): samples of
  // a transient-local topic arrive while the reader is still being constructed.
  bool detached = true;

  bool on_listener_thread_or_notified() {
    return options.on_listener_thread || notified.exchange(false);
  }
  void on_data_available(dds::DataReader*) override {
    if (options.on_listener_thread) {
      std::lock_guard<std::mutex> lock(drain_mutex);
      if (!detached) owner->drain();
    } else if (!deliver_in_place()) {
      notified = true;
      ctx->wake().notify();
    }
  }
  // The executor's in-place delivery: runs the callback on this thread when the
  // spinning executor has a free slot and the group is free; false: queue for the executor.
  bool deliver_in_place() {
    if (options.executor_thread_only || detail::in_callback() || !ctx->ok()) return false;
    std::shared_ptr<Waitable> self;  // like an executor job, keep the subscription alive
    {
      std::lock_guard<std::mutex> lock(drain_mutex);
      if (detached) return false;
      self = owner->weak_from_this().lock();
    }
    if (!self) return false;
    bool delivered = false;
    if (auto gate = self->dispatch_gate(); gate && gate->try_enter_in_place()) {
      CallbackGroup& g = self->group();
      std::unique_lock<std::mutex> exclusive(g.mutex(), std::defer_lock);
      if (g.type() == CallbackGroup::Type::Reentrant || exclusive.try_lock()) {
        detail::CallbackScope scope;
        try {
          owner->drain();
        } catch (const std::exception& e) {
          // As in the executor: a throwing callback must not take the process down. Samples
          // still in the reader go to the executor.
          Logger("afford.executor").error(std::string("callback threw: ") + e.what());
          notified = true;
          ctx->wake().notify();
        }
        delivered = true;
      }
      if (exclusive.owns_lock()) exclusive.unlock();
      gate->leave_in_place();
    }
    // If the callback dropped the last other reference, the subscription dies here, inside
    // this reader's listener: ~SubscriptionBase sees the marker and defers deleting the reader.
    const void*& marker = listener_in_progress();
    marker = this;
    self.reset();
    marker = nullptr;
    return delivered;
  }
  void on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus& s) override {
    emit(deadline(QoSEvent::Kind::RequestedDeadlineMissed, s.total_count, s.total_count_change));
  }
  void on_requested_incompatible_qos(dds::DataReader*, const dds::RequestedIncompatibleQosStatus& s) override {
    emit(incompatible(QoSEvent::Kind::RequestedIncompatibleQoS, s));
  }
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) override {
    QoSEvent e{QoSEvent::Kind::LivelinessChanged};
    e.alive_count = s.alive_count;
    e.not_alive_count = s.not_alive_count;
    emit(e);
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    on_matched(s);
  }
  void destroy_reader() {
    destroy(reader, [this](dds::DataReader* r) { ctx->dds_subscriber()->delete_datareader(r); });
  }
};

SubscriptionBase::SubscriptionBase(std::shared_ptr<Context> ctx, const std::string& fq_topic,
                                   const TypeInfo& type, const QoS& qos,
                                   SubscriptionOptions options,
                                   std::shared_ptr<CallbackGroup> group)
    : Waitable(std::move(group)),
      impl_(std::make_unique<Impl>(std::move(ctx), fq_topic, qos, std::move(options))),
      topic_(fq_topic) {
  impl_->owner = this;
  auto* sub = impl_->ctx->dds_subscriber();
  impl_->reader = detail::create_endpoint(
      *impl_->ctx, impl_->dds_name, type, qos, dds::DATAREADER_QOS_DEFAULT, "reader",
      [sub](const std::string& name, dds::DataReaderQos& q) { return sub->get_datareader_qos_from_profile(name, q); },
      [sub, this](dds::Topic* t, const dds::DataReaderQos& q) {
        return sub->create_datareader(t, q, impl_.get(), dds::StatusMask::all());
      },
      impl_->topic);
}

SubscriptionBase::~SubscriptionBase() {
  impl_->ctx->graph().remove_endpoint(detail::gid_string(impl_->reader->guid()));
  if (listener_in_progress() == impl_.get()) {
    // Destroyed inside this reader's own listener (an in-place callback dropped the last
    // reference): Fast DDS cannot remove a listener or delete a reader from that listener, so
    // another thread does it once the listener has returned. `detached` keeps the listener
    // from touching this object meanwhile; the Impl (the listener) lives until then.
    std::thread([impl = std::shared_ptr<Impl>(std::move(impl_))] { impl->destroy_reader(); }).detach();
    return;
  }
  impl_->destroy_reader();
}

// Lock order: Fast DDS calls on_data_available holding the reader's own mutex, and the listener
// then takes drain_mutex. So no other thread may call into the reader (take, set_listener)
// while it holds drain_mutex: attach() once drained under drain_mutex, and a listener delivering
// a transient-local sample at that moment (intra-process, from another context's writer thread)
// deadlocked with it; that was the sporadic hang of the two-context tests (LargeMessages,
// Graph) on a loaded machine, seen in gdb as attach() in take() and the writer's thread in
// on_data_available.
void SubscriptionBase::attach() {
  {
    std::lock_guard<std::mutex> lock(impl_->drain_mutex);
    impl_->detached = false;
  }
  if (impl_->options.on_listener_thread) {
    // What arrived before attach(), outside drain_mutex (see above); a listener may deliver at
    // the same time, which listener-thread callbacks must allow (they are thread-safe).
    drain();
  } else {
    impl_->ctx->wake().notify();
  }
}

void SubscriptionBase::detach() {
  {
    // Waits for a listener-thread delivery in progress; later ones see `detached`.
    std::lock_guard<std::mutex> lock(impl_->drain_mutex);
    impl_->detached = true;
  }
  // Not under drain_mutex (lock order above), and not from inside this reader's own listener
  // (see ~SubscriptionBase).
  if (listener_in_progress() != impl_.get()) impl_->reader->set_listener(nullptr);
}

const std::string& SubscriptionBase::dds_topic_name() const { return impl_->dds_name; }

size_t SubscriptionBase::publisher_count() const {
  dds::SubscriptionMatchedStatus s;
  impl_->reader->get_subscription_matched_status(s);
  return static_cast<size_t>(s.current_count);
}

std::string SubscriptionBase::last_drop_reason() const {
  std::lock_guard<std::mutex> lock(impl_->reason_mutex);
  return impl_->last_reason;
}

std::string SubscriptionBase::gid() const { return detail::gid_string(impl_->reader->guid()); }

bool SubscriptionBase::take_raw(void* data, MessageInfo* info, bool only_if_notified) {
  if (only_if_notified && !impl_->on_listener_thread_or_notified()) return false;
  // A sample that fails to deserialize is removed by take(); keep taking until a good one or none.
  for (int attempt = 0; attempt < 256; ++attempt) {
    dds::SampleInfo si;
    const uint64_t before = detail::deserialize_failures_on_this_thread();
    const auto rc = impl_->reader->take_next_sample(data, &si);
    const uint64_t failed = detail::deserialize_failures_on_this_thread() - before;
    if (failed > 0) {
      dropped_ += failed;
      const std::string& why = detail::last_deserialize_error_on_this_thread();
      {
        std::lock_guard<std::mutex> lock(impl_->reason_mutex);
        impl_->last_reason = why;
      }
      Logger("afford.subscription").warn("dropped a malformed sample on '" + impl_->dds_name +
                                         "': " + why);
      // Fast DDS skips a sample that fails to deserialize and may return the next good one
      // from the same call: only retry when this call returned nothing.
      if (rc != ReturnCode_t::RETCODE_OK) continue;
    }
    if (rc != ReturnCode_t::RETCODE_OK) return false;
    if (!si.valid_data) continue;  // dispose/unregister notifications carry no data
    info->source_timestamp_ns = si.source_timestamp.to_ns();
    info->received_timestamp_ns = si.reception_timestamp.to_ns();
    info->publisher_gid = detail::gid_string(si.sample_identity.writer_guid());
    info->sequence_number = si.sample_identity.sequence_number().to64long();
    impl_->notified = true;  // there may be more: look again on the next pass
    return true;
  }
  return false;
}

void SubscriptionBase::drain() {
  MessageInfo info;
  for (;;) {
    auto message = create_message();
    if (!take_raw(message.get(), &info, false)) return;
    dispatch(message, info);
  }
}

std::function<void()> SubscriptionBase::take_work() {
  auto message = create_message();
  auto info = std::make_shared<MessageInfo>();
  if (!take_raw(message.get(), info.get())) return {};
  auto self = std::static_pointer_cast<SubscriptionBase>(shared_from_this());
  return [self, message, info] { self->dispatch(message, *info); };
}

}  // namespace afford::runtime
