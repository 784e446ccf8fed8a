// The generated PubSubType (fastddsgen 2.3.0) catches only NotEnoughMemoryException; a bad
// encapsulation id throws BadParamException, and a hostile length may throw std::bad_alloc
// (rmw_fastrtps#665, #828). Fast CDR 1.0.26 itself refuses a sequence or string whose length
// exceeds the bytes left in the payload before it allocates, so lengths are bounded by the
// payload size; this wrapper turns every remaining failure into a dropped, counted sample.
#include <algorithm>
#include <new>
#include <string>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "afford_runtime/type_support.hpp"

namespace afford::runtime {
namespace {

thread_local uint64_t t_failures = 0;
thread_local std::string t_last_error;

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// Reads a sample out of the payload Fast DDS hands to take(). A named frame of its own, and the
// one line of tools/sanitize/tsan.supp about our code's stack: a writer and a reader of a topic
// in one process share that payload through Fast DDS's reference count (TopicPayloadPool,
// DYNAMIC_RESERVE histories, qos.cpp), whose atomics ThreadSanitizer does not see in Debian's
// uninstrumented libfastrtps, so the writer's free of a payload the reader has finished with is
// reported against this read. The sample written here is the caller's own (a new message per
// take), so the payload is the only memory this frame shares with another thread.
[[gnu::noinline]] bool deserialize_fastdds_shared_payload(dds::TopicDataType& type,
                                                          SerializedPayload_t* payload, void* data) {
  return type.deserialize(payload, data);
}

// Initial history-pool payload size for types without a bound; larger samples grow the pool.
constexpr uint32_t kInitialUnboundedSize = 64 * 1024;

class SafeType : public dds::TopicDataType {
 public:
  explicit SafeType(std::unique_ptr<dds::TopicDataType> inner) : inner_(std::move(inner)) {
    setName(inner_->getName());
    // fastddsgen sizes an unbounded type for its worst case (a ParameterEvent: 8.5 MB), and
    // Fast DDS preallocates its history pools at that size, which made every node creation
    // allocate gigabytes and take seconds. Unbounded types are written with their true
    // serialized size and our endpoints allocate each payload at its sample's size
    // (DYNAMIC_RESERVE, qos.cpp), so this is only a starting size; bounded types keep their
    // exact fixed size.
    m_typeSize = inner_->is_bounded() ? inner_->m_typeSize
                                      : std::min<uint32_t>(inner_->m_typeSize, kInitialUnboundedSize);
    m_isGetKeyDefined = inner_->m_isGetKeyDefined;
    auto_fill_type_information(false);
    auto_fill_type_object(false);
  }

  bool serialize(void* data, SerializedPayload_t* payload) override {
    try {
      return inner_->serialize(data, payload);
    } catch (const std::exception&) {
      return false;  // a message too large for the payload: the write fails, reported by write()
    }
  }

  bool deserialize(SerializedPayload_t* payload, void* data) override {
    const char* why = nullptr;
    std::string detail;
    try {
      if (payload == nullptr || payload->length < 4) {
        why = "payload shorter than the 4-byte encapsulation header";
      } else if (deserialize_fastdds_shared_payload(*inner_, payload, data)) {
        return true;
      } else {
        why = "truncated payload (Fast CDR ran out of data)";
      }
    } catch (const eprosima::fastcdr::exception::Exception& e) {
      why = "Fast CDR exception";
      detail = e.what();
    } catch (const std::bad_alloc&) {
      why = "allocation failed (length field too large)";
    } catch (const std::exception& e) {
      why = "exception";
      detail = e.what();
    }
    ++t_failures;
    t_last_error = std::string(why) + (detail.empty() ? "" : ": " + detail) +
                   " deserializing a message of type " + getName() + " (" +
                   std::to_string(payload ? payload->length : 0) + " bytes)";
    return false;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return inner_->getSerializedSizeProvider(data);
  }
  bool getKey(void* data, InstanceHandle_t* handle, bool force_md5) override {
    return inner_->getKey(data, handle, force_md5);
  }
  void* createData() override { return inner_->createData(); }
  void deleteData(void* data) override { inner_->deleteData(data); }
  bool is_bounded() const override { return inner_->is_bounded(); }
  bool is_plain() const override { return inner_->is_plain(); }
  bool construct_sample(void* memory) const override { return inner_->construct_sample(memory); }

 private:
  std::unique_ptr<dds::TopicDataType> inner_;
};

}  // namespace

std::unique_ptr<dds::TopicDataType> make_safe_type(std::unique_ptr<dds::TopicDataType> inner) {
  return std::make_unique<SafeType>(std::move(inner));
}

TypeInfo make_type_info(const char* package, const char* subfolder, const char* name,
                        PubSubTypeFactory make) {
  const std::string pkg(package), sub(subfolder), n(name);
  return TypeInfo{pkg + "::" + sub + "::dds_::" + n + "_", pkg + "/" + sub + "/" + n, make};
}

namespace detail {
uint64_t deserialize_failures_on_this_thread() { return t_failures; }
const std::string& last_deserialize_error_on_this_thread() { return t_last_error; }
}  // namespace detail

}  // namespace afford::runtime
