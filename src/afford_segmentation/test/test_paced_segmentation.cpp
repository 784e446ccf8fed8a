// Pace-following segmentation (paced_segmentation.hpp) and the person's pace (person_pace.hpp):
// a person whose hands move at a known speed gets windows stretched by reference / body pace,
// a taller person at the same body pace the same windows, windows as given before a hand moves,
// clamped factors, causal lengths (later frames do not change a window already started), the
// graph cap stretched alike, the reference fitted without the test subject, bad options refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include "afford_segmentation/paced_segmentation.hpp"
#include "afford_segmentation/person_pace.hpp"
#include "afford_segmentation/segment_recordings.hpp"

using namespace afford;
using namespace afford::segmentation;

namespace {

// A standing person of upper-body size `size_mm` (head-torso + shoulder width) whose right hand
// rests for `rest` frames and then moves along x at `speed` mm per frame.
raw::Skeleton walking_hand(int frames, int rest, double speed, double size_mm = kNominalBodyMm) {
  raw::Skeleton s;
  const double half = size_mm / 2;  // head-torso = half, shoulders = half apart
  for (int t = 0; t < frames; ++t) {
    raw::SkeletonFrame f;
    f.frame = t + 1;
    for (auto& j : f.joints) {
      j.position = {0, 0, 2000};
      j.position_confidence = 1;
    }
    f.joints[raw::kHead].position = {0, half, 2000};
    f.joints[raw::kLeftShoulder].position = {-half / 2, 0, 2000};
    f.joints[raw::kRightShoulder].position = {half / 2, 0, 2000};
    f.joints[raw::kRightHand].position = {300 + speed * std::max(0, t - rest), -200, 2000};
    s.frames.push_back(f);
  }
  return s;
}

std::vector<std::size_t> lengths(const Segments& s) {
  std::vector<std::size_t> out;
  for (const auto& x : s) out.push_back(x.size());
  return out;
}

PaceOptions reference(double r) {
  PaceOptions o;
  o.follow = true;
  o.reference = r;
  return o;
}

}  // namespace

TEST(PersonPace, BodyPaceIsTheHandSpeedInBodySizes) {
  PersonPace p;
  for (const auto& f : walking_hand(60, 0, 12).frames) p.add(f);
  EXPECT_NEAR(p.size(), kNominalBodyMm, 1e-9);
  EXPECT_NEAR(p.hand_speed(), 12, 1e-9);
  EXPECT_NEAR(p.body_pace(), 12, 1e-9);
  PersonPace tall;  // twice the size and twice the mm per frame: the same body pace
  for (const auto& f : walking_hand(60, 0, 24, 2 * kNominalBodyMm).frames) tall.add(f);
  EXPECT_NEAR(tall.hand_speed(), 24, 1e-9);
  EXPECT_NEAR(tall.body_pace(), 12, 1e-9);
  PersonPace still;
  for (const auto& f : walking_hand(60, 60, 12).frames) still.add(f);
  EXPECT_FALSE(still.moved());
  EXPECT_EQ(still.body_pace(), 0);
}

TEST(PacedSegmentation, WindowsStretchByReferenceOverPace) {
  // Reference 12: a person at 12 gets the given 20 frames, one at 8 (slower) 30, one at 24 10,
  // once the hand has moved kPaceLag frames; the first window starts before any motion: 20.
  const auto at = [](double speed) { return lengths(paced_uniform_segmentation(walking_hand(200, 0, speed), 20, 0, reference(12))); };
  EXPECT_EQ(at(12), std::vector<std::size_t>(10, 20));
  const auto slow = at(8);
  ASSERT_GE(slow.size(), 3u);
  EXPECT_EQ(slow[0], 20u);
  for (std::size_t i = 1; i + 1 < slow.size(); ++i) EXPECT_EQ(slow[i], 30u) << i;
  const auto fast = at(24);
  for (std::size_t i = 1; i + 1 < fast.size(); ++i) EXPECT_EQ(fast[i], 10u) << i;
  // A tall person at the same body pace is cut as the nominal one.
  EXPECT_EQ(lengths(paced_uniform_segmentation(walking_hand(200, 0, 16, 2 * kNominalBodyMm), 20, 0, reference(8))),
            std::vector<std::size_t>(10, 20));
  // Every frame once, in order.
  const auto segs = paced_uniform_segmentation(walking_hand(203, 0, 8), 20, 5, reference(12));
  EXPECT_EQ(segs.front().size(), 5u);
  int next = 1;
  for (const auto& s : segs)
    for (int f : s) EXPECT_EQ(f, next++);
  EXPECT_EQ(next, 204);
}

