// Any message type as its CDR bytes: a Fast DDS type that hands over the serialized sample as
// it is (the 4-byte encapsulation header included), so the CLI's echo, publish and call, and the
// bag recorder and player, move messages of any ROS 2 type without code for the type.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "afford_introspection/tools.hpp"
#include "afford_runtime/type_support.hpp"

namespace afford::introspection {
namespace dds = eprosima::fastdds::dds;

// The sample is a std::vector<uint8_t> of CDR bytes.
class RawType : public dds::TopicDataType {
 public:
  // `max_size`: the largest sample a writer of this type sends (a reader takes any size).
  explicit RawType(const std::string& name, std::uint32_t max_size = 64 * 1024) {
    setName(name.c_str());
    m_typeSize = max_size;
    m_isGetKeyDefined = false;
    auto_fill_type_information(false);
    auto_fill_type_object(false);
  }
  // The sample is the CDR bytes with their encapsulation header, written as they are.
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* p) override {
    const auto& in = *static_cast<const std::vector<uint8_t>*>(data);
    if (in.size() < 4 || in.size() > p->max_size) return false;
    std::copy(in.begin(), in.end(), p->data);
    p->length = static_cast<uint32_t>(in.size());
    p->encapsulation = in[1] == 0x01 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* p, void* data) override {
    auto& out = *static_cast<std::vector<uint8_t>*>(data);
    out.assign(p->data, p->data + p->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<uint32_t>(static_cast<std::vector<uint8_t>*>(data)->size());
    return [size] { return size; };
  }
  void* createData() override { return new std::vector<uint8_t>(); }
  void deleteData(void* d) override { delete static_cast<std::vector<uint8_t>*>(d); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// "pkg/msg/Name" -> "pkg::msg::dds_::Name_" (rmw's DDS type names).
std::string dds_type_name(const std::string& ros_type);

// A TypeInfo whose samples are std::vector<uint8_t> CDR bytes, for PublisherBase / SubscriptionBase.
runtime::TypeInfo raw_type_info(const std::string& ros_type, std::uint32_t max_size = 64 * 1024);

// Registers `t` raw with the session's participant (once); throws when the session already
// registered the real type under that name (byte vectors would reach code that cannot take them).
void register_raw(Session& s, const runtime::TypeInfo& t);

}  // namespace afford::introspection
