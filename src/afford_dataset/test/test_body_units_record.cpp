// body_units.txt: what `afford featurize` writes reads back; a folder without it has no record; a
// damaged file is refused with the file and the problem.
#include <gtest/gtest.h>

#include "afford_dataset/body_units.hpp"
#include "afford_dataset/error.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace ad = afford::dataset;

TEST(BodyUnitsRecord, RoundTripsBothUnitsBesideTheHandFrame) {
  afford::testing::TempDir tmp;
  EXPECT_EQ(ad::read_body_units(tmp.path), std::nullopt);
  ad::write_hand_frame(tmp.path, false);
  ad::write_body_units(tmp.path, true);
  EXPECT_EQ(ad::read_body_units(tmp.path), std::optional<bool>(true));
  EXPECT_EQ(ad::read_body_units(tmp.path / "CAD120.mat"), std::optional<bool>(true));
  EXPECT_EQ(ad::read_hand_frame(tmp.path), std::optional<bool>(false));  // two records, each its own
  ad::write_body_units(tmp.path, false);
  EXPECT_EQ(ad::read_body_units(tmp.path), std::optional<bool>(false));
  EXPECT_NE(ad::body_units_meaning(true), ad::body_units_meaning(false));
}

TEST(BodyUnitsRecord, RefusesADamagedFileNamingIt) {
  afford::testing::TempDir tmp;
  for (const std::string text : {"", "afford-body-units 2\ncanonical_body: yes\n", "afford-body-units 1\n",
                                 "afford-hand-frame 1\ncanonical_hand: yes\n",
                                 "afford-body-units 1\ncanonical_body: maybe\n"}) {
    tmp.write(ad::kBodyUnitsFile, text);
    try {
      ad::read_body_units(tmp.path);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const ad::Error& e) {
      EXPECT_EQ(e.file(), (tmp.path / ad::kBodyUnitsFile).string()) << e.what();
      EXPECT_FALSE(e.problem().empty());
    }
  }
}
