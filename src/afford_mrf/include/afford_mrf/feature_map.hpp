// The joint feature map Psi(x, y) of the paper's Section "Model" (the energy is w·Psi), laid out
// as the authors' svmstruct_mrf_act.py lays it out: the only place (with loss.hpp) that knows the
// block layout. Psi = X·y: each block is the feature vector times the label indicator(s) of its
// node or edge, no bias. Blocks in the authors' order, each present only when the ModelOptions have it (an
// ablated model has a shorter w with the remaining blocks in the same order):
//   object node            k*180 + f                       (K1 = 12)
//   sub-activity node      a*630 + f                       (K2 = 10)
//   object-object          (l*12 + k)*200 + f, l = label of i, k = label of j, for both (i,j)
//                          and (j,i): the two directions share the weights
//   object-sub-activity    (l*10 + a)*400 + f
//   temporal object        (l_prev*12 + l_next)*40 + f, matched by object slot
//   temporal sub-activity  (a_prev*10 + a_next)*160 + f
// Sizes come from dataset::FeatureLayout: 107,020 for the released layout, full model.
#pragma once

#include <vector>

#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/model_options.hpp"
#include "afford_mrf/sparse_vector.hpp"

namespace afford::mrf {

// Offsets of the blocks inside Psi; -1 for a block the model does not have.
struct BlockOffsets {
  int object_node = -1, sub_activity_node = -1, object_object = -1, object_sub_activity = -1,
      temporal_object = -1, temporal_sub_activity = -1;
  int dimension = 0;
};

class FeatureMap {
 public:
  FeatureMap(const dataset::FeatureLayout&, const ModelOptions&);
  int dimension() const { return offsets_.dimension; }
  // Nodes labelled -1 contribute nothing (nor do their edges).
  SparseVector psi(const dataset::Video&, const Labeling&) const;
  SparseVector psi(const dataset::Video&, const FractionalLabeling&) const;
  const ModelOptions& options() const { return options_; }
  const dataset::FeatureLayout& layout() const { return layout_; }
  const BlockOffsets& offsets() const { return offsets_; }

 private:
  dataset::FeatureLayout layout_;
  ModelOptions options_;
  BlockOffsets offsets_;
};

}  // namespace afford::mrf
