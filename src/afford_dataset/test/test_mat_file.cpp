// read_mat / write_mat on the real released features: every folder loads, and the counts and
// facts of the data README (../shared/cad120/README.md) hold for what we read.
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>

#include "afford_dataset/error.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/summary.hpp"
#include "afford_test_support/mounts.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace ad = afford::dataset;
namespace fs = std::filesystem;

namespace {

const ad::Dataset& groundtruth() {
  static const ad::Dataset ds =
      ad::read_mat(afford::testing::cad120_path("features/groundtruth/CAD120.mat"));
  return ds;
}

std::size_t segments(const ad::Dataset& ds) {
  std::size_t n = 0;
  for (const auto& v : ds.videos) n += v.segments.size();
  return n;
}

}  // namespace

// Counts from the data README.
TEST(MatFile, SegmentCountsOfTheReadme) {
  const std::map<std::string, std::size_t> expected = {
      {"groundtruth", 1194}, {"m1_100", 3093}, {"uniform_20_0", 3103}};
  for (const auto& [folder, count] : expected) {
    AFFORD_REQUIRE_CAD120(mat, "features/" + folder + "/CAD120.mat");
    const ad::Dataset ds = ad::read_mat(mat);
    EXPECT_EQ(ds.videos.size(), 125u) << folder;
    EXPECT_EQ(segments(ds), count) << folder;
  }
}

TEST(MatFile, EverySegmentationFolderLoads) {
  AFFORD_REQUIRE_CAD120(features, "features");
  int folders = 0;
  for (const auto& entry : fs::directory_iterator(features)) {
    if (!entry.is_directory()) continue;
    ++folders;
    SCOPED_TRACE(entry.path().string());
    ad::Dataset ds;
    ASSERT_NO_THROW(ds = ad::read_features(entry.path()));
    EXPECT_EQ(ds.videos.size(), 125u);
    EXPECT_EQ(ds.layout.segment_length(), 7530);
    // Longer chains than ground truth for every automatic segmentation.
    EXPECT_GE(segments(ds), 1194u);
    for (const auto& v : ds.videos) {
      EXPECT_EQ(v.temporal.size(), v.segments.size() - 1) << v.id;
      for (const auto& s : v.segments)
        for (int a : s.affordances) EXPECT_NE(a, ad::kUnlabeled) << v.id;
    }
  }
  EXPECT_EQ(folders, 9);  // groundtruth, m1 x3, uniform x5 (data README)
}

// Every labelled object-segment has exactly one affordance, objects fill slots 1..n and are
// labelled in every segment (data README "Checked facts").
TEST(MatFile, GroundTruthObjectsAndLabels) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const auto& ds = groundtruth();
  std::map<int, int> objects;
  std::size_t max_segments = 0;
  for (const auto& v : ds.videos) {
    ++objects[v.num_objects];
    max_segments = std::max(max_segments, v.segments.size());
    for (const auto& s : v.segments) {
      ASSERT_EQ(s.affordances.size(), static_cast<std::size_t>(v.num_objects));
      ASSERT_EQ(s.object_node.size(), static_cast<std::size_t>(v.num_objects));
      EXPECT_NE(s.sub_activity, ad::kUnlabeled) << v.id;
      for (int k = 0; k < v.num_objects; ++k) {
        EXPECT_GE(s.affordances[k], 0) << v.id;
        EXPECT_LT(s.affordances[k], ad::kNumAffordances) << v.id;
        EXPECT_FALSE(s.object_node[k].empty()) << v.id << " object " << k + 1;
      }
    }
  }
  const std::map<int, int> expected = {{1, 36}, {2, 51}, {3, 24}, {4, 10}, {5, 4}};
  EXPECT_EQ(objects, expected);
  EXPECT_EQ(max_segments, 25u);
  EXPECT_NEAR(static_cast<double>(segments(ds)) / ds.videos.size(), 9.6, 0.05);
}

// Thermometer coding: within every 10-bit group of a raw feature the 1s are a suffix (bit i is
// 1 when the value is at or below the i-th of 10 ascending thresholds), in every block.
TEST(MatFile, BitsAreThermometerCodes) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const auto check = [](const ad::SparseBits& bits, const std::string& what) {
    std::map<int, std::vector<int>> groups;
    for (auto b : bits) groups[b / 10].push_back(b % 10);
    for (const auto& [g, in] : groups) {
      // A suffix 10-k..9 of the group.
      for (std::size_t k = 0; k < in.size(); ++k)
        ASSERT_EQ(in[k], static_cast<int>(10 - in.size() + k)) << what << " group " << g;
    }
  };
  for (const auto& v : groundtruth().videos) {
    for (const auto& s : v.segments) {
      check(s.sub_activity_node, v.id + " skeleton");
      for (int i = 0; i < v.num_objects; ++i) {
        check(s.object_node[i], v.id + " object");
        check(s.object_sub_activity[i], v.id + " object-skeleton");
        for (int j = 0; j < v.num_objects; ++j) if (i != j) check(s.object_object[i][j], v.id + " pair");
      }
    }
    for (const auto& t : v.temporal) {
      check(t.sub_activity, v.id + " temporal skeleton");
      for (const auto& o : t.object) check(o, v.id + " temporal object");
    }
  }
}

