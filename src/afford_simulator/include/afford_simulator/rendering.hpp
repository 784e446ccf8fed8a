// Ray-cast RGB-D frames of a simulated scene (through the camera model of afford_raw/camera.hpp)
// and the noise-free truth of what each object shows in them.
//
// Scene: floor, back wall, the table top, the person as spheres along the skeleton's bones, and
// the objects with a shape and colour pattern per type (appearance below), tilted as the script
// tilts them (pouring, drinking), lit by one light from above-front so that faces differ.
//
// Truth (`ObjectTruth`): per object, the image box of its visible pixels, how many there are, and
// how many there would be without the person (so hand occlusion = 1 - visible / unoccluded). It is
// computed from the same rays as the frame, before depth noise. write_video() writes it, when it
// renders RGB-D, to objects/<id>_obj<k>_truth.txt in the <id>_obj<k>.txt format
// (afford_raw/object_track.hpp): frame, objId, x1, y1, x2, y2 (inclusive pixels; 0,0,0,0 when no
// pixel is visible), then t1 = visible pixels, t2 = pixels without the person, t3..t6 = 0. It is
// the reference of perception's evaluation only: no pipeline stage reads it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "afford_raw/object_track.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_simulator/simulator.hpp"

namespace afford::simulator {

inline constexpr double kTableTop = 750;  // mm, world z
inline constexpr double kTableMinX = -700, kTableMaxX = 700, kTableMinY = 1350, kTableMaxY = 1950;

// How an object type looks: a box or an upright cylinder (bowls: a cylinder with a dark inside),
// a base colour and a second colour drawn in a per-type pattern (stripes, bands, a window,
// buttons, checks). Instances vary a little in colour and pattern offset, fixed by the video id.
enum class ObjectShape { Box, Cylinder, Bowl };
enum class ObjectPattern { Plain, CerealBox, MilkBand, CupBand, BowlRim, Cross, PlateRing, Buttons,
                           BookCover, Microwave, Checks };
struct ObjectAppearance {
  ObjectShape shape = ObjectShape::Box;
  ObjectPattern pattern = ObjectPattern::Plain;
  std::array<std::uint8_t, 3> base{128, 128, 128}, accent{128, 128, 128};
};
// The appearance of one object of a video (type from activityLabel's object list, instance
// variation from the video id and the object index).
ObjectAppearance object_appearance(const std::string& type, const std::string& video_id, int object_index);

struct ObjectTruth {
  std::array<double, 4> box{0, 0, 0, 0};  // x1, y1, x2, y2 of the visible pixels (inclusive)
  int visible_pixels = 0;
  int unoccluded_pixels = 0;              // the pixels it would have without the person
  bool visible() const { return visible_pixels > 0; }
  double hand_occlusion() const {         // share hidden by the person (0 when out of view)
    return unoccluded_pixels > 0 ? 1.0 - double(visible_pixels) / unoccluded_pixels : 0.0;
  }
};

struct RenderedFrame {
  raw::RgbdFrame rgbd;
  std::vector<ObjectTruth> truth;  // one per object of the video
};

// Frame `frame_index` (0-based into video.scenes). Depth gets Gaussian noise of sigma
// depth_noise * d^2 (mm) from rng; colour and truth are noise-free.
RenderedFrame render_scene(const SimulatedVideo& video, int frame_index, double depth_noise,
                           std::mt19937_64& rng);


// One frame of objects/<id>_obj<k>_truth.txt (raw::truth_track_path; the format above).
raw::ObjectFrame truth_frame(const ObjectTruth& truth, int frame, int object_id);

}  // namespace afford::simulator
