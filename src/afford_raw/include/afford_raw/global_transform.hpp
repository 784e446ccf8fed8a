// `<id>_globalTransform.txt` (the text form the authors' feature_generation_pcl tree reads; their
// ROS tree reads the same matrix from `<id>_globalTransform.bag`): 4 lines of 4 comma-separated numbers, a
// row-major 4x4 homogeneous matrix taking camera coordinates (X right, Y forward, Z up, mm) to
// world coordinates (the table frame: z up).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace afford::raw {

Eigen::Matrix4d read_global_transform(const std::filesystem::path& file);
Eigen::Matrix4d parse_global_transform(std::string_view text, const std::filesystem::path& name);
void write_global_transform(const Eigen::Matrix4d& t, const std::filesystem::path& file);

std::filesystem::path global_transform_path(const std::filesystem::path& dir, const std::string& id);

// The transform of every video of a recordings tree (find_recordings) that has one, by video id:
// the calibration a stream stage reads once at configure. Throws std::invalid_argument when
// `tree` does not exist, a ParseError for a damaged file.
std::map<std::string, Eigen::Matrix4d> read_global_transforms(const std::filesystem::path& tree);

}  // namespace afford::raw
