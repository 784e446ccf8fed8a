// The label maps: the order of the released label files (labels/classmap.txt, affmap.txt) and of
// CAD120.mat's Yhigh.keySet, and the name lookups.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <matio.h>

#include <afford_test_support/cad120.hpp>

#include "afford_dataset/labels.hpp"

namespace ad = afford::dataset;

TEST(Labels, LookupsInvertTheNameTables) {
  for (int i = 0; i < ad::kNumSubActivities; ++i)
    EXPECT_EQ(ad::sub_activity_index(ad::kSubActivityNames[i]), i);
  for (int i = 0; i < ad::kNumAffordances; ++i)
    EXPECT_EQ(ad::affordance_index(ad::kAffordanceNames[i]), i);
  for (int i = 0; i < ad::kNumActivities; ++i) {
    EXPECT_EQ(ad::activity_index(ad::kActivityNames[i]), i);
    EXPECT_EQ(ad::activity_index(ad::kActivityShortNames[i]), i);
  }
}

TEST(Labels, PaperNamesAndUnknownNames) {
  EXPECT_EQ(ad::sub_activity_index("scrubbing"), ad::sub_activity_index("cleaning"));
  EXPECT_EQ(ad::affordance_index("scrubbable"), ad::affordance_index("cleanable"));
  EXPECT_EQ(ad::affordance_index("scrubber"), ad::affordance_index("cleaner"));
  EXPECT_FALSE(ad::affordance_index(ad::kEatable).has_value());
  EXPECT_FALSE(ad::sub_activity_index("dancing").has_value());
  EXPECT_FALSE(ad::activity_index("").has_value());
}

// The authors' classmap.txt / affmap.txt number the classes; the tables must follow them.
TEST(Labels, SpecOrder) {
  EXPECT_EQ(ad::kSubActivityNames[0], "reaching");
  EXPECT_EQ(ad::kSubActivityNames[8], "null");
  EXPECT_EQ(ad::kAffordanceNames[4], "pourto");
  EXPECT_EQ(ad::kAffordanceNames[11], "cleaner");
}

template <class Names>
static void expect_file_order(const std::filesystem::path& file, const Names& names) {
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  std::string line;
  std::size_t i = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    ASSERT_LT(i, names.size()) << file;
    EXPECT_EQ(line, names[i]) << file << " line " << i + 1;
    ++i;
  }
  EXPECT_EQ(i, names.size()) << file;
}

TEST(Labels, ReleasedLabelFilesHaveThisOrder) {
  AFFORD_REQUIRE_CAD120(classmap, "labels/classmap.txt");
  AFFORD_REQUIRE_CAD120(affmap, "labels/affmap.txt");
  expect_file_order(classmap, ad::kSubActivityNames);
  expect_file_order(affmap, ad::kAffordanceNames);
}

// kActivityNames follows CAD120.mat's Yhigh.keySet (labels 1..10 index it), read here with
// libmatio directly, not through our reader.
TEST(Labels, ActivityOrderIsYhighKeySet) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  mat_t* m = Mat_Open(mat.string().c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(m, nullptr);
  matvar_t* yhigh = Mat_VarRead(m, "Yhigh");
  ASSERT_NE(yhigh, nullptr);
  matvar_t* keys = Mat_VarGetStructFieldByName(yhigh, "keySet", 0);
  ASSERT_NE(keys, nullptr);
  for (int i = 0; i < ad::kNumActivities; ++i) {
    matvar_t* c = Mat_VarGetCell(keys, i);
    ASSERT_NE(c, nullptr);
    const std::string name(static_cast<const char*>(c->data), c->nbytes);
    EXPECT_EQ(name, ad::kActivityShortNames[i]) << i;
  }
  Mat_VarFree(yhigh);
  Mat_Close(m);
}
