// Labeling accuracy, counted in one place: predicted labels against the truth, node by node.
// Accuracy = correct / labelled nodes (segments for sub-activities, object-segments for
// affordances); a true label of -1 (unlabelled) is skipped, and a node without a prediction
// (-1, or an object missing from the predicted affordances) counts as wrong: the paper's micro
// precision/recall when every node is predicted. stream_report.hpp and
// afford_streaming/stream_accuracy.hpp both count through add().
#pragma once

#include <cstddef>
#include <vector>

namespace afford::assist {

struct Accuracy {
  long correct = 0, total = 0;
  double value() const { return total ? static_cast<double>(correct) / total : 0.0; }
  Accuracy& operator+=(const Accuracy& o) { correct += o.correct; total += o.total; return *this; }
};

struct LabelAccuracy {
  Accuracy sub_activity, affordance;

  // One segment: its true labels, and the predicted ones (-1 / empty when none was published).
  void add(int true_sub_activity, const std::vector<int>& true_affordances, int predicted_sub_activity,
           const std::vector<int>& predicted_affordances) {
    if (true_sub_activity >= 0) {
      ++sub_activity.total;
      sub_activity.correct += predicted_sub_activity == true_sub_activity;
    }
    for (std::size_t o = 0; o < true_affordances.size(); ++o) {
      if (true_affordances[o] < 0) continue;
      ++affordance.total;
      affordance.correct += o < predicted_affordances.size() && predicted_affordances[o] == true_affordances[o];
    }
  }
};

}  // namespace afford::assist
