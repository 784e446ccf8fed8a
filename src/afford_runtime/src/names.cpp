#include "afford_runtime/names.hpp"

#include <cctype>
#include <stdexcept>

namespace afford::runtime {
namespace {

bool valid_token(const std::string& t) {
  if (t.empty() || std::isdigit(static_cast<unsigned char>(t[0]))) return false;
  for (char c : t) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// Checks every '/'-separated token of a fully qualified name ("/a/b").
void validate_fq(const std::string& fq, const std::string& what) {
  if (fq.empty() || fq[0] != '/') throw std::invalid_argument(what + " '" + fq + "' is not absolute");
  if (fq == "/") return;
  if (fq.back() == '/') throw std::invalid_argument(what + " '" + fq + "' ends with '/'");
  size_t start = 1;
  while (start <= fq.size()) {
    size_t end = fq.find('/', start);
    if (end == std::string::npos) end = fq.size();
    if (!valid_token(fq.substr(start, end - start))) {
      throw std::invalid_argument(what + " '" + fq + "' has an invalid token '" +
                                  fq.substr(start, end - start) +
                                  "' (letters, digits, '_'; not starting with a digit)");
    }
    start = end + 1;
  }
}

}  // namespace

RemapRule parse_remap_rule(const std::string& rule) {
  const auto sep = rule.find(":=");
  if (sep == std::string::npos || sep == 0 || sep + 2 >= rule.size()) {
    throw std::invalid_argument("remap rule '" + rule + "' is not of the form from:=to");
  }
  RemapRule r;
  std::string lhs = rule.substr(0, sep);
  r.to = rule.substr(sep + 2);
  // "node:from" — a colon before ":=" that is not part of a "~" or "/" name.
  const auto colon = lhs.find(':');
  if (colon != std::string::npos) {
    r.node = lhs.substr(0, colon);
    lhs = lhs.substr(colon + 1);
    if (r.node.empty() || lhs.empty()) {
      throw std::invalid_argument("remap rule '" + rule + "' has an empty node or name");
    }
  }
  r.from = lhs;
  return r;
}

void validate_node_name(const std::string& name) {
  if (!valid_token(name)) {
    throw std::invalid_argument("node name '" + name +
                                "' is invalid (letters, digits, '_'; not starting with a digit)");
  }
}

std::string normalize_namespace(const std::string& ns) {
  std::string out = ns;
  if (out.empty() || out[0] != '/') out = "/" + out;
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  validate_fq(out, "namespace");
  return out;
}

std::string fully_qualified_node_name(const std::string& ns, const std::string& name) {
  return ns == "/" ? "/" + name : ns + "/" + name;
}

std::string expand_name(const std::string& name, const std::string& node_ns,
                        const std::string& node_name) {
  if (name.empty()) throw std::invalid_argument("empty topic or service name");
  std::string fq;
  if (name[0] == '~') {
    if (name.size() > 1 && name[1] != '/') {
      throw std::invalid_argument("name '" + name + "': '~' must be followed by '/'");
    }
    fq = fully_qualified_node_name(node_ns, node_name) + name.substr(1);
  } else if (name[0] == '/') {
    fq = name;
  } else {
    fq = (node_ns == "/" ? "/" : node_ns + "/") + name;
  }
  validate_fq(fq, "name");
  return fq;
}

std::string apply_remaps(const std::string& expanded, const std::vector<RemapRule>& rules,
                         const std::string& node_ns, const std::string& node_name) {
  for (int pass = 0; pass < 2; ++pass) {  // node-specific rules first, then global ones
    for (const auto& r : rules) {
      const bool specific = !r.node.empty();
      if ((pass == 0) != specific) continue;
      if (specific && r.node != node_name) continue;
      if (r.from == "__node" || r.from == "__ns") continue;
      if (expand_name(r.from, node_ns, node_name) == expanded) {
        return expand_name(r.to, node_ns, node_name);
      }
    }
  }
  return expanded;
}

std::string dds_topic_name(const std::string& prefix, const std::string& fq_name) {
  return prefix + fq_name;  // fq_name starts with '/': "rt" + "/a/b"
}

}  // namespace afford::runtime