// subjects, Yhigh, occlusion_features (data README): 124 videos in 4 subjects of 31, each subject
// with 4 making-cereal videos and 3 of every other activity; 0505003751 in none of them.
TEST(MatFile, SubjectsActivitiesAndOcclusion) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(occ_txt, "features/occlusion_features.txt");
  const auto& ds = groundtruth();
  std::map<int, std::map<int, int>> per_subject;  // subject -> activity -> videos
  for (const auto& v : ds.videos) {
    if (v.id == "0505003751") {
      EXPECT_EQ(v.subject, 0);
      EXPECT_EQ(v.activity, ad::kUnlabeled);
      continue;
    }
    ++per_subject[v.subject][v.activity];
  }
  ASSERT_EQ(per_subject.size(), 4u);
  const int cereal = *ad::activity_index("making_cereal");
  for (const auto& [subject, acts] : per_subject) {
    EXPECT_TRUE(subject == 1 || subject == 3 || subject == 4 || subject == 5) << subject;
    ASSERT_EQ(acts.size(), 10u) << "subject " << subject;
    for (const auto& [a, n] : acts) EXPECT_EQ(n, a == cereal ? 4 : 3) << "subject " << subject << " " << a;
  }
  // 1204142055 is in Subject1 (the authors' cvfold1.txt lists it with subject 1's videos).
  ASSERT_NE(ds.find("1204142055"), nullptr);
  EXPECT_EQ(ds.find("1204142055")->subject, 1);

  // Occlusion equals the text file, for all 125 videos.
  std::ifstream in(occ_txt);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string id;
    ls >> id;
    const ad::Video* v = ds.find(id);
    ASSERT_NE(v, nullptr) << id;
    ASSERT_EQ(v->occlusion.size(), 10u) << id;
    std::string item;
    for (int c = 0; ls >> item; ++c) {
      const auto colon = item.find(':');
      EXPECT_EQ(std::stoi(item.substr(0, colon)), c + 1);
      EXPECT_NEAR(v->occlusion[c], std::stod(item.substr(colon + 1)), 0.005) << id;
    }
    ++lines;
  }
  EXPECT_EQ(lines, 125);
}

// Ground-truth segment labels follow the data README's example: 0126141638 is a making_cereal
// video of subject 5 with 3 objects (activityLabel.txt: bowl, box, milk).
TEST(MatFile, KnownVideo) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const ad::Video* v = groundtruth().find("0126141638");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->subject, 5);
  EXPECT_EQ(v->activity, *ad::activity_index("cereal"));
  EXPECT_EQ(v->num_objects, 3);
}

TEST(MatFile, WriteReadRoundTripIsExact) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const auto& ds = groundtruth();
  afford::testing::TempDir dir;
  ad::write_mat(ds, dir / "CAD120.mat");
  const ad::Dataset back = ad::read_features(dir.path);
  EXPECT_EQ(back.layout, ds.layout);
  ASSERT_EQ(back.videos.size(), ds.videos.size());
  for (std::size_t i = 0; i < ds.videos.size(); ++i)
    EXPECT_TRUE(back.videos[i] == ds.videos[i]) << ds.videos[i].id;
  EXPECT_EQ(back.notes, ds.notes);
}

TEST(MatFile, RoundTripOfAnAutomaticSegmentation) {
  AFFORD_REQUIRE_CAD120(mat, "features/uniform_20_0/CAD120.mat");
  const ad::Dataset ds = ad::read_mat(mat);
  afford::testing::TempDir dir;
  ad::write_mat(ds, dir / "out.mat");
  EXPECT_TRUE(ad::read_mat(dir / "out.mat").videos == ds.videos);
}

// A hand-made dataset with what the released files never hold: an unlabelled sub-activity, an
// unlabelled object (features, no affordance), no subject / activity / occlusion.
TEST(MatFile, RoundTripOfUnlabelledNodes) {
  ad::Dataset ds;
  ad::Video v;
  v.id = "0000000042";
  v.num_objects = 2;
  for (int s = 0; s < 2; ++s) {
    ad::Segment seg;
    seg.object_node = {{1, 2, 179}, {0}};
    seg.sub_activity_node = {5, 629};
    seg.object_object = {{{}, {3}}, {{199}, {}}};
    seg.object_sub_activity = {{}, {399}};
    seg.sub_activity = s == 0 ? ad::kUnlabeled : 9;
    seg.affordances = {11, ad::kUnlabeled};
    v.segments.push_back(seg);
  }
  v.temporal = {ad::TemporalLink{{{0, 39}, {}}, {159}}};
  ds.videos.push_back(v);
  afford::testing::TempDir dir;
  ad::write_mat(ds, dir / "x.mat");
  const ad::Dataset back = ad::read_mat(dir / "x.mat");
  ASSERT_EQ(back.videos.size(), 1u);
  EXPECT_TRUE(back.videos[0] == v);
}

