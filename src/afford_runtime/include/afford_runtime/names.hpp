// ROS 2 name rules (rcl): validation, expansion of relative and private (`~`) names, and
// remapping rules given as `--ros-args -r from:=to` or `node:from:=to`.
#pragma once

#include <string>
#include <vector>

namespace afford::runtime {

// A remap rule as given on the command line. `node` is empty when the rule applies to every
// node of the process; `from` == "__node" / "__ns" rename the node or its namespace.
struct RemapRule {
  std::string node;
  std::string from;
  std::string to;
};

// Parses "from:=to" or "node:from:=to"; throws std::invalid_argument naming the rule when malformed.
RemapRule parse_remap_rule(const std::string& rule);

// Throws std::invalid_argument with the reason when `name` is not a valid node base name.
void validate_node_name(const std::string& name);
// Returns "/" or "/a/b" for a namespace given as "", "a/b", "/a/b/"; throws when invalid.
std::string normalize_namespace(const std::string& ns);
// The fully qualified node name: "/ns/name" (or "/name").
std::string fully_qualified_node_name(const std::string& ns, const std::string& name);

// Expands a topic or service name to its fully qualified form: "~" and "~/x" are relative to
// the node, "x/y" to its namespace, "/x" is absolute. Throws std::invalid_argument when invalid.
std::string expand_name(const std::string& name, const std::string& node_ns,
                        const std::string& node_name);

// Applies the first matching rule (node-specific rules are considered before global ones, as
// rcl does) to an already expanded name. `from` and `to` of each rule are expanded first.
std::string apply_remaps(const std::string& expanded, const std::vector<RemapRule>& rules,
                         const std::string& node_ns, const std::string& node_name);

// ROS 2 topic name on DDS: "/a/b" -> "rt/a/b" (prefix "rq"/"rr" for services).
std::string dds_topic_name(const std::string& prefix, const std::string& fq_name);

}  // namespace afford::runtime
