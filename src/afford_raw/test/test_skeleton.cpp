#include <gtest/gtest.h>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/skeleton.hpp"
#include "afford_raw/text_fields.hpp"
#include "afford_test_support/temp_dir.hpp"

using afford::testing::TempDir;

using namespace afford::raw;

namespace {
Skeleton two_frames() {
  Skeleton s;
  for (int f = 1; f <= 2; ++f) {
    SkeletonFrame fr;
    fr.frame = f;
    for (int j = 0; j < kNumJoints; ++j) {
      auto& js = fr.joints[j];
      js.position = {10.5 * j + f, -3.25 * j, 2000.125 + j};
      js.position_confidence = 1;
      if (j < kNumOrientedJoints) {
        for (int e = 0; e < 9; ++e) js.orientation(e / 3, e % 3) = 0.1 * e - 0.3 + 0.01 * j;
        js.orientation_confidence = 0.5;
      }
    }
    s.frames.push_back(fr);
  }
  return s;
}

void expect_error(const std::string& text, const std::string& needle, int line) {
  try {
    parse_skeleton(text, "0123456789.txt");
    FAIL() << "no error for: " << text.substr(0, 60);
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0123456789.txt"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
  }
}
}  // namespace

TEST(Skeleton, RoundTripIsExact) {
  TempDir d;
  const Skeleton s = two_frames();
  write_skeleton(s, d.path / "0123456789.txt");
  const Skeleton r = read_skeleton(d.path / "0123456789.txt");
  ASSERT_EQ(r.frames.size(), 2u);
  for (int f = 0; f < 2; ++f)
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_EQ(r.frames[f].joints[j].position, s.frames[f].joints[j].position);
      EXPECT_EQ(r.frames[f].joints[j].orientation, s.frames[f].joints[j].orientation);
      EXPECT_EQ(r.frames[f].joints[j].position_confidence, s.frames[f].joints[j].position_confidence);
    }
  EXPECT_EQ(r.index_of(2), 1);
  EXPECT_EQ(r.index_of(7), -1);
}

TEST(Skeleton, LineHas171ValuesAndEndsWithEnd) {
  const std::string text = format_skeleton(two_frames());
  const auto first = text.substr(0, text.find('\n'));
  EXPECT_EQ(split_fields(first).size(), 171u);  // frame + 170 values = the 171 numbers of skeleton.hpp
  EXPECT_EQ(text.substr(text.size() - 4), "END\n");
}

TEST(Skeleton, FieldOrderFollowsSpec) {
  // Joint 0's x is value 11 (after 9 orientation values and the confidence); L_HAND (first
  // position-only joint) starts at value 155.
  std::string line = "1";
  for (int i = 1; i <= kSkeletonValuesPerLine; ++i) line += "," + std::to_string(i);
  const Skeleton s = parse_skeleton(line + "\nEND\n", "x.txt");
  EXPECT_EQ(s.frames[0].joints[kHead].orientation(0, 1), 2);
  EXPECT_EQ(s.frames[0].joints[kHead].position.x(), 11);
  EXPECT_EQ(s.frames[0].joints[kNeck].orientation(0, 0), 15);
  EXPECT_EQ(s.frames[0].joints[kLeftHand].position.x(), 155);
  EXPECT_EQ(s.frames[0].joints[kRightFoot].position_confidence, 170);
}

TEST(Skeleton, MalformedFilesNameLineAndField) {
  const std::string good = format_skeleton(two_frames());
  expect_error(good.substr(0, good.size() - 4), "no END", 2);               // truncated: no END
  const auto l1 = good.substr(0, good.find('\n'));
  expect_error(l1.substr(0, l1.size() / 2) + "\nEND\n", "fields", 1);       // truncated line
  std::string bad = l1;
  bad.replace(bad.find(',') + 1, 1, "x");                                   // HEAD orientation[0]
  expect_error(bad + "\nEND\n", "HEAD orientation[0]", 1);
  expect_error(l1 + "\n" + l1 + "\nEND\n", "increase", 2);                  // repeated frame
  expect_error(good + "1,2,3\n", "after the END", 4);
  EXPECT_THROW(read_skeleton("/nonexistent/0000000000.txt"), ParseError);
}
