#include "afford_runtime/parameter.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace afford::runtime {

const char* to_string(ParameterType t) {
  switch (t) {
    case ParameterType::NotSet: return "not set";
    case ParameterType::Bool: return "bool";
    case ParameterType::Integer: return "integer";
    case ParameterType::Double: return "double";
    case ParameterType::String: return "string";
    case ParameterType::ByteArray: return "byte array";
    case ParameterType::BoolArray: return "bool array";
    case ParameterType::IntegerArray: return "integer array";
    case ParameterType::DoubleArray: return "double array";
    case ParameterType::StringArray: return "string array";
  }
  return "unknown";
}

namespace {

std::string scalar_text(bool v) { return v ? "true" : "false"; }
std::string scalar_text(int64_t v) { return std::to_string(v); }
std::string scalar_text(uint8_t v) { return std::to_string(static_cast<int>(v)); }
std::string scalar_text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  std::string s = os.str();
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string scalar_text(const std::string& v) { return "'" + v + "'"; }

template <class V>
std::string list_text(const V& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    using E = typename V::value_type;
    out += scalar_text(static_cast<E>(v[i]));
  }
  return out + "]";
}

}  // namespace

std::string ParameterValue::to_string() const {
  struct V {
    std::string operator()(std::monostate) const { return "null"; }
    std::string operator()(bool b) const { return scalar_text(b); }
    std::string operator()(int64_t i) const { return scalar_text(i); }
    std::string operator()(double d) const { return scalar_text(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<uint8_t>& v) const { return list_text(v); }
    std::string operator()(const std::vector<bool>& v) const {
      std::string out = "[";
      for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + scalar_text(bool(v[i]));
      return out + "]";
    }
    std::string operator()(const std::vector<int64_t>& v) const { return list_text(v); }
    std::string operator()(const std::vector<double>& v) const { return list_text(v); }
    std::string operator()(const std::vector<std::string>& v) const { return list_text(v); }
  };
  return std::visit(V{}, v_);
}

// --- ParameterStore -----------------------------------------------------------------------

ParameterStore::ParameterStore(ParameterOverrides overrides, bool allow_undeclared)
    : overrides_(std::move(overrides)), allow_undeclared_(allow_undeclared) {}

void ParameterStore::reset(ParameterOverrides overrides, bool allow_undeclared) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  overrides_ = std::move(overrides);
  allow_undeclared_ = allow_undeclared;
}

std::string ParameterStore::check(const Entry* existing, const Parameter& p) const {
  if (!existing) {
    return allow_undeclared_ ? "" : "parameter '" + p.name + "' is not declared";
  }
  const auto& d = existing->descriptor;
  if (d.read_only) return "parameter '" + p.name + "' is read-only";
  if (!d.dynamic_typing && p.value.type() != existing->value.type() &&
      p.value.type() != ParameterType::NotSet) {
    return "parameter '" + p.name + "' has type " + to_string(existing->value.type()) +
           ", cannot set it to a " + to_string(p.value.type());
  }
  if (d.integer_range && p.value.type() == ParameterType::Integer) {
    const auto v = p.value.get<int64_t>();
    const auto& r = *d.integer_range;
    if (v < r.from_value || v > r.to_value) {
      return "parameter '" + p.name + "' = " + std::to_string(v) + " is outside [" +
             std::to_string(r.from_value) + ", " + std::to_string(r.to_value) + "]";
    }
    if (r.step > 0 && v != r.to_value && (v - r.from_value) % static_cast<int64_t>(r.step) != 0) {
      return "parameter '" + p.name + "' = " + std::to_string(v) + " is not on the step " +
             std::to_string(r.step) + " from " + std::to_string(r.from_value);
    }
  }
  if (d.floating_point_range && p.value.type() == ParameterType::Double) {
    const auto v = p.value.get<double>();
    const auto& r = *d.floating_point_range;
    if (!(v >= r.from_value && v <= r.to_value)) {
      return "parameter '" + p.name + "' = " + p.value.to_string() + " is outside [" +
             ParameterValue(r.from_value).to_string() + ", " +
             ParameterValue(r.to_value).to_string() + "]";
    }
    if (r.step > 0 && v != r.to_value) {
      const double k = (v - r.from_value) / r.step;
      if (std::fabs(k - std::round(k)) > 1e-9) {
        return "parameter '" + p.name + "' = " + p.value.to_string() + " is not on the step";
      }
    }
  }
  return "";
}

