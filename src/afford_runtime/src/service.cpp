// Request/reply on DDS as rmw_fastrtps does it (rmw_fastrtps_shared_cpp: rmw_request.cpp,
// rmw_response.cpp, custom_{client,service}_info.hpp):
//  client: write(request, params) with params.related_sample_identity().writer_guid() = the
//          client's reply reader GUID; the request's own sample identity (writer GUID + seq) is
//          the correlation key;
//  server: on take, answer to sample_identity, with the GUID replaced by
//          related_sample_identity.writer_guid() when the client sent one; the reply is written
//          with related_sample_identity = that (GUID, seq);
//  client: accepts replies whose related GUID is its reply reader or its request writer.
#include <condition_variable>
#include <cstring>
#include <set>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/WriteParams.h>

#include "afford_runtime/client.hpp"
#include "afford_runtime/context.hpp"
#include "afford_runtime/graph.hpp"
#include "afford_runtime/service.hpp"
#include "dds_qos.hpp"
#include "dds_util.hpp"

namespace afford::runtime {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SequenceNumber_t;

namespace {

struct Endpoints {
  std::shared_ptr<Context> ctx;
  dds::Topic* req_topic = nullptr;
  dds::Topic* rep_topic = nullptr;
  dds::DataWriter* writer = nullptr;
  dds::DataReader* reader = nullptr;

  void open(const std::string& fq_name, const TypeInfo& writer_type, const TypeInfo& reader_type,
            bool server, const QoS& qos, dds::DataWriterListener* wl, dds::DataReaderListener* rl) {
    const std::string rq = dds_topic_name("rq", fq_name) + "Request";
    const std::string rr = dds_topic_name("rr", fq_name) + "Reply";
    req_topic = ctx->acquire_topic(rq, server ? reader_type : writer_type);
    rep_topic = ctx->acquire_topic(rr, server ? writer_type : reader_type);
    dds::DataWriterQos wq = dds::DATAWRITER_QOS_DEFAULT;
    dds::DataReaderQos rq_qos = dds::DATAREADER_QOS_DEFAULT;
    detail::to_dds(qos, wq);
    detail::to_dds(qos, rq_qos);
    // Fast DDS preallocates min(allocated_samples = 100, depth) payloads per endpoint at the
    // type's initial size (64 KiB for an unbounded type): 11 services of a node touched ~50 MB
    // and took ~0.4 s of page faults to construct. Requests and replies come one at a time and
    // the pool grows on demand up to the depth (qos.cpp's memory policy), so start with one.
    wq.resource_limits().allocated_samples = 1;
    rq_qos.resource_limits().allocated_samples = 1;
    writer = ctx->dds_publisher()->create_datawriter(server ? rep_topic : req_topic, wq, wl,
                                                     dds::StatusMask::publication_matched());
    reader = ctx->dds_subscriber()->create_datareader(
        server ? req_topic : rep_topic, rq_qos, rl,
        dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
    if (!writer || !reader) {
      close();
      throw std::runtime_error("cannot create the DDS endpoints of service '" + fq_name + "'");
    }
    auto ep = [&](const dds::TopicDescription& t, const GUID_t& g, bool is_writer) {
      EndpointInfo e;
      e.dds_topic = t.get_name();
      e.dds_type = t.get_type_name();
      e.gid = detail::gid_string(g);
      e.participant_gid = detail::participant_gid_string(g.guidPrefix);
      e.is_writer = is_writer;
      e.local = true;
      return e;
    };
    ctx->graph().add_endpoint(ep(*writer->get_topic(), writer->guid(), true));
    ctx->graph().add_endpoint(ep(*reader->get_topicdescription(), reader->guid(), false));
  }

  void close() {
    if (writer) {
      ctx->graph().remove_endpoint(detail::gid_string(writer->guid()));
      writer->set_listener(nullptr);
      ctx->dds_publisher()->delete_datawriter(writer);
      writer = nullptr;
    }
    if (reader) {
      ctx->graph().remove_endpoint(detail::gid_string(reader->guid()));
      reader->set_listener(nullptr);
      ctx->dds_subscriber()->delete_datareader(reader);
      reader = nullptr;
    }
    if (req_topic) ctx->release_topic(req_topic);
    if (rep_topic) ctx->release_topic(rep_topic);
    req_topic = rep_topic = nullptr;
  }
};

std::array<uint8_t, 16> guid_bytes(const GUID_t& g) {
  std::array<uint8_t, 16> out{};
  std::memcpy(out.data(), g.guidPrefix.value, 12);
  std::memcpy(out.data() + 12, g.entityId.value, 4);
  return out;
}

GUID_t guid_from(const std::array<uint8_t, 16>& b) {
  GUID_t g;
  std::memcpy(g.guidPrefix.value, b.data(), 12);
  std::memcpy(g.entityId.value, b.data() + 12, 4);
  return g;
}

// Takes the next well-formed sample, counting malformed ones (see Subscription::take_raw).
bool take_counted(dds::DataReader* reader, void* data, dds::SampleInfo& si,
                  std::atomic<uint64_t>& dropped, const std::string& what) {
  for (int attempt = 0; attempt < 256; ++attempt) {
    const uint64_t before = detail::deserialize_failures_on_this_thread();
    const auto rc = reader->take_next_sample(data, &si);
    const uint64_t failed = detail::deserialize_failures_on_this_thread() - before;
    if (failed) {
      dropped += failed;
      Logger("afford.service").warn("dropped a malformed " + what + ": " +
                                    detail::last_deserialize_error_on_this_thread());
      if (rc != ReturnCode_t::RETCODE_OK) continue;  // else the call also returned a good one
    }
    if (rc != ReturnCode_t::RETCODE_OK) return false;
    if (si.valid_data) return true;
  }
  return false;
}

}  // namespace

// --- service ------------------------------------------------------------------------------

struct ServiceBase::Impl : dds::DataReaderListener, dds::DataWriterListener {
  Endpoints ep;
  std::atomic<uint64_t> dropped{0};
  std::atomic<bool> notified{true};  // as in Subscription: skip take() on idle services
  // The reply readers our reply writer has matched. Fast DDS 2.9's
  // DataWriter::get_matched_subscriptions() is not implemented (it returns no handles), so we
  // keep the set from the matched events, as rmw_fastrtps's ServicePubListener does.
  std::mutex matched_mutex;
  std::condition_variable matched_changed;
  std::set<GUID_t> matched_readers;

