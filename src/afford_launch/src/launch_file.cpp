#include "afford_launch/launch_file.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <stdexcept>

namespace afford::launch {

namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
  throw std::runtime_error(file + ": " + where + ": " + what);
}

std::string str(const YAML::Node& n, const char* key, const std::string& file, const std::string& where,
                bool required, const std::string& def = "") {
  const YAML::Node v = n[key];
  if (!v) {
    if (required) fail(file, where, std::string("missing '") + key + "'");
    return def;
  }
  if (!v.IsScalar()) fail(file, where, std::string("'") + key + "' must be a string");
  return v.as<std::string>();
}

// YAML text of a parameter value that keeps quoted scalars quoted (an emitter would write
// '0510175411' back plain, and it would be read as a number).
std::string yaml_text(const YAML::Node& v) {
  if (v.IsSequence()) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + yaml_text(v[i]);
    return out + "]";
  }
  YAML::Emitter e;
  if (v.IsScalar() && v.Tag() == "!") e << YAML::DoubleQuoted << v.Scalar();
  else e << YAML::Flow << v;
  return e.c_str();
}

// A parameter value the runtime refuses (a map inside a list, ...): caught where the file and the
// entity are known and reported with them (found by fuzz_launch_yaml: it escaped without either).
struct ValueError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

runtime::ParameterValue value_of(const YAML::Node& v) {
  try {
    return runtime::parse_parameter_value(yaml_text(v));
  } catch (const std::runtime_error& e) {
    throw ValueError(e.what());
  }
}

void flatten(const YAML::Node& map, const std::string& prefix, runtime::ParameterOverrides& out) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) flatten(kv.second, key + ".", out);
    else out[key] = value_of(kv.second);
  }
}

std::string resolve(const std::string& file, const std::string& p) {
  if (fs::path(p).is_absolute()) return p;
  const fs::path dir = fs::absolute(file).parent_path();
  for (const fs::path& base : {dir, dir.parent_path()}) {
    if (fs::exists(base / p)) return (base / p).lexically_normal().string();
  }
  return (dir / p).string();  // reported when the file is read
}

ComponentSpec component(const YAML::Node& n, const std::string& file, const std::string& where) {
  if (!n.IsMap()) fail(file, where, "a component must be a map");
  ComponentSpec c;
  c.package = str(n, "package", file, where, true);
  c.plugin = str(n, "plugin", file, where, true);
  c.name = str(n, "name", file, where, false);
  c.name_space = str(n, "namespace", file, where, false);
  if (const auto ps = n["parameters"]) {
    if (!ps.IsSequence()) fail(file, where, "'parameters' must be a list of files and maps");
    for (const auto& p : ps) {
      if (p.IsScalar()) {
        const std::string path = resolve(file, p.as<std::string>());
        if (!fs::exists(path)) fail(file, where, "parameter file '" + p.as<std::string>() + "' not found");
        c.parameter_files.push_back(path);
      } else if (p.IsMap()) {
        flatten(p, "", c.inline_parameters);
      } else {
        fail(file, where, "'parameters' entries must be file names or maps");
      }
    }
  }
  if (const auto rs = n["remaps"]) {
    if (!rs.IsMap()) fail(file, where, "'remaps' must be a map from: to");
    for (const auto& kv : rs) c.remaps.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
  }
  return c;
}

size_t open_count(const std::string& text) {
  size_t n = 0;
  for (size_t p = text.find("$("); p != std::string::npos; p = text.find("$(", p + 2)) ++n;
  return n;
}

// Replaces every $(var name) in the scalars under `n` (in place).
void substitute(YAML::Node n, const std::map<std::string, std::string>& values, const std::string& file,
                const std::string& where) {
  if (n.IsScalar()) {
    std::string text = n.Scalar();
    if (text.find("$(") == std::string::npos) return;
    std::string out;
    size_t pos = 0;
    while (true) {
      const size_t open = text.find("$(", pos);
      if (open == std::string::npos) break;
      const size_t close = text.find(')', open);
      if (close == std::string::npos) fail(file, where, "unclosed substitution in '" + text + "'");
      const std::string inner = text.substr(open + 2, close - open - 2);
      if (inner.rfind("var ", 0) != 0)
        fail(file, where, "unknown substitution '$(" + inner + ")' (only $(var name))");
      const std::string name = inner.substr(4);
      const auto v = values.find(name);
      if (v == values.end()) fail(file, where, "$(var " + name + "): no launch argument '" + name + "' is declared");
      out += text.substr(pos, open - pos) + v->second;
      pos = close + 1;
    }
    const std::string value = out + text.substr(pos);
    // A plain (unquoted) scalar that is one whole $(var x) takes the value as YAML, as ROS 2
    // launch reads a LaunchConfiguration in parameters: "[a, b]" becomes a list, "3" a number.
    const bool whole = open_count(text) == 1 && text.rfind("$(", 0) == 0 && text.back() == ')';
    if (whole && n.Tag() == "?" && !value.empty()) {
      try {
        const YAML::Node parsed = YAML::Load(value);
        if (parsed.IsSequence() || parsed.IsMap()) {
          n = parsed;
          return;
        }
      } catch (const YAML::Exception&) {
      }
    }
    const bool quoted = n.Tag() == "!";
    n = value;
    if (quoted) n.SetTag("!");
  } else if (n.IsMap()) {
    for (auto kv : n) substitute(kv.second, values, file, where);
  } else if (n.IsSequence()) {
    for (auto e : n) substitute(e, values, file, where);
  }
}

