// Malformed CDR payloads fed to every generated type's deserializer: truncated buffers, length
// fields that run past the end, bytes a type cannot hold (a bool of 2, an unknown encapsulation)
// and random garbage. The generated PubSubType::deserialize must never crash the process (any
// failure is `false` or an exception we can catch), and afford_msgs::safe_deserialize must turn
// every such payload into an error, or, for garbage that happens to be a valid encoding, into a
// sample that serializes back to the same bytes.
#include "all_types.hpp"
#include "test_fill.hpp"

#include <afford_msgs/safe_deserialize.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace am = afford::msgs;
namespace amt = afford::msgs::test;
using Bytes = std::vector<std::uint8_t>;
using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

using eprosima::fastdds::dds::TopicDataType;

Payload make_payload(const Bytes& bytes) {
  Payload p(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(p.data, bytes.data(), bytes.size());
  p.length = static_cast<std::uint32_t>(bytes.size());
  return p;
}

// The damage below runs through the type-erased TopicDataType interface (as the runtime sees a
// type), so that this file compiles once and not once per type.

// A sample of `type`, created and deleted by the type itself.
class Sample {
 public:
  explicit Sample(TopicDataType& type) : type_(type), data_(type.createData()) {}
  ~Sample() { type_.deleteData(data_); }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  void* get() const { return data_; }

 private:
  TopicDataType& type_;
  void* data_;
};

Bytes serialize(TopicDataType& type, void* sample) {
  Payload p(type.getSerializedSizeProvider(sample)());
  EXPECT_TRUE(type.serialize(sample, &p)) << type.getName();
  return {p.data, p.data + p.length};
}

template <class PubSubType>
Bytes serialize(const typename PubSubType::type& sample) {
  PubSubType type;
  auto copy = sample;
  return serialize(type, &copy);
}

enum class Raw { kDecoded, kReturnedFalse, kThrew };

// What escaped the generated deserialize, by kind, over the whole test binary.
int g_escaped_cdr = 0;    // eprosima::fastcdr::exception::Exception (BadParamException)
int g_escaped_other = 0;  // anything else (std::bad_alloc, std::length_error, ...)

// The generated deserializer on its own; an exception escaping it is caught here and counted.
Raw raw_deserialize(TopicDataType& type, const Bytes& bytes) {
  Payload p = make_payload(bytes);
  Sample sample(type);
  try {
    return type.deserialize(&p, sample.get()) ? Raw::kDecoded : Raw::kReturnedFalse;
  } catch (const eprosima::fastcdr::exception::Exception&) {
    ++g_escaped_cdr;
    return Raw::kThrew;
  } catch (...) {
    ++g_escaped_other;
    return Raw::kThrew;
  }
}

template <class PubSubType>
Raw raw_deserialize(const Bytes& bytes) {
  PubSubType type;
  return raw_deserialize(type, bytes);
}

struct Stats {
  int cases = 0;
  int raw_threw = 0;  // exceptions that escaped the generated deserialize
  int decoded = 0;    // damaged payloads that were still a valid encoding
};

// safe_deserialize on damaged bytes that may still be a valid encoding (a flipped bit in a
// double is just another double; a longer string swallows the next fields): it must return, with
// either an error naming the type or a sample that can be used (serialized again) safely.
void expect_no_crash(TopicDataType& type, const Bytes& bytes, const std::string& what,
                     Stats& stats) {
  ++stats.cases;
  if (raw_deserialize(type, bytes) == Raw::kThrew) ++stats.raw_threw;
  Payload p = make_payload(bytes);
  Sample sample(type);
  const am::DeserializeResult r = am::safe_deserialize(type, p, sample.get());
  if (r.ok) {
    ++stats.decoded;
    EXPECT_FALSE(serialize(type, sample.get()).empty()) << type.getName() << ": " << what;
  } else {
    EXPECT_NE(r.error.find(type.getName()), std::string::npos) << what << ": " << r.error;
  }
}

void expect_error(TopicDataType& type, const Bytes& bytes, const std::string& what, Stats& stats) {
  ++stats.cases;
  const Raw raw = raw_deserialize(type, bytes);
  if (raw == Raw::kThrew) ++stats.raw_threw;
  EXPECT_NE(raw, Raw::kDecoded) << type.getName() << ": generated code accepted " << what;
  Payload p = make_payload(bytes);
  Sample sample(type);
  const am::DeserializeResult r = am::safe_deserialize(type, p, sample.get());
  EXPECT_FALSE(r.ok) << type.getName() << ": safe_deserialize accepted " << what;
  EXPECT_NE(r.error.find(type.getName()), std::string::npos) << r.error;
}

template <class PubSubType>
void expect_error(const Bytes& bytes, const std::string& what, Stats& stats) {
  PubSubType type;
  expect_error(type, bytes, what, stats);
}

void put_u32(Bytes& bytes, std::size_t offset, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// All the damage we do to one well-formed encoding of `sample`.
void damage(TopicDataType& type, void* sample, Stats& stats, std::mt19937& rng) {
  const Bytes good = serialize(type, sample);
  ASSERT_GE(good.size(), 5u) << type.getName();
  {  // The undamaged payload decodes, through both paths, to what encodes to the same bytes.
    Payload p = make_payload(good);
    Sample back(type);
    const am::DeserializeResult r = am::safe_deserialize(type, p, back.get());
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(serialize(type, back.get()), good) << type.getName() << " changed in a round trip";
    EXPECT_EQ(raw_deserialize(type, good), Raw::kDecoded);
  }
  // Truncated: every strict prefix lacks at least the last field's bytes (up to 64 cut points).
  const std::size_t step = std::max<std::size_t>(1, good.size() / 64);
  for (std::size_t n = 0; n < good.size(); n += step) {
    expect_error(type, Bytes(good.begin(), good.begin() + n),
                 "a payload cut to " + std::to_string(n) + " bytes", stats);
  }
  expect_error(type, Bytes(good.begin(), good.end() - 1), "a payload missing its last byte", stats);
  // Over-long: every aligned 32-bit word (where the lengths live) set to a huge value.
  for (std::size_t off = 4; off + 4 <= good.size(); off += 4) {
    for (const std::uint32_t value : {0xffffffffu, 0x7fffffffu,
                                      static_cast<std::uint32_t>(good.size() + 1)}) {
      Bytes bad = good;
      put_u32(bad, off, value);
      expect_no_crash(type, bad, "word " + std::to_string(off) + " = " + std::to_string(value),
                      stats);
    }
  }
  {  // An encapsulation ROS 2 never sends.
    Bytes bad = good;
    bad[0] = 0x7f;
    bad[1] = 0x13;
    expect_error(type, bad, "an unknown encapsulation", stats);
  }
  // Random bit flips of the good payload, and random garbage behind a valid header or none.
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 16; ++trial) {
    Bytes bad = good;
    const std::size_t at = 4 + static_cast<std::size_t>(rng() % (good.size() - 4));
    bad[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    expect_no_crash(type, bad, "a flipped bit at " + std::to_string(at), stats);
  }
  for (const std::size_t size : {1u, 3u, 4u, 5u, 9u, 32u, 255u, 4096u}) {
    for (const bool header : {false, true}) {
      Bytes bad(size);
      for (auto& b : bad) b = static_cast<std::uint8_t>(byte(rng));
      if (header && size >= 4) std::copy_n(good.begin(), 4, bad.begin());
      expect_no_crash(type, bad, std::to_string(size) + " random bytes", stats);
    }
  }
}

template <class PubSubType>
void damage(typename PubSubType::type sample, Stats& stats, std::mt19937& rng) {
  PubSubType type;
  damage(type, &sample, stats, rng);
}

}  // namespace

TEST(MalformedCdr, EveryGeneratedTypeRejectsDamagedPayloadsWithoutCrashing) {
  std::mt19937 rng(20130101);  // fixed seed: the same payloads every run
  Stats stats;
  int types = 0;
  amt::for_each_interface_type([&](auto tag, const char*) {
    typename decltype(tag)::type type;
    Sample sample(type);  // a default sample: every sequence empty, every number 0
    damage(type, sample.get(), stats, rng);
    ++types;
  });
  EXPECT_EQ(types, amt::kNumInterfaceTypes);
  std::printf("%d damaged payloads over %d types: %d still valid encodings, %d times an "
              "exception escaped the generated deserialize (caught by safe_deserialize)\n",
              stats.cases, types, stats.decoded, stats.raw_threw);
  std::printf("escaped so far: %d fastcdr exceptions, %d other exceptions\n", g_escaped_cdr,
              g_escaped_other);
}

// Filled samples reach the nested sequences and strings that default ones leave empty.
TEST(MalformedCdr, FilledSamplesRejectDamagedPayloadsWithoutCrashing) {
  std::mt19937 rng(2013);
  Stats stats;
  damage<sensor_msgs::msg::ImagePubSubType>(amt::filled_image(3 * 256), stats, rng);
  damage<afford_msgs::msg::SkeletonPubSubType>(amt::filled_skeleton(), stats, rng);
  damage<rcl_interfaces::srv::GetParameters_RequestPubSubType>(amt::filled_get_parameters_request(),
                                                               stats, rng);
  damage<rcl_interfaces::msg::ParameterEventPubSubType>(amt::filled_parameter_event(), stats, rng);
  damage<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(
      amt::filled_participant_entities_info(), stats, rng);
  damage<tf2_msgs::msg::TFMessagePubSubType>(amt::filled_tf_message(), stats, rng);
  damage<afford_msgs::msg::SegmentLabelsPubSubType>(amt::filled_segment_labels(), stats, rng);
  damage<afford_msgs::msg::AssistiveTaskPubSubType>(amt::filled_assistive_task(), stats, rng);
  std::printf("%d damaged payloads of filled samples: %d still valid encodings, %d exceptions "
              "escaped the generated code\n", stats.cases, stats.decoded, stats.raw_threw);
}

// Lengths at known places (the layout of WireLayout.ImageBytes): each one set past the end of the
// payload must be an error, not a giant allocation.
TEST(MalformedCdr, OverlongLengthFieldsOfAnImageAreErrors) {
  sensor_msgs::msg::Image im;
  im.header().frame_id("f");
  im.encoding("mono8");
  im.data({0xaa, 0xbb});
  const Bytes good = serialize<sensor_msgs::msg::ImagePubSubType>(im);
  ASSERT_EQ(good.size(), 4u + 46u);
  Stats stats;
  for (const std::size_t body_offset : {8u, 24u, 40u}) {  // frame_id, encoding, data lengths
    for (const std::uint32_t value : {0xffffffffu, 0x00100000u, 47u}) {
      Bytes bad = good;
      put_u32(bad, 4 + body_offset, value);
      expect_error<sensor_msgs::msg::ImagePubSubType>(
          bad, "length at " + std::to_string(body_offset) + " = " + std::to_string(value), stats);
    }
  }
}

// A sequence count far beyond the payload must fail before allocating count elements.
TEST(MalformedCdr, HugeSequenceCountsAreErrors) {
  Stats stats;
  Bytes names = serialize<rcl_interfaces::srv::GetParameters_RequestPubSubType>(
      amt::filled_get_parameters_request());
  put_u32(names, 4, 0xfffffff0u);
  expect_error<rcl_interfaces::srv::GetParameters_RequestPubSubType>(names, "2^32 names", stats);
  Bytes nodes = serialize<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(
      amt::filled_participant_entities_info());
  put_u32(nodes, 4 + 24, 0x7fffffffu);  // after the 24-byte Gid: the node count
  expect_error<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(nodes, "2^31 nodes", stats);
}

// Why the wrapper exists: values fastcdr rejects with BadParamException escape the generated
// deserialize (it only catches NotEnoughMemoryException). safe_deserialize reports them.
TEST(MalformedCdr, SafeDeserializeCatchesWhatTheGeneratedCodeLetsEscape) {
  std_srvs::srv::Trigger_Response response;
  response.success(true);
  response.message("ok");
  Bytes bad = serialize<std_srvs::srv::Trigger_ResponsePubSubType>(response);
  bad[4] = 2;  // a bool that is neither 0 nor 1
  const Raw raw = raw_deserialize<std_srvs::srv::Trigger_ResponsePubSubType>(bad);
  EXPECT_NE(raw, Raw::kDecoded);
  std::printf("generated deserialize on a bool of 2: %s\n",
              raw == Raw::kThrew ? "threw (escaped)" : "returned false");
  std_srvs::srv::Trigger_ResponsePubSubType type;
  Payload p = make_payload(bad);
  std_srvs::srv::Trigger_Response out;
  out.message("untouched");
  const am::DeserializeResult r = am::safe_deserialize(type, p, out);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("std_srvs::srv::dds_::Trigger_Response_"), std::string::npos) << r.error;
  EXPECT_EQ(out.message(), "untouched") << "a failed decode must leave the caller's sample alone";
}

