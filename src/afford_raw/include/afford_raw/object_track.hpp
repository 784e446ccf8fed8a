// The CAD-120 object annotation `<id>_obj<k>.txt` (as the authors' readData.cpp reads it): per frame exactly 12 fields,
// `frame, objId, x1, y1, x2, y2, t1..t6`: the bounding box from the upper-left to the lower-right
// pixel, and the SIFT tracker's 2-D transform relative to the previous frame, used raw in file
// order (our simulator writes the row-major 2x3 affine a11,a12,tx,a21,a22,ty).
#pragma once

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

namespace afford::raw {

struct ObjectFrame {
  int frame = 0;
  int object_id = 0;
  std::array<double, 4> box{};        // x1, y1, x2, y2 (pixels)
  std::array<double, 6> transform{};  // t1..t6
};

struct ObjectTrack {
  std::vector<ObjectFrame> frames;
  int index_of(int frame) const;  // -1 when absent
};

ObjectTrack read_object_track(const std::filesystem::path& file);
ObjectTrack parse_object_track(std::string_view text, const std::filesystem::path& name_for_errors);
void write_object_track(const ObjectTrack& track, const std::filesystem::path& file);
std::string format_object_track(const ObjectTrack& track);

// `<dir>/<id>_obj<k>.txt`, k 1-based.
std::filesystem::path object_track_path(const std::filesystem::path& dir, const std::string& id, int k);

// `<dir>/objects/<id>_obj<k>_truth.txt`: the simulator's noise-free box of the object's visible
// pixels per frame, in this format with t1 = visible pixels, t2 = pixels without the person,
// t3..t6 = 0, and box 0,0,0,0 when nothing is visible (afford_simulator/rendering.hpp). Only
// perception's evaluation reads it.
std::filesystem::path truth_track_path(const std::filesystem::path& dir, const std::string& id, int k);

}  // namespace afford::raw