  void on_data_available(dds::DataReader*) override {
    notified = true;
    ep.ctx->wake().notify();
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& st) override {
    GUID_t reader;
    eprosima::fastrtps::rtps::iHandle2GUID(reader, st.last_subscription_handle);
    {
      std::lock_guard<std::mutex> lock(matched_mutex);
      if (st.current_count_change > 0) matched_readers.insert(reader);
      if (st.current_count_change < 0) matched_readers.erase(reader);
    }
    matched_changed.notify_all();
  }
  // Waits up to `limit` for the reader to be matched; true when it is.
  bool wait_matched(const GUID_t& reader, std::chrono::milliseconds limit) {
    std::unique_lock<std::mutex> lock(matched_mutex);
    return matched_changed.wait_for(lock, limit, [&] { return matched_readers.count(reader) > 0; });
  }
};

ServiceBase::ServiceBase(std::shared_ptr<Context> ctx, const std::string& fq_name,
                         const TypeInfo& request, const TypeInfo& response, const QoS& qos,
                         std::shared_ptr<CallbackGroup> group)
    : Waitable(std::move(group)), impl_(std::make_unique<Impl>()), name_(fq_name) {
  impl_->ep.ctx = std::move(ctx);
  impl_->ep.open(fq_name, response, request, true, qos, impl_.get(), impl_.get());
}

ServiceBase::~ServiceBase() { impl_->ep.close(); }

std::string ServiceBase::request_reader_gid() const { return detail::gid_string(impl_->ep.reader->guid()); }
std::string ServiceBase::reply_writer_gid() const { return detail::gid_string(impl_->ep.writer->guid()); }

uint64_t ServiceBase::dropped_count() const { return impl_->dropped.load(); }

bool ServiceBase::take_request(void* request, RequestId* id) {
  if (!impl_->notified.exchange(false)) return false;
  dds::SampleInfo si;
  if (!take_counted(impl_->ep.reader, request, si, impl_->dropped, "request on " + name_)) {
    return false;
  }
  impl_->notified = true;  // there may be more
  GUID_t reply_to = si.sample_identity.writer_guid();
  if (si.related_sample_identity.writer_guid() != GUID_t::unknown()) {
    reply_to = si.related_sample_identity.writer_guid();
  }
  id->guid = guid_bytes(reply_to);
  id->sequence_number = si.sample_identity.sequence_number().to64long();
  return true;
}

bool ServiceBase::send_response(const RequestId& id, void* response) {
  const GUID_t to = guid_from(id.guid);
  // Discovery is not symmetric: the client may see us before we see its reply reader, and a
  // reply written before that is sent into the void (volatile). rmw_fastrtps waits 100 ms; on a
  // loaded 2-core machine a new client's reader took longer than 250 ms to reach a container
  // with a few hundred endpoints (`afford lifecycle get` then saw no reply in 10 s), so wait up
  // to 5 s: the wait ends the moment the reader is matched, and only a client that vanished
  // right after asking costs the whole of it.
  if (to.entityId.value[3] == 0x04 || to.entityId.value[3] == 0x07) {  // a reader GUID
    impl_->wait_matched(to, std::chrono::seconds(5));
  }
  eprosima::fastrtps::rtps::WriteParams params;
  params.related_sample_identity().writer_guid() = to;
  params.related_sample_identity().sequence_number() =
      SequenceNumber_t(static_cast<int32_t>(id.sequence_number >> 32),
                       static_cast<uint32_t>(id.sequence_number & 0xffffffff));
  return impl_->ep.writer->write(response, params);
}

// --- client -------------------------------------------------------------------------------

struct ClientBase::Impl : dds::DataReaderListener, dds::DataWriterListener {
  Endpoints ep;
  ClientBase* owner = nullptr;
  std::mutex reply_mutex;  // stop() waits for a reply being handled
  bool stopped = false;
  std::atomic<uint64_t> dropped{0};
  void on_data_available(dds::DataReader*) override {
    std::lock_guard<std::mutex> lock(reply_mutex);
    if (!stopped) owner->on_replies();
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus&) override {
    ep.ctx->wake().notify();
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus&) override {
    ep.ctx->wake().notify();
  }
};

ClientBase::ClientBase(std::shared_ptr<Context> ctx, const std::string& fq_name,
                       const TypeInfo& request, const TypeInfo& response, const QoS& qos)
    : impl_(std::make_unique<Impl>()), name_(fq_name) {
  impl_->owner = this;
  impl_->ep.ctx = std::move(ctx);
  impl_->ep.open(fq_name, request, response, false, qos, impl_.get(), impl_.get());
}

ClientBase::~ClientBase() {
  stop();
  impl_->ep.close();
}

void ClientBase::stop() {
  std::lock_guard<std::mutex> lock(impl_->reply_mutex);
  impl_->stopped = true;
  if (impl_->ep.reader) impl_->ep.reader->set_listener(nullptr);
}

std::string ClientBase::request_writer_gid() const { return detail::gid_string(impl_->ep.writer->guid()); }
std::string ClientBase::reply_reader_gid() const { return detail::gid_string(impl_->ep.reader->guid()); }

bool ClientBase::service_is_ready() const {
  dds::PublicationMatchedStatus ps;
  dds::SubscriptionMatchedStatus ss;
  impl_->ep.writer->get_publication_matched_status(ps);
  impl_->ep.reader->get_subscription_matched_status(ss);
  return ps.current_count > 0 && ss.current_count > 0;
}

bool ClientBase::wait_for_service(std::chrono::nanoseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!service_is_ready()) {
    if (!impl_->ep.ctx->ok() || std::chrono::steady_clock::now() >= until) return false;
    const auto gen = impl_->ep.ctx->wake().generation();
    if (service_is_ready()) break;
    impl_->ep.ctx->wake().wait(gen, std::min(until, std::chrono::steady_clock::now() +
                                                        std::chrono::milliseconds(20)));
  }
  return true;
}

int64_t ClientBase::send_raw(void* request) {
  eprosima::fastrtps::rtps::WriteParams params;
  params.related_sample_identity().writer_guid() = impl_->ep.reader->guid();
  if (!impl_->ep.writer->write(request, params)) return -1;
  return params.sample_identity().sequence_number().to64long();
}

bool ClientBase::take_reply(void* response, int64_t* seq) {
  while (true) {
    dds::SampleInfo si;
    if (!take_counted(impl_->ep.reader, response, si, impl_->dropped, "reply on " + name_)) {
      return false;
    }
    const GUID_t& to = si.related_sample_identity.writer_guid();
    if (to != impl_->ep.reader->guid() && to != impl_->ep.writer->guid()) continue;  // another client's
    *seq = si.related_sample_identity.sequence_number().to64long();
    return true;
  }
}

}  // namespace afford::runtime