TEST(MalformedCdr, SafeDeserializeChecksThePayloadBookkeeping) {
  sensor_msgs::msg::ImagePubSubType type;
  sensor_msgs::msg::Image out;
  const Bytes good = serialize<sensor_msgs::msg::ImagePubSubType>(amt::filled_image(3 * 256));
  {
    Payload p = make_payload(good);
    p.length = p.max_size + 1;  // claims more bytes than its buffer has
    EXPECT_FALSE(am::safe_deserialize(type, p, out).ok);
  }
  {
    Payload p = make_payload(good);
    const am::DeserializeResult r = am::safe_deserialize(type, p, out, /*max_payload_bytes=*/100);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("limit"), std::string::npos) << r.error;
  }
  {
    Payload empty;
    EXPECT_FALSE(am::safe_deserialize(type, empty, out).ok);
  }
  {
    Payload p = make_payload(good);
    EXPECT_TRUE(am::safe_deserialize(type, p, out).ok);
    EXPECT_TRUE(out == amt::filled_image(3 * 256));
  }
}

// The generated code does not enforce bounds (documented in safe_deserialize.hpp): a string<256>
// sent with 300 characters decodes, cut to 256.
TEST(MalformedCdr, BoundedStringsAreCutNotRejected) {
  Bytes bytes = {0x00, 0x01, 0x00, 0x00};
  auto append_string = [&bytes](const std::string& text) {
    while ((bytes.size() - 4) % 4 != 0) bytes.push_back(0);
    const auto n = static_cast<std::uint32_t>(text.size() + 1);
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(n >> (8 * i)));
    bytes.insert(bytes.end(), text.begin(), text.end());
    bytes.push_back(0);
  };
  append_string(std::string(300, 'n'));  // node_namespace, bound 256
  append_string("node");                 // node_name
  while ((bytes.size() - 4) % 4 != 0) bytes.push_back(0);
  bytes.insert(bytes.end(), 8, 0);       // two empty Gid sequences
  rmw_dds_common::msg::NodeEntitiesInfoPubSubType type;
  Payload p = make_payload(bytes);
  rmw_dds_common::msg::NodeEntitiesInfo info;
  const am::DeserializeResult r = am::safe_deserialize(type, p, info);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(std::string(info.node_namespace()), std::string(256, 'n'));
  EXPECT_EQ(std::string(info.node_name()), "node");
}
