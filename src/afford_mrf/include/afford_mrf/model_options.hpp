// The switches of the paper's ablations (Table 3): which node and edge kinds the MRF has. An
// edge kind exists only when both its end node kinds exist (e.g. object_only has no
// object-sub-activity edges and no sub-activity temporal edges whatever the edge flags say).
#pragma once

#include <string>

namespace afford::mrf {

struct ModelOptions {
  bool object_nodes = true, sub_activity_nodes = true;
  bool object_object_edges = true, object_sub_activity_edges = true, temporal_edges = true;

  static ModelOptions full();               // everything
  static ModelOptions nodes_only();         // no edges ("SVM multiclass" of the paper)
  static ModelOptions object_only();        // no sub-activity nodes
  static ModelOptions sub_activity_only();  // no object nodes
  static ModelOptions no_temporal();        // no temporal edges
  static ModelOptions no_object_object();   // no object-object edges

  // The effective flags (edge kinds whose end nodes are off are off).
  bool has_object_object() const { return object_nodes && object_object_edges; }
  bool has_object_sub_activity() const {
    return object_nodes && sub_activity_nodes && object_sub_activity_edges;
  }
  bool has_temporal_object() const { return object_nodes && temporal_edges; }
  bool has_temporal_sub_activity() const { return sub_activity_nodes && temporal_edges; }

  // "full", "nodes_only", ... for the named variants; otherwise a list such as
  // "objects+sub_activities+temporal".
  std::string name() const;
  // Inverse of name() for the named variants; std::invalid_argument listing them otherwise.
  static ModelOptions from_name(const std::string&);

  bool operator==(const ModelOptions& o) const {
    return has_object_object() == o.has_object_object() && object_nodes == o.object_nodes &&
           sub_activity_nodes == o.sub_activity_nodes &&
           has_object_sub_activity() == o.has_object_sub_activity() &&
           has_temporal_object() == o.has_temporal_object() &&
           has_temporal_sub_activity() == o.has_temporal_sub_activity();
  }
  bool operator!=(const ModelOptions& o) const { return !(*this == o); }
};

}  // namespace afford::mrf
