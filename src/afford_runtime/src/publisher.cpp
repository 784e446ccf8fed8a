// The DDS side of Publisher<T>: a DataWriter and its QoS events.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include <algorithm>

#include "afford_runtime/publisher.hpp"
#include "endpoint.hpp"

namespace afford::runtime {
namespace dds = eprosima::fastdds::dds;
using detail::deadline;
using detail::incompatible;

struct PublisherBase::Impl : dds::DataWriterListener, detail::EndpointCore<PublisherOptions> {
  using EndpointCore::EndpointCore;
  dds::DataWriter* writer = nullptr;

  void on_offered_deadline_missed(dds::DataWriter*, const dds::OfferedDeadlineMissedStatus& s) override {
    emit(deadline(QoSEvent::Kind::OfferedDeadlineMissed, s.total_count, s.total_count_change));
  }
  void on_offered_incompatible_qos(dds::DataWriter*, const dds::OfferedIncompatibleQosStatus& s) override {
    emit(incompatible(QoSEvent::Kind::OfferedIncompatibleQoS, s));
  }
  void on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) override {
    emit(deadline(QoSEvent::Kind::LivelinessLost, s.total_count, s.total_count_change));
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    on_matched(s);
  }
};

PublisherBase::PublisherBase(std::shared_ptr<Context> ctx, const std::string& fq_topic,
                             const TypeInfo& type, const QoS& qos, PublisherOptions options)
    : impl_(std::make_unique<Impl>(std::move(ctx), fq_topic, qos, std::move(options))), topic_(fq_topic) {
  auto* pub = impl_->ctx->dds_publisher();
  impl_->writer = detail::create_endpoint(
      *impl_->ctx, impl_->dds_name, type, qos, dds::DATAWRITER_QOS_DEFAULT, "writer",
      [pub](const std::string& name, dds::DataWriterQos& q) { return pub->get_datawriter_qos_from_profile(name, q); },
      [pub, this](dds::Topic* t, const dds::DataWriterQos& q) {
        return pub->create_datawriter(t, q, impl_.get(), dds::StatusMask::all());
      },
      impl_->topic);
}

PublisherBase::~PublisherBase() {
  impl_->ctx->graph().remove_endpoint(detail::gid_string(impl_->writer->guid()));
  impl_->destroy(impl_->writer, [&](dds::DataWriter* w) { impl_->ctx->dds_publisher()->delete_datawriter(w); });
}

const std::string& PublisherBase::dds_topic_name() const { return impl_->dds_name; }

size_t PublisherBase::subscription_count() const {
  dds::PublicationMatchedStatus s;
  impl_->writer->get_publication_matched_status(s);
  return static_cast<size_t>(s.current_count);
}

bool PublisherBase::wait_for_all_acked(std::chrono::nanoseconds timeout) const {
  const auto ns = std::max<std::int64_t>(0, timeout.count());
  const eprosima::fastrtps::Duration_t limit(static_cast<std::int32_t>(ns / 1000000000),
                                             static_cast<std::uint32_t>(ns % 1000000000));
  return impl_->writer->wait_for_acknowledgments(limit) == ReturnCode_t::RETCODE_OK;
}

void PublisherBase::assert_liveliness() { impl_->writer->assert_liveliness(); }
std::string PublisherBase::gid() const { return detail::gid_string(impl_->writer->guid()); }

bool PublisherBase::write_raw(void* sample) { return impl_->writer->write(sample); }

}  // namespace afford::runtime