TEST(PacedSegmentation, AsGivenBeforeMotionAndClamped) {
  EXPECT_EQ(lengths(paced_uniform_segmentation(walking_hand(100, 100, 0), 20, 0, reference(12))),
            std::vector<std::size_t>(5, 20));
  PaceOptions o = reference(12);
  EXPECT_EQ(paced_length(20, 1, o), 40);    // factor 12 clamped to 2
  EXPECT_EQ(paced_length(20, 120, o), 10);  // 0.1 clamped to 0.5
  EXPECT_EQ(paced_length(20, 0, o), 20);
  o.max_factor = 1.5;
  EXPECT_EQ(paced_length(20, 1, o), 30);
  EXPECT_EQ(paced_length(1, 1000, o), 1);
}

TEST(PacedSegmentation, AWindowsLengthDependsOnlyOnTheFramesBeforeIt) {
  auto a = walking_hand(200, 30, 8);
  auto b = a;
  for (std::size_t i = 120; i < b.frames.size(); ++i) b.frames[i].joints[raw::kRightHand].position.x() += 40.0 * i;
  const auto sa = paced_uniform_segmentation(a, 20, 0, reference(12));
  const auto sb = paced_uniform_segmentation(b, 20, 0, reference(12));
  for (std::size_t i = 0; i < sa.size() && !sa[i].empty() && sa[i].front() <= 121; ++i) EXPECT_EQ(sa[i], sb[i]) << i;
  EXPECT_NE(sa, sb);  // the fast hand after frame 120 shortens the windows that start after it
}

TEST(PacedSegmentation, GraphCapFollowsThePace) {
  const auto sk = walking_hand(300, 0, 8);
  Segments one(1);
  for (const auto& f : sk.frames) one[0].push_back(f.frame);
  const auto paced = lengths(paced_cap_segments(one, 50, sk, reference(12)));
  ASSERT_GE(paced.size(), 3u);
  EXPECT_EQ(paced[0], 50u);  // starts before the hand moved
  EXPECT_EQ(paced[1], 75u);
  EXPECT_EQ(lengths(paced_cap_segments(one, 50, sk, reference(8))), lengths(cap_segments(one, 50)));
  EXPECT_EQ(paced_cap_segments(one, 0, sk, reference(12)), one);
  Segments stray{{1, 2, 999}};
  EXPECT_THROW(paced_cap_segments(stray, 2, sk, reference(12)), std::invalid_argument);
}

TEST(PacedSegmentation, RefusesBadOptions) {
  const auto sk = walking_hand(50, 0, 8);
  EXPECT_THROW(paced_uniform_segmentation(sk, 20, 0, reference(0)), std::invalid_argument);
  EXPECT_THROW(paced_uniform_segmentation(sk, 20, 0, reference(-3)), std::invalid_argument);
  PaceOptions o = reference(12);
  o.min_factor = 1.5;
  EXPECT_THROW(paced_uniform_segmentation(sk, 20, 0, o), std::invalid_argument);
  EXPECT_THROW(paced_uniform_segmentation(sk, 0, 0, reference(12)), std::invalid_argument);
}

