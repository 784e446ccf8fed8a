// The authors' per-segment learner input (their format_svm_seg.pl and createSegmentsFiles.pl
// write it, svmstruct_mrf_act.py reads it), both ways, so a model can be trained on files the
// original tools wrote and our features can be fed to the original learner (svm_python_learn).
// This header owns the format.
//
// Written layout under `dir`:
//   data/<id>_<seg>.txt        segment file, seg 1-based, N1 objects: header "N1 E1 E2 12 10 seg"
//                              with E1 = N1(N1-1), E2 = N1; then
//                                N1 lines "aff objId 1:b ... 180:b",
//                                1 line   "act 1 1:b ... 630:b",
//                                E1 lines "aff_i aff_j i j 1:b ... 200:b" (both directions),
//                                E2 lines "aff act objId 1:b ... 400:b"
//   data/<id>_<s1>_<s2>.txt    temporal file: header "N1 1 s1 s2", then
//                                N1 lines "aff(s1) aff(s2) objId 1:b ... 40:b",
//                                1 line   "act(s1) act(s2) 1 1:b ... 160:b"
//   segments/<id>.txt          video file: "S T", S segment paths (ascending seg), T temporal paths
//                              (ascending s1, s2)
//   all.txt                    list: one video-file path per line
// Every bit index is written with its 0/1 value (dense), as format_svm_seg.pl does. Object lines
// come in any order in the original files (a Perl hash), so objects are matched by objId.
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
