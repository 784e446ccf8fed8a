// hand_frame.txt: what `afford featurize` writes reads back; a folder without it has no recorded
// frame; a damaged file is refused with the file and the problem.
#include <gtest/gtest.h>

#include "afford_dataset/error.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace ad = afford::dataset;

TEST(HandFrame, RoundTripsBothConventionsAndReadsBesideAFile) {
  afford::testing::TempDir tmp;
  EXPECT_EQ(ad::read_hand_frame(tmp.path), std::nullopt);
  ad::write_hand_frame(tmp.path, true);
  EXPECT_EQ(ad::read_hand_frame(tmp.path), std::optional<bool>(true));
  EXPECT_EQ(ad::read_hand_frame(tmp.path / "CAD120.mat"), std::optional<bool>(true));
  ad::write_hand_frame(tmp.path, false);
  EXPECT_EQ(ad::read_hand_frame(tmp.path), std::optional<bool>(false));
  EXPECT_EQ(ad::hand_frame_word(std::nullopt), "unknown");
  EXPECT_EQ(ad::hand_frame_word(true), "yes");
  EXPECT_EQ(ad::hand_frame_word(false), "no");
}

TEST(HandFrame, RefusesADamagedFileNamingIt) {
  afford::testing::TempDir tmp;
  for (const std::string text : {"", "afford-hand-frame 2\ncanonical_hand: yes\n", "afford-hand-frame 1\n",
                                 "afford-hand-frame 1\ncanonical_hand: maybe\n", "afford-hand-frame 1\nhands: yes\n"}) {
    tmp.write(ad::kHandFrameFile, text);
    try {
      ad::read_hand_frame(tmp.path);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const ad::Error& e) {
      EXPECT_EQ(e.file(), (tmp.path / ad::kHandFrameFile).string()) << e.what();
      EXPECT_FALSE(e.problem().empty());
    }
  }
}