namespace {

// Recordings {subject, id, hand speed} of 200 frames each (one "reaching" interval).
std::filesystem::path recordings(const std::string& name, const std::vector<std::tuple<int, std::string, double>>& rs) {
  const auto root = std::filesystem::temp_directory_path() / ("afford_paced_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  for (const auto& [subject, id, speed] : rs) {
    const auto folder = root / ("Subject" + std::to_string(subject) + "_annotations") / ("reaching_" + id);
    std::filesystem::create_directories(folder);
    raw::write_activity_labels({{id, "reaching", subject, {"box"}}}, folder / "activityLabel.txt");
    raw::write_labeling({{id, 1, 200, "reaching", {"reachable"}}}, folder / "labeling.txt");
    raw::write_skeleton(walking_hand(200, 0, speed), folder / (id + ".txt"));
  }
  return root;
}

// Subject 1 at 8 mm per frame, subject 2 at `speed2`: one recording each.
std::filesystem::path two_subjects(const std::string& name, double speed2) {
  return recordings(name, {{1, "0001000001", 8}, {2, "0002000001", speed2}});
}

std::string read_all(const std::filesystem::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(PacedSegmentation, RecordingsFitTheReferenceWithoutTheTestSubject) {
  const auto root = two_subjects("fit", 16);
  EXPECT_NEAR(fit_pace_reference(root, 0), 12, 1e-6);
  EXPECT_NEAR(fit_pace_reference(root, 2), 8, 1e-6);   // subject 1's pace only
  EXPECT_NEAR(fit_pace_reference(root, 1), 16, 1e-6);
  SegmentOptions o;
  o.method = Method::Uniform;
  o.pace.follow = true;
  o.pace_test_subject = 2;  // reference 8: subject 1 at its own pace keeps 20 frames, subject 2 gets 10
  const auto out = root / "seg";
  const auto r = segment_recordings(root, out, o);
  EXPECT_NEAR(r.pace_reference, 8, 1e-6);
  EXPECT_EQ(r.raw_segments, 10 + 1 + 18);  // 10 x 20; 20 then 18 x 10
  EXPECT_NE(read_all(out / "pace.txt").find("fitted_on: subjects other than 2"), std::string::npos);
  o.pace.reference = 16;  // given: both stretched, subject 1 to 40 (2 x 20)
  EXPECT_EQ(segment_recordings(root, out, o).raw_segments, (1 + 5) + 10);
  EXPECT_NE(read_all(out / "pace.txt").find("fitted_on: given"), std::string::npos);
  o.pace.follow = false;  // the paper's fixed windows; the earlier run's pace.txt goes
  EXPECT_EQ(segment_recordings(root, out, o).raw_segments, 20);
  EXPECT_FALSE(std::filesystem::exists(out / "pace.txt"));
  std::filesystem::remove_all(root);
}

TEST(PacedSegmentation, NoMovingHandNoReference) {
  const auto root = two_subjects("still", 0);
  EXPECT_NEAR(fit_pace_reference(root, 0), 8, 1e-6);  // the still person has no pace to average
  EXPECT_THROW(fit_pace_reference(root, 1), std::runtime_error);
  SegmentOptions o;
  o.method = Method::Graph;
  o.pace.follow = true;
  o.pace_test_subject = 1;
  EXPECT_THROW(segment_recordings(root, root / "seg", o), std::runtime_error);
  std::filesystem::remove_all(root);
}

TEST(PacedSegmentation, PersonPaceHoldsFromTheFirstWindow) {
  const auto root = two_subjects("person", 16);
  const auto paces = subject_paces(root);
  ASSERT_EQ(paces.size(), 2u);
  EXPECT_NEAR(paces.at(1), 8, 1e-6);
  EXPECT_NEAR(paces.at(2), 16, 1e-6);
  SegmentOptions o;
  o.method = Method::Uniform;
  o.pace.follow = true;
  o.pace_source = PaceSource::Person;
  o.pace_test_subject = 2;  // reference 8: subject 2 in 10-frame windows from its first frame
  EXPECT_EQ(segment_recordings(root, root / "seg", o).raw_segments, 10 + 20);
  EXPECT_NE(read_all(root / "seg" / "pace.txt").find("subject_2_body_pace: 16"), std::string::npos);
  PaceOptions bad = reference(8);
  bad.person_pace = -1;
  EXPECT_THROW(paced_uniform_segmentation(walking_hand(50, 0, 8), 20, 0, bad), std::invalid_argument);
  std::filesystem::remove_all(root);
}

TEST(PacedSegmentation, EarlierPaceFollowsOnlyThePersonsEarlierRecordings) {
  // Subject 1 fast (16) then slow (8); subject 2 met once. Folder order is not id order.
  const auto root = recordings("earlier", {{1, "0001000002", 8}, {2, "0002000001", 16}, {1, "0001000001", 16}});
  const auto earlier = earlier_paces(root);
  ASSERT_EQ(earlier.size(), 1u);  // first meetings have no earlier pace
  EXPECT_NEAR(earlier.at("0001000002"), 16, 1e-6);
  SegmentOptions o;
  o.method = Method::Uniform;
  o.pace.follow = true;
  o.pace.reference = 8;
  o.pace_source = PaceSource::Earlier;
  // 0001000001 and 0002000001: lengths as given, 10 x 20 each; 0001000002 follows 16 from its
  // first frame, not its own 8: 20 x 10 (its own pace would keep 20 frames, the person's mean 12
  // would give 13).
  EXPECT_EQ(segment_recordings(root, root / "seg", o).raw_segments, 10 + 10 + 20);
  const std::string record = read_all(root / "seg" / "pace.txt");
  EXPECT_NE(record.find("follows: earlier"), std::string::npos);
  EXPECT_NE(record.find("video_0001000002_earlier_body_pace: 16"), std::string::npos);
  o.pace_source = PaceSource::Person;  // the same recordings, transductively: 16 + 16 + 20 x 10
  EXPECT_EQ(segment_recordings(root, root / "seg", o).raw_segments, 16 + 16 + 20);
  std::filesystem::remove_all(root);
}

TEST(PacedSegmentation, PaceSourcesHaveOneNameEach) {
  for (PaceSource s : {PaceSource::Recording, PaceSource::Person, PaceSource::Earlier})
    EXPECT_EQ(parse_pace_source(pace_source_name(s)), s);
  EXPECT_EQ(std::string(pace_source_name(PaceSource::Earlier)), "earlier");
  EXPECT_THROW(parse_pace_source("yesterday"), std::invalid_argument);
}
