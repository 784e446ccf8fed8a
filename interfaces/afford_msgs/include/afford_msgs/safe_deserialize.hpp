// Deserializing a received CDR payload without letting a malformed one take the process down.
//
// What fastddsgen 2.3.0's generated PubSubType::deserialize does with bad input (measured by
// test_malformed_cdr): a truncated payload or a sequence/string length beyond the payload gives
// fastcdr's NotEnoughMemoryException, which it catches (returns false); but a bad encapsulation
// header or a bool byte other than 0/1 gives fastcdr's BadParamException, which it does NOT catch,
// so it escapes into Fast DDS's DataReader::take() and, uncaught there, ends the process. And a
// failed deserialize leaves the target sample half overwritten.
//
// safe_deserialize() checks the payload's own bookkeeping first (length within the buffer, a
// known encapsulation), then runs the generated code and turns every exception into an error
// message (ROS 2's rmw_fastrtps does the same: type_support_common.cpp catches the fastcdr
// exceptions and std::bad_alloc). The typed overload decodes into a fresh sample and only moves it
// into the caller's on success.
//
// Lengths: fastcdr 1.0.26 already refuses a sequence or string whose length exceeds the bytes
// left in the payload (test_malformed_cdr: a count of 2^31 fails at once), but it compares the
// count with bytes, not with bytes per element, and resizes before decoding the elements: a
// crafted count just under the payload size briefly allocates (payload size) x sizeof(element),
// e.g. x592 for rmw_dds_common's NodeEntitiesInfo (two fixed 257-byte strings), x8 for
// sequence<double>. `max_payload_bytes` caps the payload size and with it that worst case: give
// small-message topics (graph info, parameters, lifecycle) a small limit.
// Bounds: the generated code does not check bounded fields. A sequence<T, 1> decodes with any
// length, and a string<256> longer than 256 is silently cut to 256 (fastrtps::fixed_string);
// callers that rely on a bound must check it.
#pragma once

#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <utility>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace afford::msgs {

// Larger than any message the pipeline sends (a 640x480 RGB-D frame is under 2 MiB) with room.
inline constexpr std::uint32_t kDefaultMaxPayloadBytes = 64u * 1024u * 1024u;

struct DeserializeResult {
  bool ok = false;
  std::string error;  // empty when ok; otherwise names the type and the problem
  explicit operator bool() const { return ok; }
};

namespace detail {

inline DeserializeResult deserialize_error(const eprosima::fastdds::dds::TopicDataType& type,
                                           const std::string& what) {
  return {false, "malformed " + std::string(type.getName()) + " sample: " + what};
}

// The checks the generated code skips; empty string when the payload looks well-formed.
inline std::string payload_problem(const eprosima::fastrtps::rtps::SerializedPayload_t& payload,
                                   std::uint32_t max_payload_bytes) {
  if (payload.data == nullptr) return "no payload buffer";
  if (payload.length > payload.max_size) {
    return "length " + std::to_string(payload.length) + " exceeds its buffer of " +
           std::to_string(payload.max_size) + " bytes";
  }
  if (payload.length > max_payload_bytes) {
    return std::to_string(payload.length) + " bytes, more than the limit of " +
           std::to_string(max_payload_bytes);
  }
  if (payload.length < 4) {
    return "only " + std::to_string(payload.length) + " bytes, shorter than the CDR header";
  }
  // Encapsulation id (big-endian 16 bits): plain CDR is 0x0000 (BE) or 0x0001 (LE), which is
  // all ROS 2 sends; anything else is garbage for these types.
  if (payload.data[0] != 0 || payload.data[1] > 1) {
    constexpr char kHex[] = "0123456789abcdef";
    std::string id = "0x0000";
    id[2] = kHex[payload.data[0] >> 4];
    id[3] = kHex[payload.data[0] & 0xf];
    id[4] = kHex[payload.data[1] >> 4];
    id[5] = kHex[payload.data[1] & 0xf];
    return "unknown CDR encapsulation " + id + " (ROS 2 sends plain CDR, 0x0000 or 0x0001)";
  }
  return {};
}

}  // namespace detail

// Generic form for code that only has the TopicDataType (the runtime). On failure `data` may be
// partly overwritten: discard that sample.
inline DeserializeResult safe_deserialize(
    eprosima::fastdds::dds::TopicDataType& type,
    eprosima::fastrtps::rtps::SerializedPayload_t& payload, void* data,
    std::uint32_t max_payload_bytes = kDefaultMaxPayloadBytes) noexcept {
  try {
    if (const std::string problem = detail::payload_problem(payload, max_payload_bytes);
        !problem.empty()) {
      return detail::deserialize_error(type, problem);
    }
    if (!type.deserialize(&payload, data)) {
      return detail::deserialize_error(
          type, "payload of " + std::to_string(payload.length) +
                    " bytes ends early or has a length field beyond its end");
    }
    return {true, {}};
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    return detail::deserialize_error(type, std::string("CDR error: ") + e.what());
  } catch (const std::bad_alloc&) {
    return detail::deserialize_error(type, "a length field asks for more memory than is free");
  } catch (const std::exception& e) {
    return detail::deserialize_error(type, e.what());
  } catch (...) {
    return detail::deserialize_error(type, "unknown exception while decoding");
  }
}

// Typed form: `out` changes only when the whole payload decoded.
template <class PubSubType>
DeserializeResult safe_deserialize(PubSubType& type,
                                   eprosima::fastrtps::rtps::SerializedPayload_t& payload,
                                   typename PubSubType::type& out,
                                   std::uint32_t max_payload_bytes = kDefaultMaxPayloadBytes) noexcept {
  try {
    typename PubSubType::type sample;
    DeserializeResult result = safe_deserialize(
        static_cast<eprosima::fastdds::dds::TopicDataType&>(type), payload, &sample,
        max_payload_bytes);
    if (result) out = std::move(sample);
    return result;
  } catch (...) {  // constructing the sample can only fail on memory
    return {false, "out of memory creating a sample"};
  }
}

}  // namespace afford::msgs
