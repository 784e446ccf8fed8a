#include "afford_learning/training_options.hpp"

#include <stdexcept>

namespace afford::learning {

ActivityTraining parse_activity_training(const std::string& name) {
  for (auto t : {ActivityTraining::cvfold, ActivityTraining::cross_subject,
                 ActivityTraining::cross_subject_and_cvfold})
    if (name == to_string(t)) return t;
  throw std::invalid_argument("unknown activity training '" + name +
                              "' (known: cvfold, cross-subject, cross-subject+cvfold)");
}

std::string to_string(ActivityTraining t) {
  switch (t) {
    case ActivityTraining::cvfold: return "cvfold";
    case ActivityTraining::cross_subject: return "cross-subject";
    case ActivityTraining::cross_subject_and_cvfold: return "cross-subject+cvfold";
  }
  return "?";
}

}  // namespace afford::learning
