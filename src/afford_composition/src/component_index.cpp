#include "afford_composition/component_index.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace afford::composition {

namespace fs = std::filesystem;
namespace {
constexpr const char* kResource = "share/ament_index/resource_index/afford_components";

void split_into(const char* env, std::vector<std::string>& out) {
  if (!env) return;
  std::stringstream ss(env);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.push_back(item);
}
}  // namespace

std::vector<std::string> component_prefixes() {
  std::vector<std::string> out;
  split_into(std::getenv("AFFORD_COMPONENT_PATH"), out);
  split_into(std::getenv("AMENT_PREFIX_PATH"), out);
  split_into(std::getenv("CMAKE_PREFIX_PATH"), out);
  // install/<pkg>/bin/program -> install/*
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path install = exe.parent_path().parent_path().parent_path();
    for (const auto& d : fs::directory_iterator(install, ec))
      if (d.is_directory()) out.push_back(d.path().string());
  }
  std::vector<std::string> unique;
  std::set<std::string> seen;
  for (auto& p : out)
    if (seen.insert(p).second) unique.push_back(p);
  return unique;
}

std::vector<ComponentEntry> list_components(const std::string& package) {
  std::vector<ComponentEntry> out;
  std::set<std::string> packages_seen;  // the first prefix that has a package wins
  for (const auto& prefix : component_prefixes()) {
    const fs::path dir = fs::path(prefix) / kResource;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& f : fs::directory_iterator(dir, ec)) {
      const std::string pkg = f.path().filename().string();
      if ((!package.empty() && pkg != package) || !packages_seen.insert(pkg).second) continue;
      std::ifstream in(f.path());
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        if (line.empty()) continue;
        const auto semi = line.find(';');
        if (semi == std::string::npos || semi == 0 || semi + 1 == line.size()) {
          std::cerr << "component index " << f.path().string() << ":" << n
                    << ": expected 'pkg::Class;lib/libX.so', got '" << line << "'\n";
          continue;
        }
        fs::path lib = line.substr(semi + 1);
        if (lib.is_relative()) lib = fs::path(prefix) / lib;
        out.push_back({pkg, line.substr(0, semi), lib.string()});
      }
    }
  }
  return out;
}

std::optional<ComponentEntry> find_component(const std::string& package, const std::string& class_name) {
  for (auto& e : list_components(package))
    if (e.class_name == class_name) return e;
  return std::nullopt;
}

}  // namespace afford::composition