// The `arg:` entities and the value of each (given, else its default).
void read_arguments(const YAML::Node& list, const std::map<std::string, std::string>& given,
                    const std::string& path, LaunchDescription& d) {
  int i = 0;
  for (const auto& entity : list) {
    const std::string where = "launch[" + std::to_string(i++) + "]";
    if (!entity.IsMap() || entity.size() != 1 || entity.begin()->first.as<std::string>() != "arg") continue;
    const YAML::Node n = entity.begin()->second;
    if (!n.IsMap()) fail(path, where, "arg must be a map");
    ArgumentSpec a;
    a.name = str(n, "name", path, where, true);
    a.has_default = static_cast<bool>(n["default"]);
    a.default_value = str(n, "default", path, where, false);
    a.description = str(n, "description", path, where, false);
    const auto g = given.find(a.name);
    if (g != given.end()) d.argument_values[a.name] = g->second;
    else if (a.has_default) d.argument_values[a.name] = a.default_value;
    else fail(path, where, "launch argument '" + a.name + "' has no default: give it as " + a.name + ":=VALUE");
    d.arguments.push_back(std::move(a));
  }
  for (const auto& [name, value] : given)
    if (!d.argument_values.count(name))
      fail(path, "arguments", "'" + name + ":=" + value + "' given, but the file declares no such argument");
}

}  // namespace

std::map<std::string, std::string> parse_launch_arguments(const std::vector<std::string>& words) {
  std::map<std::string, std::string> out;
  for (const auto& w : words) {
    const size_t eq = w.find(":=");
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("launch argument '" + w + "': expected name:=value");
    out[w.substr(0, eq)] = w.substr(eq + 2);
  }
  return out;
}

LaunchDescription load_launch_file(const std::string& path,
                                   const std::map<std::string, std::string>& arguments) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the launch file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
  LaunchDescription d;
  d.path = path;
  if (!root.IsMap()) fail(path, "top level", "expected a map with a list under 'launch:'");
  const YAML::Node list = root["launch"];
  if (!list || !list.IsSequence()) fail(path, "top level", "expected a list under 'launch:'");
  try {
    read_arguments(list, arguments, path, d);
  } catch (const YAML::Exception& e) {
    fail(path, "arguments", e.what());
  } catch (const ValueError& e) {
    fail(path, "arguments", e.what());
  }
  int i = 0;
  for (const auto& entity : list) {
    const std::string where = "launch[" + std::to_string(i++) + "]";
    if (!entity.IsMap() || entity.size() != 1)
      fail(path, where, "each entry is one of container:, lifecycle_manager:, process:, arg:");
    // Every yaml-cpp conversion below (a key that is a list, a map where a string belongs) is
    // turned into an error naming the file and the entry.
    try {
      const std::string kind = entity.begin()->first.as<std::string>();
      const YAML::Node n = YAML::Clone(entity.begin()->second);
      if (!n.IsMap()) fail(path, where, kind + " must be a map");
      if (kind == "arg") continue;  // read above
      substitute(n, d.argument_values, path, where);
      if (kind == "container") {
        ContainerSpec c;
        c.name = str(n, "name", path, where, true);
        c.name_space = str(n, "namespace", path, where, false, "/");
        c.executor = str(n, "executor", path, where, false, "single");
        if (c.executor != "single" && c.executor != "multi" && c.executor != "isolated")
          fail(path, where, "executor '" + c.executor + "': expected single, multi or isolated");
        c.respawn = n["respawn"] && n["respawn"].as<bool>();
        if (const auto args = n["arguments"]) {
          if (!args.IsSequence()) fail(path, where, "'arguments' must be a list of strings");
          for (const auto& a : args) {
            if (!a.IsScalar()) fail(path, where, "'arguments' must be a list of strings");
            c.arguments.push_back(a.as<std::string>());
          }
        }
        int j = 0;
        for (const auto& comp : n["components"])
          c.components.push_back(component(comp, path, where + ".components[" + std::to_string(j++) + "]"));
        d.containers.push_back(std::move(c));
      } else if (kind == "lifecycle_manager") {
        ManagerSpec m;
        for (const auto& kv : n) {
          const std::string k = kv.first.as<std::string>();
          if (k == "name") m.name = kv.second.as<std::string>();
          else if (k == "namespace") m.name_space = kv.second.as<std::string>();
          else m.parameters[k] = value_of(kv.second);
        }
        if (!m.parameters.count("node_names")) fail(path, where, "missing 'node_names'");
        d.managers.push_back(std::move(m));
      } else if (kind == "process") {
        ProcessSpec p;
        p.name = str(n, "name", path, where, true);
        if (!n["cmd"] || !n["cmd"].IsSequence() || n["cmd"].size() == 0)
          fail(path, where, "'cmd' must be a non-empty list");
        for (const auto& a : n["cmd"]) p.cmd.push_back(a.as<std::string>());
        p.respawn = n["respawn"] && n["respawn"].as<bool>();
        if (const auto on_exit = n["on_exit"]) {
          const std::string action = on_exit.as<std::string>();
          if (action != "shutdown")
            fail(path, where, "on_exit '" + action + "': the only action is 'shutdown'");
          if (p.respawn) fail(path, where, "on_exit: shutdown and respawn: true contradict each other");
          p.shutdown_on_exit = true;
        }
        d.processes.push_back(std::move(p));
      } else {
        fail(path, where, "unknown entity '" + kind + "' (container, lifecycle_manager, process, arg)");
      }
    } catch (const YAML::Exception& e) {
      fail(path, where, e.what());
    } catch (const ValueError& e) {
      fail(path, where, e.what());
    }
  }
  return d;
}

}  // namespace afford::launch
