// The renderer's part of write_video(): the RGB-D frames and the truth files (rendering.hpp).
#pragma once

#include <filesystem>

#include "afford_simulator/rendering.hpp"

namespace afford::simulator {

// Renders the first options.rgbd_max_frames frames (all for -1) of `video` into `dir` as
// options.rgbd says (nothing for kNone) and writes objects/<id>_obj<k>_truth.txt for them.
void write_rendered_frames(const SimulatedVideo& video, const VideoOptions& options,
                           const std::filesystem::path& dir);

}  // namespace afford::simulator
