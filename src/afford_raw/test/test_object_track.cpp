#include <gtest/gtest.h>

#include "afford_raw/global_transform.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_test_support/temp_dir.hpp"

using afford::testing::TempDir;

using namespace afford::raw;

TEST(ObjectTrack, RoundTripIsExact) {
  TempDir d;
  ObjectTrack t;
  for (int f = 1; f <= 3; ++f)
    t.frames.push_back({f, 2, {100.0 + f, 200, 150.5, 260}, {1, 0, 0.25 * f, 0, 1, -3}});
  const auto file = object_track_path(d.path, "0123456789", 2);
  EXPECT_EQ(file.filename(), "0123456789_obj2.txt");
  write_object_track(t, file);
  const ObjectTrack r = read_object_track(file);
  ASSERT_EQ(r.frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.frames[i].frame, t.frames[i].frame);
    EXPECT_EQ(r.frames[i].object_id, 2);
    EXPECT_EQ(r.frames[i].box, t.frames[i].box);
    EXPECT_EQ(r.frames[i].transform, t.frames[i].transform);
  }
}

TEST(ObjectTrack, MalformedLinesAreRejected) {
  const char* cases[][2] = {
      {"1,1,1,2,3,4,5,6,7,8,9\n", "12 fields"},              // 11 fields
      {"1,1,1,2,3,4,5,6,7,8,9,10,11\n", "12 fields"},        // 13
      {"1,1,1,2,x,4,5,6,7,8,9,10\n", "x2"},                  // bad x2
      {"1,1,1,2,3,4,5,6,7,8,9,nan\n", "t6"},                 // non-finite
      {"2,1,1,2,3,4,5,6,7,8,9,10\n1,1,1,2,3,4,5,6,7,8,9,10\n", "increase"},
  };
  for (auto& c : cases) {
    try {
      parse_object_track(c[0], "v_obj1.txt");
      ADD_FAILURE() << "accepted " << c[0];
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(c[1]), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("v_obj1.txt:"), std::string::npos) << e.what();
    }
  }
}

TEST(GlobalTransform, RoundTripAndErrors) {
  TempDir d;
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 1) = 0.125; t(1, 0) = -0.125; t(2, 3) = 1234.5; t(0, 3) = -7;
  write_global_transform(t, global_transform_path(d.path, "0123456789"));
  EXPECT_EQ(read_global_transform(d.path / "0123456789_globalTransform.txt"), t);
  EXPECT_THROW(parse_global_transform("1,0,0,0\n0,1,0,0\n0,0,1,0\n", "g.txt"), ParseError);  // 3 rows
  EXPECT_THROW(parse_global_transform("1,0,0,0\n0,1,0,0\n0,0,1,0\n0,0,0,1\n0,0,0,1\n", "g.txt"), ParseError);
  EXPECT_THROW(parse_global_transform("1,0,0\n0,1,0,0\n0,0,1,0\n0,0,0,1\n", "g.txt"), ParseError);
  EXPECT_THROW(parse_global_transform("1,0,0,0\n0,1,0,0\n0,0,1,0\n0,0,1,1\n", "g.txt"), ParseError);
  try {
    parse_global_transform("1,0,0,0\n0,1,q,0\n0,0,1,0\n0,0,0,1\n", "g.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "row 2 column 3");
  }
}

#include "afford_raw/object_centroids.hpp"

TEST(ObjectCentroids, RoundTripAndErrors) {
  TempDir d;
  std::filesystem::create_directories(d.path / "objects");
  CentroidTrack t = {{1, {10.5, -20, 800.25}, 350}, {2, {0, 0, 0}, 4}};
  const auto file = centroids_path(d.path, "0123456789", 1);
  write_centroids(t, file);
  const auto r = read_centroids(file);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].centroid, t[0].centroid);
  EXPECT_FALSE(r[0].occluded());
  EXPECT_TRUE(r[1].occluded());  // <= 10 points
  EXPECT_THROW(parse_centroids("1,2,3,4\n", "c.txt"), ParseError);
  EXPECT_THROW(parse_centroids("1,2,3,4,-1\n", "c.txt"), ParseError);
  EXPECT_THROW(parse_centroids("2,2,3,4,1\n1,2,3,4,1\n", "c.txt"), ParseError);
}

TEST(GlobalTransform, EveryCalibratedVideoOfATreeByItsId) {
  TempDir d;
  std::filesystem::create_directories(d / "a");
  d.write("a/activityLabel.txt", "0123456789,cereal,subject1,1:bowl,\n0123456790,cereal,subject1,1:bowl,\n");
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(2, 3) = 812.5;
  write_global_transform(t, global_transform_path(d.path / "a", "0123456789"));
  const auto all = read_global_transforms(d.path);
  ASSERT_EQ(all.size(), 1u);  // 0123456790 has no transform: absent, not identity
  EXPECT_EQ(all.at("0123456789"), t);
  EXPECT_THROW(read_global_transforms(d.path / "missing"), std::invalid_argument);
  d.write("a/0123456790_globalTransform.txt", "1,0,0\n");
  EXPECT_THROW(read_global_transforms(d.path), ParseError);
}
