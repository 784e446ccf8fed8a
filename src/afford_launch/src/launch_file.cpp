#include "afford_launch/launch_file.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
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

runtime::ParameterValue value_of(const YAML::Node& v) {
  YAML::Emitter e;
  e << YAML::Flow << v;
  return runtime::parse_parameter_value(e.c_str());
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

}  // namespace

LaunchDescription load_launch_file(const std::string& path) {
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
  const YAML::Node list = root["launch"];
  if (!list || !list.IsSequence()) fail(path, "top level", "expected a list under 'launch:'");
  int i = 0;
  for (const auto& entity : list) {
    const std::string where = "launch[" + std::to_string(i++) + "]";
    if (!entity.IsMap() || entity.size() != 1)
      fail(path, where, "each entry is one of container:, lifecycle_manager:, process:");
    const std::string kind = entity.begin()->first.as<std::string>();
    const YAML::Node n = entity.begin()->second;
    if (!n.IsMap()) fail(path, where, kind + " must be a map");
    try {
      if (kind == "container") {
        ContainerSpec c;
        c.name = str(n, "name", path, where, true);
        c.name_space = str(n, "namespace", path, where, false, "/");
        c.executor = str(n, "executor", path, where, false, "single");
        if (c.executor != "single" && c.executor != "multi" && c.executor != "isolated")
          fail(path, where, "executor '" + c.executor + "': expected single, multi or isolated");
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
        d.processes.push_back(std::move(p));
      } else {
        fail(path, where, "unknown entity '" + kind + "' (container, lifecycle_manager, process)");
      }
    } catch (const YAML::Exception& e) {
      fail(path, where, e.what());
    }
  }
  return d;
}

}  // namespace afford::launch
