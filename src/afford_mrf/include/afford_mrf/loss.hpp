// The loss Delta as the authors' svmstruct_mrf_act.py computes it, normalised per segment (the
// paper's loss, Section "Inference and Learning Algorithm", is the same sum unnormalised): per
// segment, sum over labelled objects and classes of |y - y^| / (12 N1) plus sum over classes of
// |y - y^| / 10 for the sub-activity, so a wrong object costs 2/(12 N1) and a wrong sub-activity
// 0.2. N1 = the video's object count. Unlabelled (-1) TRUE labels are skipped; a predicted -1
// ("no prediction") is the all-zero indicator (costs half a wrong label). Node-decomposable,
// hence add_loss_augmentation.
#pragma once

#include "afford_dataset/video.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::mrf {

double loss(const dataset::Video&, const Labeling& truth, const Labeling& predicted);
// Same formula on relaxed node values (|y - y^| per class, no sum-to-one assumed).
double loss(const dataset::Video&, const Labeling& truth, const FractionalLabeling& predicted);

// The per-class weight of |y - y^| for an object node (1/(12 N1)) and a sub-activity node (1/10).
double object_loss_weight(const dataset::Video&);
double sub_activity_loss_weight();

}  // namespace afford::mrf
