// Every generated CDR type of interfaces/: the first two bytes pick the type (cdr_types.inc, in
// name order), the rest is the serialized payload (encapsulation header first), deserialized by
// the runtime's SafeType as a subscription does. A sample that deserializes must serialize again
// and deserialize from that to the same bytes: what a node republishes is what it received.
#include <cstring>
#include <memory>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "afford_runtime/type_support.hpp"
#include "cdr_headers.inc"

namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

struct Entry {
  const char* name;
  std::unique_ptr<dds::TopicDataType> (*make)();
};

const std::vector<Entry>& types() {
  static const std::vector<Entry> all = {
#define AFFORD_FUZZ_TYPE(pkg, sub, T) \
  {#pkg "/" #sub "/" #T, [] { return std::unique_ptr<dds::TopicDataType>(new pkg::sub::T##PubSubType()); }},
#include "cdr_types.inc"
#undef AFFORD_FUZZ_TYPE
  };
  return all;
}

SerializedPayload_t payload_of(const uint8_t* data, size_t size) {
  SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  return payload;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const auto& entry = types()[(data[0] | (data[1] << 8)) % types().size()];
  auto type = afford::runtime::make_safe_type(entry.make());
  SerializedPayload_t payload = payload_of(data + 2, size - 2);
  void* sample = type->createData();
  if (type->deserialize(&payload, sample)) {
    SerializedPayload_t again(type->getSerializedSizeProvider(sample)());
    if (!type->serialize(sample, &again)) {
      std::fprintf(stderr, "afford-fuzz: %s deserialized but does not serialize again\n", entry.name);
      std::abort();
    }
    void* copy = type->createData();
    SerializedPayload_t third(again.length);
    if (!type->deserialize(&again, copy) || !type->serialize(copy, &third) ||
        third.length != again.length || std::memcmp(third.data, again.data, again.length) != 0) {
      std::fprintf(stderr, "afford-fuzz: %s does not round-trip\n", entry.name);
      std::abort();
    }
    type->deleteData(copy);
  }
  type->deleteData(sample);
  return 0;
}
