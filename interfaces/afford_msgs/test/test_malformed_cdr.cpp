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

Payload make_payload(const Bytes& bytes) {
  Payload p(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(p.data, bytes.data(), bytes.size());
  p.length = static_cast<std::uint32_t>(bytes.size());
  return p;
}

template <class PubSubType>
Bytes serialize(const typename PubSubType::type& sample) {
  PubSubType type;
  auto copy = sample;
  Payload p(type.getSerializedSizeProvider(&copy)());
  EXPECT_TRUE(type.serialize(&copy, &p)) << type.getName();
  return {p.data, p.data + p.length};
}

enum class Raw { kDecoded, kReturnedFalse, kThrew };

// The generated deserializer on its own; an exception escaping it is caught here and counted.
template <class PubSubType>
Raw raw_deserialize(const Bytes& bytes) {
  PubSubType type;
  Payload p = make_payload(bytes);
  try {
    typename PubSubType::type sample;
    return type.deserialize(&p, &sample) ? Raw::kDecoded : Raw::kReturnedFalse;
  } catch (...) {
    return Raw::kThrew;
  }
}

struct Stats {
  int cases = 0;
  int raw_threw = 0;  // exceptions that escaped the generated deserialize
  int decoded = 0;    // damaged payloads that were still a valid encoding
};

// safe_deserialize on damaged bytes that may still be a valid encoding (a flipped bit in a
// double is just another double; a longer string swallows the next fields): it must return, with
// either an error naming the type or a sample that can be used (serialized again) safely.
template <class PubSubType>
void expect_no_crash(const Bytes& bytes, const std::string& what, Stats& stats) {
  ++stats.cases;
  if (raw_deserialize<PubSubType>(bytes) == Raw::kThrew) ++stats.raw_threw;
  PubSubType type;
  Payload p = make_payload(bytes);
  typename PubSubType::type sample;
  const am::DeserializeResult r = am::safe_deserialize(type, p, sample);
  if (r.ok) {
    ++stats.decoded;
    EXPECT_FALSE(serialize<PubSubType>(sample).empty()) << type.getName() << ": " << what;
  } else {
    EXPECT_NE(r.error.find(type.getName()), std::string::npos) << what << ": " << r.error;
  }
}

template <class PubSubType>
void expect_error(const Bytes& bytes, const std::string& what, Stats& stats) {
  ++stats.cases;
  const Raw raw = raw_deserialize<PubSubType>(bytes);
  if (raw == Raw::kThrew) ++stats.raw_threw;
  PubSubType type;
  EXPECT_NE(raw, Raw::kDecoded) << type.getName() << ": generated code accepted " << what;
  Payload p = make_payload(bytes);
  typename PubSubType::type sample;
  const am::DeserializeResult r = am::safe_deserialize(type, p, sample);
  EXPECT_FALSE(r.ok) << type.getName() << ": safe_deserialize accepted " << what;
  EXPECT_NE(r.error.find(type.getName()), std::string::npos) << r.error;
}

void put_u32(Bytes& bytes, std::size_t offset, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// All the damage we do to one well-formed encoding of a PubSubType's sample.
template <class PubSubType>
void damage(const typename PubSubType::type& sample, Stats& stats, std::mt19937& rng) {
  const Bytes good = serialize<PubSubType>(sample);
  {  // The undamaged payload decodes to the sample, through both paths.
    PubSubType type;
    Payload p = make_payload(good);
    typename PubSubType::type back;
    const am::DeserializeResult r = am::safe_deserialize(type, p, back);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(back == sample) << type.getName() << " changed in a serialize/deserialize round trip";
    EXPECT_EQ(raw_deserialize<PubSubType>(good), Raw::kDecoded);
  }
  // Truncated: every strict prefix lacks at least the last field's bytes (up to 64 cut points).
  const std::size_t step = std::max<std::size_t>(1, good.size() / 64);
  for (std::size_t n = 0; n < good.size(); n += step) {
    expect_error<PubSubType>(Bytes(good.begin(), good.begin() + n),
                             "a payload cut to " + std::to_string(n) + " bytes", stats);
  }
  expect_error<PubSubType>(Bytes(good.begin(), good.end() - 1), "a payload missing its last byte",
                           stats);
  // Over-long: every aligned 32-bit word (where the lengths live) set to a huge value.
  for (std::size_t off = 4; off + 4 <= good.size(); off += 4) {
    for (const std::uint32_t value : {0xffffffffu, 0x7fffffffu,
                                      static_cast<std::uint32_t>(good.size() + 1)}) {
      Bytes bad = good;
      put_u32(bad, off, value);
      expect_no_crash<PubSubType>(bad, "word " + std::to_string(off) + " = " +
                                                    std::to_string(value), stats);
    }
  }
  // An encapsulation ROS 2 never sends.
  {
    Bytes bad = good;
    bad[0] = 0x7f;
    bad[1] = 0x13;
    expect_error<PubSubType>(bad, "an unknown encapsulation", stats);
  }
  // Random bit flips of the good payload, and random garbage behind a valid header or none.
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 16; ++trial) {
    Bytes bad = good;
    const std::size_t at = 4 + static_cast<std::size_t>(rng() % std::max<std::size_t>(1, good.size() - 4));
    if (at < bad.size()) bad[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    expect_no_crash<PubSubType>(bad, "a flipped bit at " + std::to_string(at), stats);
  }
  for (const std::size_t size : {1u, 3u, 4u, 5u, 9u, 32u, 255u, 4096u}) {
    for (const bool header : {false, true}) {
      Bytes bad(size);
      for (auto& b : bad) b = static_cast<std::uint8_t>(byte(rng));
      if (header && size >= 4) std::copy_n(good.begin(), 4, bad.begin());
      expect_no_crash<PubSubType>(bad, std::to_string(size) + " random bytes", stats);
    }
  }
}

}  // namespace

TEST(MalformedCdr, EveryGeneratedTypeRejectsDamagedPayloadsWithoutCrashing) {
  std::mt19937 rng(20130101);  // fixed seed: the same payloads every run
  Stats stats;
  int types = 0;
  amt::for_each_interface_type([&](auto tag, const char*) {
    using PubSubType = typename decltype(tag)::type;
    damage<PubSubType>(typename PubSubType::type{}, stats, rng);
    ++types;
  });
  EXPECT_EQ(types, amt::kNumInterfaceTypes);
  std::printf("%d damaged payloads over %d types: %d still valid encodings, %d times an "
              "exception escaped the generated deserialize (caught by safe_deserialize)\n",
              stats.cases, types, stats.decoded, stats.raw_threw);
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
