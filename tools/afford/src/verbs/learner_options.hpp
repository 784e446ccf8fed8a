// The SSVM learner's options, for every verb that trains (train, evaluate, bench evaluate): one
// place for their names, checks and help.
#pragma once

#include <CLI/CLI.hpp>

#include <iterator>
#include <string>
#include <vector>

#include "afford_learning/model/training_options.hpp"

namespace afford::cli {

inline void add_learner_options(CLI::App* cmd, learning::SsvmOptions& o) {
  cmd->add_option("--learner", o.learner,
                  "SSVM learner: cutting-plane (1-slack, as the authors' SVMstruct) or bcfw\n"
                  "(block-coordinate Frank-Wolfe on the n-slack dual: the same objective, stopped at\n"
                  "the duality gap the cutting plane guarantees, C * epsilon)")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(learning::kLearners), std::end(learning::kLearners))))
      ->capture_default_str();
  cmd->add_option("--bcfw-batch", o.bcfw_batch,
                  "bcfw: oracle calls made at the same w, in parallel (1 = the paper's algorithm)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--bcfw-max-passes", o.bcfw_max_passes, "bcfw: cap on passes over the training videos")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

}  // namespace afford::cli
