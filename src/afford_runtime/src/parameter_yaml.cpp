// ROS 2 parameter files (rcl_yaml_param_parser's layout) and `-p name:=value` values.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <regex>
#include <stdexcept>

#include "afford_runtime/parameter.hpp"

namespace afford::runtime {
namespace {

bool is_bool(const std::string& s, bool& out) {
  static const char* t[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const char* f[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  for (auto* x : t) if (s == x) { out = true; return true; }
  for (auto* x : f) if (s == x) { out = false; return true; }
  return false;
}

// The double a decimal number's text stands for; none when it is out of a double's range (errno
// ERANGE: 1e999, 1e-999, an integer of 400 digits), where rcl_yaml_param_parser's strtod check
// fails too, so ROS 2 keeps the text as a string and so does this.
std::optional<double> finite_double(const std::string& s) {
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (errno == ERANGE || end != s.c_str() + s.size()) return std::nullopt;
  return d;
}

// A plain (unquoted) scalar is typed; a quoted one is a string.
ParameterValue scalar(const YAML::Node& n) {
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return ParameterValue(s);
  bool b;
  if (is_bool(s, b)) return ParameterValue(b);
  static const std::regex int_re("[-+]?(0|[1-9][0-9]*)");
  static const std::regex float_re(
      "[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
  if (std::regex_match(s, int_re)) {
    try {
      return ParameterValue(static_cast<int64_t>(std::stoll(s)));
    } catch (const std::out_of_range&) {  // beyond int64: a double, as rcl's parser
      const auto d = finite_double(s);
      return d ? ParameterValue(*d) : ParameterValue(s);
    }
  }
  if (std::regex_match(s, float_re)) {
    if (s.find("inf") != std::string::npos || s.find("Inf") != std::string::npos ||
        s.find("INF") != std::string::npos) {
      return ParameterValue(s[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    }
    if (s.find("nan") != std::string::npos || s.find("NaN") != std::string::npos ||
        s.find("NAN") != std::string::npos) {
      return ParameterValue(std::nan(""));
    }
    const auto d = finite_double(s);
    return d ? ParameterValue(*d) : ParameterValue(s);
  }
  return ParameterValue(s);
}

ParameterValue value_of(const YAML::Node& n, const std::string& where) {
  if (n.IsNull()) return ParameterValue();
  if (n.IsScalar()) return scalar(n);
  if (!n.IsSequence()) throw std::runtime_error(where + ": a parameter value must be a scalar or a list");
  if (n.size() == 0) return ParameterValue(std::vector<std::string>{});
  std::vector<ParameterValue> items;
  for (const auto& e : n) {
    if (!e.IsScalar()) throw std::runtime_error(where + ": nested lists are not parameter values");
    items.push_back(scalar(e));
  }
  const auto t = items[0].type();
  bool all_num = true;
  for (const auto& i : items) {
    all_num = all_num && (i.type() == ParameterType::Integer || i.type() == ParameterType::Double);
  }
  bool same = true;
  for (const auto& i : items) same = same && i.type() == t;
  if (!same && all_num) {  // [1, 2.5] is a double array
    std::vector<double> v;
    for (const auto& i : items) {
      v.push_back(i.type() == ParameterType::Integer ? static_cast<double>(i.get<int64_t>())
                                                     : i.get<double>());
    }
    return ParameterValue(v);
  }
  if (!same) throw std::runtime_error(where + ": a list mixes types");
  switch (t) {
    case ParameterType::Bool: { std::vector<bool> v; for (auto& i : items) v.push_back(i.get<bool>()); return ParameterValue(v); }
    case ParameterType::Integer: { std::vector<int64_t> v; for (auto& i : items) v.push_back(i.get<int64_t>()); return ParameterValue(v); }
    case ParameterType::Double: { std::vector<double> v; for (auto& i : items) v.push_back(i.get<double>()); return ParameterValue(v); }
    default: { std::vector<std::string> v; for (auto& i : items) v.push_back(i.get<std::string>()); return ParameterValue(v); }
  }
}

void flatten(const YAML::Node& map, const std::string& prefix, ParameterOverrides& out,
             const std::string& where) {
  for (const auto& kv : map) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      flatten(kv.second, key, out, where);
    } else {
      out[key] = value_of(kv.second, where + " parameter '" + key + "'");
    }
  }
}

// Does a key of the file (possibly nested under namespace keys) name this node?
bool matches(std::string key, const std::string& node_fqn) {
  if (key == "/**") return true;
  if (key.empty()) return false;
  if (key[0] != '/') key = "/" + key;
  if (key == node_fqn) return true;
  const auto base = node_fqn.substr(node_fqn.rfind('/') + 1);
  if (key == "/**/" + base) return true;
  // "/*" matches one namespace level: "/*/name" matches "/ns/name".
  if (key.rfind("/*/", 0) == 0 && key.substr(3) == base) {
    return std::count(node_fqn.begin(), node_fqn.end(), '/') == 2;
  }
  return false;
}

void collect(const YAML::Node& map, const std::string& path, const std::string& node_fqn,
             ParameterOverrides& wild, ParameterOverrides& exact, const std::string& where) {
  for (const auto& kv : map) {
    if (!kv.second.IsMap()) {
      throw std::runtime_error(where + ": key '" + kv.first.Scalar() +
                               "' should map a node name to 'ros__parameters'");
    }
    std::string key = kv.first.Scalar();
    std::string full = path.empty() ? key : path + (key[0] == '/' ? "" : "/") + key;
    if (const YAML::Node params = kv.second["ros__parameters"]) {
      // A list or a scalar here would be iterated as a map: yaml-cpp's anonymous "invalid node"
      // (found by fuzz_parameter_yaml).
      if (!params.IsMap() && !params.IsNull()) {
        throw std::runtime_error(where + ": '" + full + "': ros__parameters must map parameter names to values");
      }
      if (matches(full, node_fqn)) {
        flatten(params, "", full.find('*') != std::string::npos ? wild : exact, where);
      }
    } else {
      collect(kv.second, full, node_fqn, wild, exact, where);
    }
  }
}

}  // namespace

ParameterValue parse_parameter_value(const std::string& text) {
  try {
    return value_of(YAML::Load(text), "value '" + text + "'");
  } catch (const YAML::Exception&) {
    return ParameterValue(text);  // not YAML at all: take it as a string, as rcl does
  }
}

ParameterOverrides load_parameter_file(const std::string& path, const std::string& node_fqn) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("parameter file '" + path + "' cannot be read");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("parameter file '" + path + "' is not valid YAML: " + e.what());
  }
  if (root.IsNull()) return {};
  if (!root.IsMap()) {
    throw std::runtime_error("parameter file '" + path + "': top level must map node names");
  }
  ParameterOverrides wild, exact;
  try {
    collect(root, "", node_fqn, wild, exact, "parameter file '" + path + "'");
  } catch (const YAML::Exception& e) {  // any other shape yaml-cpp refuses, with the file's name
    throw std::runtime_error("parameter file '" + path + "': " + e.what());
  }
  for (auto& [k, v] : exact) wild[k] = v;  // a node's own section wins over "/**"
  return wild;
}

}  // namespace afford::runtime
