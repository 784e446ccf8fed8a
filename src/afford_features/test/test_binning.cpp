// getBinStumps (binning.hpp states the algorithm) on hand-made columns.
#include <gtest/gtest.h>

#include <random>

#include "afford_features/binning.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

using namespace afford;
using namespace afford::features;

TEST(BinStumps, EvenColumn) {
  std::vector<double> v;
  for (int i = 22; i >= 1; --i) v.push_back(i);  // unsorted input
  // N = 22, b = 2: s_i = v[2i].
  EXPECT_EQ(bin_stumps(v), (Stumps{2, 4, 6, 8, 10, 12, 14, 16, 18, 20}));
  std::vector<double> h;
  for (int i = 1; i <= 100; ++i) h.push_back(i);
  EXPECT_EQ(bin_stumps(h), (Stumps{9, 18, 27, 36, 45, 54, 63, 72, 81, 90}));
}

TEST(BinStumps, TiesJumpToTheNextValueAndRecomputeTheStep) {
  // Twelve zeros then 1..10 (N = 22): s1 = v[2] = 0; the first value > 0 is at 13 > pos + b = 4,
  // so pos = 13, s2 = 1 and b = floor((22 - 13) / 9) = 1; then one value per stump.
  std::vector<double> v(12, 0.0);
  for (int i = 1; i <= 10; ++i) v.push_back(i);
  EXPECT_EQ(bin_stumps(v), (Stumps{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

TEST(BinStumps, ConstantColumnFillsAndCodesAllOnes) {
  const Stumps s = bin_stumps(std::vector<double>(30, 5.0));
  EXPECT_EQ(s, (Stumps{5, 5, 5, 5, 5, 5, 5, 5, 5, 5}));
  dataset::SparseBits bits;
  encode({5.0}, {s}, bits);
  EXPECT_EQ(bits.size(), 10u);
  bits.clear();
  encode({5.5}, {s}, bits);
  EXPECT_TRUE(bits.empty());
}

TEST(BinStumps, FewerThanElevenValues) {
  // N = 3: b = 0, pos = max(0, 1) = 1: s1 = min = 1; the next value 2 is at j = 2 > pos + b, so
  // s2 = 2 and b = floor((3 - 2) / 9) = 0: the rest stays 2.
  EXPECT_EQ(bin_stumps({3, 1, 2}), (Stumps{1, 2, 2, 2, 2, 2, 2, 2, 2, 2}));
  EXPECT_EQ(bin_stumps({7}), (Stumps{7, 7, 7, 7, 7, 7, 7, 7, 7, 7}));
  EXPECT_EQ(bin_stumps({}), Stumps{});
}

TEST(Encode, CumulativeThermometerWithLessOrEqual) {
  const Stumps s = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  dataset::SparseBits bits;
  encode({3.0, 0.0, 10.5}, {s, s, s}, bits);
  // Column 0 (x = 3): x <= s_i for i >= 3 -> bits 2..9; column 1 (x = 0): all -> 10..19; column 2: none.
  dataset::SparseBits expect;
  for (int i = 2; i < 10; ++i) expect.push_back(i);
  for (int i = 10; i < 20; ++i) expect.push_back(i);
  EXPECT_EQ(bits, expect);
}

TEST(BinStumpsFiles, RoundTripAndBadFiles) {
  BinStumps b;
  const Stumps s = {0.1, 0.2, 1.0 / 3, 4, 5, 6, 7, 8, 9, 1e-39};
  b.object.assign(18, s); b.skeleton.assign(63, s); b.object_object.assign(20, s);
  b.object_skeleton.assign(40, s); b.temporal_object.assign(4, s); b.temporal_skeleton.assign(16, s);
  const auto dir = std::filesystem::temp_directory_path() / ("afford_stumps_" + std::to_string(std::random_device{}()));
  write_bin_stumps(b, dir);
  const BinStumps r = read_bin_stumps(dir);
  EXPECT_EQ(r.skeleton, b.skeleton);
  EXPECT_EQ(r.temporal_object, b.temporal_object);
  raw::write_text_file(dir / "binStumpsObj.txt", "1\t2\t3\n");
  EXPECT_THROW(read_bin_stumps(dir), raw::ParseError);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(read_bin_stumps(dir), raw::ParseError);
}
