// The authors' per-segment learner input (SPEC §4, format_svm_seg.pl / createSegmentsFiles.pl),
// both ways, so a model can be trained on files the original tools wrote and our features can be
// fed to the original learner (svm_python_learn).
//
// Written layout under `dir`:
//   data/<id>_<seg>.txt        segment file, header "N1 E1 E2 12 10 seg" (seg 1-based)
//   data/<id>_<s1>_<s2>.txt    temporal file, header "N1 1 s1 s2"
//   segments/<id>.txt          video file: "S T", S segment paths, T temporal paths
//   all.txt                    list: one video-file path per line
// Paths inside video files and lists are absolute (as the original tools wrote them); the reader
// also accepts paths relative to the file that names them. Labels are 1-based in the files, -1 for
// unlabelled. Subject, high-level activity and occlusion are not part of the format: a video read
// back has subject 0, activity kUnlabeled and no occlusion.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"

namespace afford::dataset {

void write_text_format(const Dataset& dataset, const std::filesystem::path& dir);

// A list file (one video-file path per line), a single video file, or a folder written by
// write_text_format (reads its all.txt). The layout is the released one, or the paper's 1030-bit
// sub-activity block when the first segment file's sub-activity line ends at index 1030.
// Throws Error naming the file, the video and the problem.
Dataset read_text_format(const std::filesystem::path& dir_or_list);

// One video from its video file (segments/<id>.txt); `layout` gives the block sizes to expect.
Video read_text_video(const std::filesystem::path& video_file, const FeatureLayout& layout = {});

// Writes a list of video files (e.g. a fold's train ids), one absolute path per line.
void write_text_list(const std::vector<std::filesystem::path>& video_files,
                     const std::filesystem::path& list_file);

}  // namespace afford::dataset