ParameterValue ParameterStore::declare(const std::string& name,
                                       const ParameterValue& default_value,
                                       ParameterDescriptor descriptor) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (name.empty()) throw std::invalid_argument("parameter name is empty");
  if (params_.count(name)) throw std::invalid_argument("parameter '" + name + "' already declared");
  descriptor.name = name;
  ParameterValue value = default_value;
  auto ov = overrides_.find(name);
  if (ov != overrides_.end()) value = ov->second;
  // An integer given where a double is declared ("rate: 5") is meant as a double.
  if (value.type() == ParameterType::Integer && default_value.type() == ParameterType::Double) {
    value = ParameterValue(static_cast<double>(value.get<int64_t>()));
  }
  descriptor.type = descriptor.dynamic_typing ? ParameterType::NotSet : default_value.type();
  Entry probe{default_value, descriptor};
  probe.descriptor.read_only = false;  // read-only parameters still take their initial value
  const std::string err = check(&probe, {name, value});
  if (!err.empty()) {
    throw std::invalid_argument(err + (ov != overrides_.end() ? " (value from an override)" : ""));
  }
  for (auto& cb : callbacks_) {
    auto r = cb({{name, value}});
    if (!r.successful) {
      throw std::invalid_argument("parameter '" + name + "' rejected: " + r.reason);
    }
  }
  params_[name] = Entry{value, descriptor};
  if (on_changed_) on_changed_({{name, value}}, {}, {});
  return value;
}

void ParameterStore::undeclare(const std::string& name) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  auto it = params_.find(name);
  if (it == params_.end()) throw std::out_of_range("parameter '" + name + "' is not declared");
  if (it->second.descriptor.read_only) {
    throw std::invalid_argument("parameter '" + name + "' is read-only");
  }
  Parameter gone{name, it->second.value};
  params_.erase(it);
  if (on_changed_) on_changed_({}, {}, {gone});
}

bool ParameterStore::has(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return params_.count(name) > 0;
}

ParameterValue ParameterStore::get(const std::string& name) const {
  auto v = get_if(name);
  if (!v) throw std::out_of_range("parameter '" + name + "' is not declared");
  return *v;
}

std::optional<ParameterValue> ParameterStore::get_if(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  auto it = params_.find(name);
  if (it == params_.end()) return std::nullopt;
  return it->second.value;
}

ParameterDescriptor ParameterStore::describe(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  auto it = params_.find(name);
  if (it == params_.end()) throw std::out_of_range("parameter '" + name + "' is not declared");
  return it->second.descriptor;
}

SetParametersResult ParameterStore::set_atomically(const std::vector<Parameter>& params) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  for (const auto& p : params) {
    auto it = params_.find(p.name);
    const std::string err = check(it == params_.end() ? nullptr : &it->second, p);
    if (!err.empty()) return {false, err};
  }
  for (auto& cb : callbacks_) {
    auto r = cb(params);
    if (!r.successful) return r;
  }
  std::vector<Parameter> added, changed, deleted;
  for (const auto& p : params) {
    auto it = params_.find(p.name);
    if (p.value.type() == ParameterType::NotSet) {  // setting NOT_SET deletes (rclcpp)
      if (it != params_.end()) {
        deleted.push_back({p.name, it->second.value});
        params_.erase(it);
      }
    } else if (it == params_.end()) {
      ParameterDescriptor d;
      d.name = p.name;
      d.type = p.value.type();
      params_[p.name] = Entry{p.value, d};
      added.push_back(p);
    } else {
      it->second.value = p.value;
      changed.push_back(p);
    }
  }
  if (on_changed_) on_changed_(added, changed, deleted);
  return {true, ""};
}

std::vector<SetParametersResult> ParameterStore::set(const std::vector<Parameter>& params) {
  std::vector<SetParametersResult> out;
  out.reserve(params.size());
  for (const auto& p : params) out.push_back(set_atomically({p}));
  return out;
}

std::vector<std::string> ParameterStore::list(const std::vector<std::string>& prefixes,
                                              uint64_t depth) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& entry : params_) {
    // Not a structured binding: C++17 lambdas may not capture one (clang refuses, gcc allows).
    const std::string& name = entry.first;
    auto dots_after = [&](size_t from) {
      uint64_t n = 0;
      for (size_t i = from; i < name.size(); ++i) n += name[i] == '.';
      return n;
    };
    bool keep = false;
    if (prefixes.empty()) {
      keep = depth == 0 || dots_after(0) < depth;
    } else {
      for (const auto& pre : prefixes) {
        if (name == pre || name.rfind(pre + ".", 0) == 0) {
          keep = depth == 0 || dots_after(pre.size() + 1) < depth;
          if (keep) break;
        }
      }
    }
    if (keep) out.push_back(name);
  }
  return out;
}

ParameterStore::Handle ParameterStore::add_on_set_callback(OnSetCallback cb) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  callbacks_.push_back(std::move(cb));
  return std::prev(callbacks_.end());
}

void ParameterStore::remove_on_set_callback(Handle h) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  callbacks_.erase(h);
}

}  // namespace afford::runtime
