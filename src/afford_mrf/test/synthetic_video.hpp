// Test helper: random CAD-120-shaped videos (released layout, sparse random bits, random labels)
// for tests that must not wait for the real data.
#pragma once

#include <random>

#include "afford_dataset/video.hpp"

namespace afford::mrf::testing {

// density: probability of each bit being 1.
dataset::Video synthetic_video(std::mt19937& rng, int num_objects, int num_segments,
                               const dataset::FeatureLayout& layout = {}, double density = 0.2);

}  // namespace afford::mrf::testing
