#include "raw_type.hpp"

#include <mutex>
#include <set>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace afford::introspection {
namespace dds = eprosima::fastdds::dds;
using namespace afford::runtime;

std::string dds_type_name(const std::string& ros_type) {
  const size_t a = ros_type.find('/'), b = ros_type.rfind('/');
  return ros_type.substr(0, a) + "::" + ros_type.substr(a + 1, b - a - 1) + "::dds_::" +
         ros_type.substr(b + 1) + "_";
}
TypeInfo raw_type_info(const std::string& ros_type, std::uint32_t max_size) {
  const std::string dds = dds_type_name(ros_type);
  return TypeInfo{dds, ros_type, [dds, max_size] { return std::make_unique<RawType>(dds, max_size); }};
}

// The raw type must be what this participant knows the name as: a typed registration (the
// session's own entities) would be handed byte vectors it cannot serialize.
void register_raw(Session& s, const TypeInfo& t) {
  auto* p = s.ctx->participant();
  static std::mutex m;
  static std::set<std::pair<const void*, std::string>> raw;  // (participant, type) registered raw
  std::lock_guard<std::mutex> lock(m);
  if (p->find_type(t.dds_name).get()) {
    if (!raw.count({p, t.dds_name})) throw std::runtime_error("this session already uses " + t.ros_name + " with its own type");
    return;
  }
  if (dds::TypeSupport(make_safe_type(t.make()).release()).register_type(p, t.dds_name) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register type " + t.ros_name);
  }
  raw.insert({p, t.dds_name});
}

}  // namespace afford::introspection
