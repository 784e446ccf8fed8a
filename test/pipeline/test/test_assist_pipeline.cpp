// The whole assistive pipeline launched for real: `afford launch bringup/assist.yaml` on three
// real CAD-120 videos of subject 1 (a cheap fold-1 model, subject 1 held out), namespace
// /assist_test, domain 121. It must end by itself (the summary's on_exit: shutdown) with status 0
// and the summary of the three videos; a plain Fast DDS participant (no afford runtime: raw
// DomainParticipant, the generated PubSubTypes, topics rt/assist_test/activity and
// rt/assist_test/assist, the ROS 2 type names) receives the activity estimates and the tasks; and
// every video's final activity is the one offline labeling + learning::classify_activity give.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>

#include <map>

#include "afford_dataset/mat_file.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "pipeline_support.hpp"

using namespace afford;
using namespace afford::pipeline_testing;

namespace {
constexpr int kDomain = 121;
const std::vector<std::string> kVideos = {"0510175829", "0510181236", "0510175855"};

// Every sample a raw reader has, taken.
template <class T>
std::vector<T> take_all(fdds::DataReader* r) {
  std::vector<T> out;
  T sample;
  fdds::SampleInfo info;
  while (r->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    if (info.valid_data) out.push_back(sample);
  return out;
}
}  // namespace

TEST(AssistPipeline, RealVideosEndByThemselvesWithTheSummaryAndTheOfflineActivities) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const fs::path model = cheap_model();
  ASSERT_TRUE(fs::exists(model));

  RawParticipant raw(kDomain);
  auto* activity = raw.reader("rt/assist_test/activity",
                              fdds::TypeSupport(new afford_msgs::msg::ActivityEstimatePubSubType()),
                              "afford_msgs::msg::dds_::ActivityEstimate_");
  auto* assist = raw.reader("rt/assist_test/assist",
                            fdds::TypeSupport(new afford_msgs::msg::AssistiveTaskPubSubType()),
                            "afford_msgs::msg::dds_::AssistiveTask_");
  ASSERT_NE(activity, nullptr);
  ASSERT_NE(assist, nullptr);

  std::string videos = "[";
  for (const auto& v : kVideos) videos += (videos.size() > 1 ? ", '" : "'") + v + "'";
  videos += "]";
  LaunchRun launch(std::string(AFFORD_BRINGUP_DIR) + "/assist.yaml",
                   {"model:=" + model.string(), "subject:=1", "videos:=" + videos,
                    "namespace:=/assist_test", "timeout:=240",
                    "data:=" + fs::absolute(afford::testing::cad120_dir()).string()},
                   kDomain);
  // Samples are taken while the launch runs (the readers keep all, the writers may go first).
  std::vector<afford_msgs::msg::ActivityEstimate> estimates;
  std::vector<afford_msgs::msg::AssistiveTask> tasks;
  const bool ended = wait_until([&] {
    for (auto& e : take_all<afford_msgs::msg::ActivityEstimate>(activity)) estimates.push_back(e);
    for (auto& t : take_all<afford_msgs::msg::AssistiveTask>(assist)) tasks.push_back(t);
    return launch.wait(0ms);
  }, 300s);
  const std::string out = launch.output();
  ASSERT_TRUE(ended) << "the launch did not end by itself\n" << out;
  EXPECT_EQ(launch.status(), 0) << out;
  EXPECT_NE(out.find("videos: 3 (stream ended)"), std::string::npos) << out;
  for (const auto& v : kVideos) EXPECT_NE(out.find(v), std::string::npos) << v << "\n" << out;
  EXPECT_NE(out.find("sub-activity accuracy: causal"), std::string::npos) << out;
  EXPECT_EQ(out.find("incomplete ("), std::string::npos) << out;

  // The plain participant got both topics under their ROS 2 names, for every video.
  std::map<std::string, afford_msgs::msg::ActivityEstimate> final_estimate;
  for (const auto& e : estimates)
    if (e.is_final()) final_estimate[e.video_id()] = e;
  std::map<std::string, int> final_tasks;
  for (const auto& t : tasks) final_tasks[t.video_id()] += t.is_final();
  ASSERT_EQ(final_estimate.size(), kVideos.size()) << estimates.size() << " estimates\n" << out;
  for (const auto& v : kVideos) EXPECT_EQ(final_tasks[v], 1) << v;

  // Offline: the same model labels the same videos; their activities must be the streamed ones.
  const auto data = dataset::read_features(mat);
  const auto m = learning::load_model(model);
  std::vector<const dataset::Video*> vs;
  for (const auto& v : kVideos) vs.push_back(data.find(v));
  const auto labels = learning::label_videos(m, vs);
  for (size_t i = 0; i < vs.size(); ++i) {
    const auto& e = final_estimate.at(kVideos[i]);
    EXPECT_EQ(static_cast<int>(e.activity()), learning::classify_activity(m, *vs[i], labels[i])) << kVideos[i];
    EXPECT_EQ(e.segments_observed(), vs[i]->segments.size());
    EXPECT_EQ(e.scores().size(), 10u);
  }
}
