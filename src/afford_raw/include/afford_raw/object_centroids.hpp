// The per-frame object centroids that the perception stage computes from the RGB-D frames and the
// features read (our own file: the original code recomputed them inside featgenSeg from
// objects/<id>_obj<k>.txt point indices). `objects/<id>_obj<k>_centroids.txt`, one line per frame:
//   frame,x,y,z,points
// with the centroid in world coordinates (mm) and the number of object points it came from. An
// object with at most 10 points keeps centroid (0,0,0) (the authors' frame.cpp computes a centroid
// only from more than 10 points) and counts as occluded. This header owns that fallback.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace afford::raw {

inline constexpr int kMinObjectPoints = 11;  // <= 10 points: fallback centroid, occluded

struct ObjectCentroid {
  int frame = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int points = 0;
  bool occluded() const { return points < kMinObjectPoints; }
};

using CentroidTrack = std::vector<ObjectCentroid>;

CentroidTrack read_centroids(const std::filesystem::path& file);
CentroidTrack parse_centroids(std::string_view text, const std::filesystem::path& name);
void write_centroids(const CentroidTrack& track, const std::filesystem::path& file);

// `<dir>/objects/<id>_obj<k>_centroids.txt`, k 1-based.
std::filesystem::path centroids_path(const std::filesystem::path& dir, const std::string& id, int k);

}  // namespace afford::raw