TEST(MatFile, WriteRejectsWhatTheFormatCannotHold) {
  ad::Dataset ds;
  ad::Video v;
  v.id = "0000000001";
  v.num_objects = 6;  // 5 slots
  v.segments.resize(1);
  ds.videos.push_back(v);
  afford::testing::TempDir dir;
  try {
    ad::write_mat(ds, dir / "x.mat");
    FAIL() << "no error";
  } catch (const ad::Error& e) {
    EXPECT_EQ(e.video(), "0000000001");
    EXPECT_NE(e.problem().find("slots"), std::string::npos) << e.what();
  }
  ds.videos[0].num_objects = 1;
  ds.videos[0].segments[0].object_node = {{180}};  // outside the 180-bit block
  ds.videos[0].segments[0].object_sub_activity = {{}};
  ds.videos[0].segments[0].object_object = {{{}}};
  ds.videos[0].segments[0].affordances = {0};
  EXPECT_THROW(ad::write_mat(ds, dir / "x.mat"), ad::Error);
}

// The summary `afford dataset info` prints counts what the README counts.
TEST(Summary, GroundTruthCounts) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const ad::Summary s = ad::summarize(groundtruth());
  EXPECT_EQ(s.videos, 125);
  EXPECT_EQ(s.segments, 1194);
  EXPECT_EQ(s.temporal_links, 1194 - 125);
  EXPECT_EQ(s.max_segments, 25);
  EXPECT_EQ(s.objects_per_video, (std::map<int, int>{{1, 36}, {2, 51}, {3, 24}, {4, 10}, {5, 4}}));
  EXPECT_EQ(s.videos_per_subject, (std::map<int, int>{{0, 1}, {1, 31}, {3, 31}, {4, 31}, {5, 31}}));
  EXPECT_EQ(s.videos_without_activity, 1);
  EXPECT_EQ(s.unlabeled_object_segments, 0);
  EXPECT_EQ(s.activity_histogram[*ad::activity_index("making_cereal")], 16);  // 4 per subject
  std::ostringstream out;
  ad::print_summary(groundtruth(), s, out);
  EXPECT_NE(out.str().find("segments   1194"), std::string::npos) << out.str();
}

// The paper's 1030-bit sub-activity block (Section "Features"): written and read back with its
// layout.
TEST(MatFile, RoundTripOfThePapersSkeletonBlock) {
  ad::Dataset ds;
  ds.layout.sub_activity_node = 1030;
  ad::Video v;
  v.id = "0000000007";
  v.num_objects = 1;
  ad::Segment seg;
  seg.object_node = {{0}};
  seg.sub_activity_node = {1029};
  seg.object_object = {{{}}};
  seg.object_sub_activity = {{7}};
  seg.sub_activity = 0;
  seg.affordances = {1};
  v.segments = {seg};
  ds.videos = {v};
  afford::testing::TempDir dir;
  ad::write_mat(ds, dir / "p.mat");
  const ad::Dataset back = ad::read_mat(dir / "p.mat");
  EXPECT_EQ(back.layout.sub_activity_node, 1030);
  EXPECT_EQ(back.layout.segment_length(), 7930);
  ASSERT_EQ(back.videos.size(), 1u);
  EXPECT_TRUE(back.videos[0] == v);
}

// Pointing at the folder above the segmentations names the ones to pick.
TEST(MatFile, FeaturesRootNamesItsSegmentations) {
  AFFORD_REQUIRE_CAD120(features, "features");
  try {
    ad::read_features(features);
    FAIL() << "no error";
  } catch (const ad::Error& e) {
    EXPECT_NE(std::string(e.what()).find("groundtruth, m1_100"), std::string::npos) << e.what();
  }
}

// featurize's output on a full disk (the ground-truth features onto a 16 KiB tmpfs with 4 KiB
// free, in a private mount namespace) or in a read-only folder: an Error naming the file, no CAD120.mat
// left (it is written under a temporary name and renamed only when whole), and no temporary.
TEST(MatFile, AFullDiskOrReadOnlyFolderLeavesNoFeaturesFile) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  const auto& ds = groundtruth();
  afford::testing::TempDir dir;
  for (const bool read_only : {false, true}) {
    const int status = afford::testing::in_private_mount(dir.path, "size=16k", read_only, [&] {
      const auto file = dir / "CAD120.mat";
      if (!read_only) {  // a full disk: the 16 KiB taken, all but what a small file needs
        std::ofstream(dir / "filler", std::ios::binary) << std::string(12 * 1024, 'x');
      }
      try {
        ad::write_mat(ds, file);
        return 10;
      } catch (const ad::Error& e) {
        if (std::string(e.what()).find(file.string()) == std::string::npos) return 11;
      }
      if (fs::exists(file)) return 12;
      for (const auto& e : fs::directory_iterator(dir.path))
        if (e.path().filename() != "filler") return 13;
      return 0;
    });
    EXPECT_EQ(status, 0) << (read_only ? "read-only" : "full")
                         << ": 10 written, 11 file not named, 12 file left, 13 temporary left, 9x mount failed";
  }
}
