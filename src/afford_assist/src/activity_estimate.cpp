#include "afford_assist/activity_estimate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"

namespace afford::assist {

ActivityScores estimate_activity(const learning::ActivityClassifier& classifier,
                                 const mrf::Labeling& labels, const std::vector<double>& occlusion) {
  if (!occlusion.empty() && static_cast<int>(occlusion.size()) != learning::kOcclusionChunks)
    throw std::invalid_argument("occlusion features: " + std::to_string(occlusion.size()) +
                                " values, expected " + std::to_string(learning::kOcclusionChunks));
  for (double v : occlusion)
    if (!std::isfinite(v)) throw std::invalid_argument("occlusion features: a value is not finite");
  ActivityScores out;
  if (labels.sub_activity.empty()) return out;
  const auto x = learning::activity_features(labels.sub_activity, labels.affordance, occlusion,
                                             classifier.features);
  if (static_cast<int>(x.size()) != classifier.svm.num_features())
    throw std::invalid_argument("activity features: " + std::to_string(x.size()) +
                                " values, the classifier reads " +
                                std::to_string(classifier.svm.num_features()));
  out.scores = classifier.svm.scores(x);
  out.activity = classifier.svm.predict(x);
  return out;
}

learning::ActivityClassifier load_activity_classifier(const std::filesystem::path& model) {
  // A model folder (checked against its manifest) or a plain model file: model_folder.hpp.
  auto m = learning::load_model_folder(model).model;
  if (!m.activity)
    throw learning::ModelError(model.string(), "the model has no high-level activity classifier "
                                               "(train it with held-out videos)");
  return std::move(*m.activity);
}

}  // namespace afford::assist
