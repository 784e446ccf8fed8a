// The authors' text format (text_format.hpp): our writer and reader agree with each other and
// with the .mat reader (the same Dataset for the same videos), and the reader takes what the
// original tools wrote: objects in any order, absolute paths of another machine, sparse lines.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>

#include "afford_dataset/error.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/text_format.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace ad = afford::dataset;
namespace fs = std::filesystem;

namespace {

// The .mat features without what the text format does not carry.
ad::Video features_only(ad::Video v) {
  v.subject = 0;
  v.activity = ad::kUnlabeled;
  v.occlusion.clear();
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

}  // namespace

TEST(TextFormat, MatAndTextGiveTheSameDataset) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const ad::Dataset ds = ad::read_mat(mat);
  afford::testing::TempDir dir;
  ad::write_text_format(ds, dir.path);
  const ad::Dataset back = ad::read_text_format(dir.path);
  ASSERT_EQ(back.videos.size(), ds.videos.size());
  for (std::size_t i = 0; i < ds.videos.size(); ++i)
    EXPECT_TRUE(back.videos[i] == features_only(ds.videos[i])) << ds.videos[i].id;
  // And back to .mat: the text format loses no feature bit.
  ad::Dataset again = back;
  ad::write_mat(again, dir / "CAD120.mat");
  const ad::Dataset from_mat = ad::read_mat(dir / "CAD120.mat");
  for (std::size_t i = 0; i < ds.videos.size(); ++i)
    EXPECT_TRUE(from_mat.videos[i] == back.videos[i]) << ds.videos[i].id;
}

// The files are what text_format.hpp describes, line by line, for a real 3-object video.
TEST(TextFormat, WrittenFilesFollowSpec) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  ad::Dataset ds = ad::read_mat(mat);
  const ad::Video v = *ds.find("0126141638");
  ds.videos = {v};
  afford::testing::TempDir dir;
  ad::write_text_format(ds, dir.path);
  std::istringstream seg(slurp(dir / "data/0126141638_2.txt"));
  std::string line;
  std::getline(seg, line);
  EXPECT_EQ(line, "3 6 3 12 10 2");
  int lines = 0, tokens_in_skeleton = 0;
  while (std::getline(seg, line)) {
    ++lines;
    if (lines == 4) {  // after 3 object lines: "act 1 1:b ... 630:b"
      std::istringstream ls(line);
      std::string tok;
      ls >> tok;
      EXPECT_EQ(tok, std::to_string(v.segments[1].sub_activity + 1));
      ls >> tok;
      EXPECT_EQ(tok, "1");
      while (ls >> tok) ++tokens_in_skeleton;
    }
  }
  EXPECT_EQ(lines, 3 + 1 + 6 + 3);
  EXPECT_EQ(tokens_in_skeleton, 630);
  std::istringstream tmp(slurp(dir / "data/0126141638_1_2.txt"));
  std::getline(tmp, line);
  EXPECT_EQ(line, "3 1 1 2");
  std::istringstream video(slurp(dir / "segments/0126141638.txt"));
  std::getline(video, line);
  EXPECT_EQ(line, std::to_string(v.segments.size()) + " " + std::to_string(v.segments.size() - 1));
  std::getline(video, line);
  EXPECT_TRUE(fs::path(line).is_absolute()) << line;
  EXPECT_EQ(fs::path(line).filename(), "0126141638_1.txt");
}

// What the original tools write: object lines in hash order, sparse (only 1s) or dense lines, and
// paths of the machine that wrote them. Built from our own files by reordering and rewriting.
TEST(TextFormat, ReadsOriginalToolQuirks) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  ad::Dataset ds = ad::read_mat(mat);
  const ad::Video v = features_only(*ds.find("0126141638"));
  ds.videos = {v};
  afford::testing::TempDir dir;
  ad::write_text_format(ds, dir.path);
  // Reverse the 3 object node lines and drop every ":0" token of segment 1.
  const fs::path f = dir / "data/0126141638_1.txt";
  std::istringstream in(slurp(f));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    std::string sparse;
    std::istringstream ls(l);
    for (std::string tok; ls >> tok;)
      if (tok.size() < 2 || tok.compare(tok.size() - 2, 2, ":0") != 0) sparse += (sparse.empty() ? "" : " ") + tok;
    lines.push_back(sparse);
  }
  std::swap(lines[1], lines[3]);
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  spit(f, out);
  // The video file names the segments by another machine's absolute paths.
  std::istringstream vin(slurp(dir / "segments/0126141638.txt"));
  std::string vout, l;
  std::getline(vin, l);
  vout = l + "\n";
  while (std::getline(vin, l)) vout += "/<path_to_files>/" + fs::path(l).filename().string() + "\n";
  spit(dir / "segments/0126141638.txt", vout);
  spit(dir / "list.txt", "/elsewhere/segments/0126141638.txt\n");
  const ad::Dataset back = ad::read_text_format(dir / "list.txt");
  ASSERT_EQ(back.videos.size(), 1u);
  EXPECT_TRUE(back.videos[0] == v);
  // A single video file works as input too.
  EXPECT_TRUE(ad::read_text_format(dir / "segments/0126141638.txt").videos[0] == v);
}

// The paper's 1030-bit sub-activity block round-trips through the text format too.
TEST(TextFormat, PapersSkeletonBlock) {
  ad::Dataset ds;
  ds.layout.sub_activity_node = 1030;
  ad::Video v;
  v.id = "0000000009";
  v.num_objects = 2;
  ad::Segment seg;
  seg.object_node = {{0}, {179}};
  seg.sub_activity_node = {3, 1029};
  seg.object_object = {{{}, {1}}, {{2}, {}}};
  seg.object_sub_activity = {{399}, {}};
  seg.sub_activity = 4;
  seg.affordances = {0, 11};
  v.segments = {seg, seg};
  v.temporal = {ad::TemporalLink{{{39}, {}}, {0, 159}}};
  ds.videos = {v};
  afford::testing::TempDir dir;
  ad::write_text_format(ds, dir.path);
  const ad::Dataset back = ad::read_text_format(dir.path);
  EXPECT_EQ(back.layout.sub_activity_node, 1030);
  ASSERT_EQ(back.videos.size(), 1u);
  EXPECT_TRUE(back.videos[0] == v);
}
