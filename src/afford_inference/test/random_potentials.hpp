// Test helper: Potentials with random scores on the graph of a video with n objects and S
// segments (every node and edge kind), small enough to enumerate when n and S are small.
#pragma once

#include <random>
#include <vector>

#include "afford_mrf/potentials.hpp"

namespace afford::inference::testing {

// unary and pairwise entries ~ N(0, unary_sd^2) and N(0, pairwise_sd^2)
mrf::Potentials random_potentials(std::mt19937& rng, int num_objects, int num_segments,
                                  const mrf::ModelOptions& options, double unary_sd,
                                  double pairwise_sd);

// Brute-force MAP over every labeling: the best score and one labeling reaching it.
double brute_force_map(const mrf::Potentials&, std::vector<int>* best = nullptr);

// MAP by dynamic programming over every joint state of every segment (edges may only join a
// segment to itself or to the next one): exact like brute_force_map, but linear in the number
// of segments, so long chains with few nodes per segment can be checked.
double chain_dp_map(const mrf::Potentials&);

}  // namespace afford::inference::testing
