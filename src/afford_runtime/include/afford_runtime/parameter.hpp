// Parameters with rcl_interfaces' types and semantics: typed values, descriptors with ranges
// and read-only, validation callbacks, overrides from YAML files and `-p name:=value`.
// No DDS here; parameter_services.cpp exposes a ParameterStore through the rcl_interfaces services.
#pragma once

#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace afford::runtime {

// Index of each alternative == rcl_interfaces/msg/ParameterType value.
enum class ParameterType : uint8_t {
  NotSet = 0, Bool = 1, Integer = 2, Double = 3, String = 4, ByteArray = 5,
  BoolArray = 6, IntegerArray = 7, DoubleArray = 8, StringArray = 9,
};
const char* to_string(ParameterType t);

class ParameterValue {
 public:
  using Storage = std::variant<std::monostate, bool, int64_t, double, std::string,
                               std::vector<uint8_t>, std::vector<bool>, std::vector<int64_t>,
                               std::vector<double>, std::vector<std::string>>;
  ParameterValue() = default;
  ParameterValue(bool v) : v_(v) {}
  ParameterValue(int v) : v_(int64_t{v}) {}
  ParameterValue(int64_t v) : v_(v) {}
  ParameterValue(double v) : v_(v) {}
  ParameterValue(const char* v) : v_(std::string(v)) {}
  ParameterValue(std::string v) : v_(std::move(v)) {}
  ParameterValue(std::vector<uint8_t> v) : v_(std::move(v)) {}
  ParameterValue(std::vector<bool> v) : v_(std::move(v)) {}
  ParameterValue(std::vector<int64_t> v) : v_(std::move(v)) {}
  ParameterValue(std::vector<double> v) : v_(std::move(v)) {}
  ParameterValue(std::vector<std::string> v) : v_(std::move(v)) {}

  ParameterType type() const { return static_cast<ParameterType>(v_.index()); }
  const Storage& storage() const { return v_; }
  // Throws std::invalid_argument naming both types when the value holds another type.
  template <class T>
  const T& get() const {
    if (const T* p = std::get_if<T>(&v_)) return *p;
    throw std::invalid_argument(std::string("parameter holds ") + afford::runtime::to_string(type()) +
                                ", not the requested type");
  }
  std::string to_string() const;  // as YAML would print it
  bool operator==(const ParameterValue& o) const { return v_ == o.v_; }
  bool operator!=(const ParameterValue& o) const { return !(*this == o); }

 private:
  Storage v_;
};

// Parses a scalar or flow sequence the way rcl's YAML parser types it: true/false -> bool,
// integer -> int64, float -> double, [..] -> arrays, anything else (or quoted) -> string.
ParameterValue parse_parameter_value(const std::string& yaml_text);

struct Parameter {
  std::string name;
  ParameterValue value;
};

struct FloatingPointRange { double from_value, to_value, step; };
struct IntegerRange { int64_t from_value, to_value; uint64_t step; };

struct ParameterDescriptor {
  std::string name;
  ParameterType type = ParameterType::NotSet;
  std::string description;
  std::string additional_constraints;
  bool read_only = false;
  bool dynamic_typing = false;
  std::optional<FloatingPointRange> floating_point_range;
  std::optional<IntegerRange> integer_range;
};

struct SetParametersResult {
  bool successful = true;
  std::string reason;
};

// Parameter overrides for one node, from `-p` and YAML files (later sources win).
using ParameterOverrides = std::map<std::string, ParameterValue>;

// Reads a ROS 2 parameter file and returns the overrides that apply to the node with fully
// qualified name `node_fqn` ("/ns/name"): keys "/**", "/**/name", "name", "/ns/name" and nested
// namespaces ("ns: name: ros__parameters:"), nested parameter maps flattened with '.'.
// Throws std::runtime_error naming the file and the problem when it is unreadable or malformed.
ParameterOverrides load_parameter_file(const std::string& path, const std::string& node_fqn);

// All parameters of one node: declared values, descriptors, validation callbacks.
class ParameterStore {
 public:
  using OnSetCallback = std::function<SetParametersResult(const std::vector<Parameter>&)>;
  using Handle = std::list<OnSetCallback>::iterator;
  // Called after a successful change with the new, changed and deleted parameters.
  using OnChanged = std::function<void(const std::vector<Parameter>& added,
                                       const std::vector<Parameter>& changed,
                                       const std::vector<Parameter>& deleted)>;

  explicit ParameterStore(ParameterOverrides overrides = {}, bool allow_undeclared = false);
  // Replaces the overrides and the undeclared-parameters policy (before any declaration).
  void reset(ParameterOverrides overrides, bool allow_undeclared);

  // Declares with the override's value if there is one, else `default_value`; the type of the
  // parameter is that of the default unless dynamic_typing. Throws std::invalid_argument when
  // already declared, when the override has the wrong type or violates the descriptor.
  ParameterValue declare(const std::string& name, const ParameterValue& default_value,
                         ParameterDescriptor descriptor = {});
  void undeclare(const std::string& name);
  bool has(const std::string& name) const;
  // Throws std::out_of_range naming the parameter when it is not declared.
  ParameterValue get(const std::string& name) const;
  std::optional<ParameterValue> get_if(const std::string& name) const;
  ParameterDescriptor describe(const std::string& name) const;
  // Each parameter set separately (rcl_interfaces SetParameters): one result per parameter.
  std::vector<SetParametersResult> set(const std::vector<Parameter>& params);
  // All or none (SetParametersAtomically).
  SetParametersResult set_atomically(const std::vector<Parameter>& params);
  // Names with one of `prefixes` (all when empty), at most `depth` dots below it (0 = any).
  std::vector<std::string> list(const std::vector<std::string>& prefixes, uint64_t depth) const;

  Handle add_on_set_callback(OnSetCallback cb);
  void remove_on_set_callback(Handle h);
  void set_on_changed(OnChanged cb) { on_changed_ = std::move(cb); }
  const ParameterOverrides& overrides() const { return overrides_; }

 private:
  struct Entry {
    ParameterValue value;
    ParameterDescriptor descriptor;
  };
  // Checks type, read-only and ranges; empty string when acceptable.
  std::string check(const Entry* existing, const Parameter& p) const;

  mutable std::recursive_mutex mutex_;
  ParameterOverrides overrides_;
  bool allow_undeclared_;
  std::map<std::string, Entry> params_;
  std::list<OnSetCallback> callbacks_;
  OnChanged on_changed_;
};

}  // namespace afford::runtime
