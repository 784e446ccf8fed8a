// A type-erased CDR codec driven by the interface packages' own IDL files (installed beside each
// package as share/<pkg>/<msg|srv>/<Name>.idl, the files fastddsgen generated the C++ from):
// the CLI echoes, publishes and calls any ROS 2 type of interfaces/ with one mechanism and no
// generated code per type. Covers rosidl's IDL subset: modules, structs, constants (skipped),
// annotations (skipped), primitives, string / string<N>, sequence<T> / sequence<T, N>, T name[N].
// Wire format: XCDR1 little endian with the 4-byte encapsulation header, as rmw_fastrtps writes.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace afford::introspection::idl {

enum class Kind { Bool, Octet, Char, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float, Double, String, Struct };

struct Field {
  std::string name;
  Kind kind = Kind::Int32;
  std::string struct_name;  // Kind::Struct: "pkg::msg::T"
  enum class Shape { Single, Sequence, Array } shape = Shape::Single;
  uint32_t length = 0;        // Array: element count; Sequence: bound (0 = unbounded)
  uint32_t string_bound = 0;  // string<N>: N (0 = unbounded)
};

struct Struct {
  std::string name;  // "pkg::msg::T"
  std::vector<Field> fields;
};

class Registry {
 public:
  // `roots`: folders laid out as <root>/<pkg>/<msg|srv>/<Name>.idl.
  explicit Registry(std::vector<std::string> roots);
  // Roots from $AFFORD_IDL_PATH (colon-separated), then every prefix of $COLCON_PREFIX_PATH
  // (<prefix>/<pkg>/share and <prefix>/share), $AMENT_PREFIX_PATH and $CMAKE_PREFIX_PATH
  // (<prefix>/share).
  static Registry& from_environment();

  // "pkg/msg/T", "pkg/srv/T_Request" or "pkg::msg::T" (also "pkg::msg::dds_::T_"). Throws
  // std::runtime_error naming the type and the folders searched when it cannot be found or parsed.
  const Struct& get(const std::string& type);

 private:
  void load(const std::string& pkg, const std::string& sub, const std::string& file,
            const std::string& wanted);
  std::vector<std::string> roots_;
  std::map<std::string, std::unique_ptr<Struct>> structs_;
};

// The sample as ROS 2-style YAML ("field: value", nested maps, "- item" lists). Sequences and
// strings longer than `truncate` are cut with '...' (ros2 topic echo's --truncate-length).
// Throws std::runtime_error when the bytes do not fit the type (truncated, bad length).
std::string to_yaml(Registry& reg, const Struct& type, const std::vector<uint8_t>& cdr,
                    size_t truncate = 128);

// CDR bytes (with the encapsulation header) from a YAML map; absent fields take their zero
// value. Throws std::runtime_error naming the field and the problem (unknown field, wrong type,
// out of range, wrong array length, bound exceeded).
std::vector<uint8_t> from_yaml(Registry& reg, const Struct& type, const YAML::Node& value);

}  // namespace afford::introspection::idl
