// afford_runtime::testing: for tests only.
// A Fast DDS type whose sample is any bytes, sent as they are: registered under the DDS name of
// one of our types, a writer of it sends malformed CDR (truncated, oversized lengths, a bad
// encapsulation id, garbage) to that type's readers. Header-only; the including test links
// Fast DDS already.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace afford::runtime::testing {

using Bytes = std::vector<uint8_t>;

class RawBytesType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit RawBytesType(const std::string& name = "raw_bytes", uint32_t max_size = 65536) {
    setName(name.c_str());
    m_typeSize = max_size;
    m_isGetKeyDefined = false;
    auto_fill_type_information(false);
    auto_fill_type_object(false);
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* p) override {
    const auto& b = *static_cast<Bytes*>(data);
    if (b.size() > p->max_size) return false;
    std::copy(b.begin(), b.end(), p->data);
    p->length = static_cast<uint32_t>(b.size());
    return true;
  }
  // Only ever written: a reader of this type is not a test's business.
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<uint32_t>(static_cast<Bytes*>(data)->size());
    return [n] { return n; };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* d) override { delete static_cast<Bytes*>(d); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace afford::runtime::testing
