// Ray-cast RGB-D frames of a simulated scene through the camera model of afford_raw/camera.hpp: floor, back
// wall, the table top, the objects as boxes and the person as spheres along the skeleton's bones.
#pragma once

#include <random>

#include "afford_raw/rgbd.hpp"
#include "afford_simulator/simulator.hpp"

namespace afford::simulator {

inline constexpr double kTableTop = 750;  // mm, world z
inline constexpr double kTableMinX = -700, kTableMaxX = 700, kTableMinY = 1350, kTableMaxY = 1950;

raw::RgbdFrame render_frame(const SimulatedVideo& video, int frame_index, double depth_noise,
                            std::mt19937_64& rng);

}  // namespace afford::simulator
