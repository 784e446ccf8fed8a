#include "afford_learning/model/training_options.hpp"

#include <stdexcept>

namespace afford::learning {

ActivityTraining parse_activity_training(const std::string& name) {
  for (auto t : {ActivityTraining::CvFold, ActivityTraining::CrossSubject,
                 ActivityTraining::CrossSubjectAndCvFold, ActivityTraining::TruthAndCvFold})
    if (name == to_string(t)) return t;
  throw std::invalid_argument("unknown activity training '" + name +
                              "' (known: cvfold, cross-subject, cross-subject+cvfold, truth+cvfold)");
}

void check_learner(const std::string& name) {
  std::string known;
  for (const char* l : kLearners) {
    if (name == l) return;
    known += std::string(known.empty() ? "" : ", ") + l;
  }
  throw std::invalid_argument("unknown learner '" + name + "' (known: " + known + ")");
}

std::string to_string(ActivityTraining t) {
  switch (t) {
    case ActivityTraining::CvFold: return "cvfold";
    case ActivityTraining::CrossSubject: return "cross-subject";
    case ActivityTraining::CrossSubjectAndCvFold: return "cross-subject+cvfold";
    case ActivityTraining::TruthAndCvFold: return "truth+cvfold";
  }
  return "?";
}

}  // namespace afford::learning
