// Thermometer binning (the authors' getBinStumps.m with 10 bins; binfeats.m applies it). Per raw
// column, over the rows it is fitted on (1-based as in MATLAB):
//   sort the N values v; b = floor(N/11); pos = b; s1 = v[pos]
//   for i = 2..10: j = first index with v[j] > s(i-1); none: the rest = s(i-1), stop;
//     j <= pos + b: pos += b, s_i = v[pos];  else: pos = j, s_i = v[j], b = floor((N-pos)/(11-i)),
//     and b = 0: the rest = s_i, stop.
// For N < 11 MATLAB would index v[0] and fail; we take pos = max(b, 1), so s1 is the minimum.
// Bit (f-1)*10 + i is 1 when x_f <= s_i (a cumulative code).
// The original fitted the stumps on every row of the dataset, test folds included (leakage); we
// fit on the training folds by default (pipeline.hpp) and keep the original as an option.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_features/raw_features.hpp"

namespace afford::features {

inline constexpr int kBins = 10;
using Stumps = std::array<double, kBins>;

Stumps bin_stumps(std::vector<double> column);

// Appends the bits of `raw` (bit offsets from 0) to `bits`: column f gives bits f*10 + i.
void encode(const std::vector<double>& raw, const std::vector<Stumps>& stumps, dataset::SparseBits& bits);

struct BinStumps {
  std::vector<Stumps> object, skeleton, object_object, object_skeleton, temporal_object, temporal_skeleton;
};

// Fits every column of every block on the rows of `training` (all objects, pairs, segments).
BinStumps fit_bin_stumps(const std::vector<const VideoRaw*>& training);

// binStumps{Obj,Skel,ObjObj,SkelObj,TemporalObj,TemporalSkel}.txt: one line per raw feature,
// 10 tab-separated values (full precision, so a model reloads exactly what it was trained with).
void write_bin_stumps(const BinStumps& s, const std::filesystem::path& dir);
// Also reads the originals' 5-significant-digit files. Throws raw::ParseError on a bad file.
BinStumps read_bin_stumps(const std::filesystem::path& dir);

}  // namespace afford::features
