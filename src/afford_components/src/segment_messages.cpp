#include "afford_components/segment_messages.hpp"

#include <afford_msgs/msg/Labels.h>

#include "afford_dataset/labels.hpp"

namespace afford_components {

namespace ds = afford::dataset;
namespace st = afford::streaming;
namespace K = afford_msgs::msg::Labels_Constants;

uint8_t label_to_wire(int label) { return label < 0 ? K::UNKNOWN : static_cast<uint8_t>(label); }
int label_from_wire(uint8_t label) { return label == K::UNKNOWN ? ds::kUnlabeled : label; }

namespace {

// The most object slots a message may claim before its block lists are even looked at: far above
// CAD-120's 5, low enough that num_objects^2 cannot overflow or allocate absurdly.
constexpr uint32_t kMaxWireObjects = 64;

afford_msgs::msg::FeatureBits bits_message(const ds::SparseBits& b) {
  afford_msgs::msg::FeatureBits m;
  m.bits(b);
  return m;
}

std::vector<afford_msgs::msg::FeatureBits> blocks(const std::vector<ds::SparseBits>& list, int n) {
  std::vector<afford_msgs::msg::FeatureBits> out;
  for (int o = 0; o < n; ++o) out.push_back(bits_message(list.at(o)));
  return out;
}

struct Reader {
  const afford_msgs::msg::SegmentFeatures& m;
  std::string video;
  int number;
  [[noreturn]] void fail(const std::string& what) const {
    throw st::StreamError(st::Problem::Malformed, video, number, what);
  }
  std::vector<ds::SparseBits> blocks(const std::vector<afford_msgs::msg::FeatureBits>& list,
                                     std::size_t expected, const std::string& field) const {
    if (list.size() != expected)
      fail(field + " has " + std::to_string(list.size()) + " blocks, expected " + std::to_string(expected));
    std::vector<ds::SparseBits> out;
    out.reserve(list.size());
    for (const auto& b : list) out.push_back(b.bits());
    return out;
  }
  int label(uint8_t wire, int classes, const std::string& field) const {
    const int l = label_from_wire(wire);
    if (l >= classes) fail(field + " " + std::to_string(wire) + " is no label id (0-" + std::to_string(classes - 1) + " or UNKNOWN)");
    return l;
  }
};

}  // namespace

afford_msgs::msg::SegmentFeatures to_message(const ds::Video& v, const st::PlannedSegment& p,
                                             const ds::FeatureLayout& l, const SegmentContext& c) {
  const auto& s = v.segments.at(p.index);
  const int n = v.num_objects;
  afford_msgs::msg::SegmentFeatures m;
  m.header().stamp(c.stamp);
  auto& seg = m.segment();
  seg.header(m.header());
  seg.video_id(v.id);
  seg.segmentation(c.segmentation);
  seg.index(static_cast<uint32_t>(p.index + 1));
  seg.start_frame(static_cast<uint32_t>(p.start_frame));
  seg.end_frame(static_cast<uint32_t>(p.end_frame));
  seg.last_in_video(p.last_in_video);
  m.max_objects(l.max_objects);
  m.object_node_bits(l.object_node);
  m.sub_activity_node_bits(l.sub_activity_node);
  m.object_object_bits(l.object_object);
  m.object_sub_activity_bits(l.object_sub_activity);
  m.temporal_object_bits(l.temporal_object);
  m.temporal_sub_activity_bits(l.temporal_sub_activity);
  m.num_objects(static_cast<uint32_t>(n));
  std::vector<std::string> types(c.object_types);
  types.resize(n);
  m.object_types(types);
  m.object_node(blocks(s.object_node, n));
  m.sub_activity_node(bits_message(s.sub_activity_node));
  std::vector<afford_msgs::msg::FeatureBits> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) pairs.push_back(bits_message(s.object_object.at(i).at(j)));
  m.object_object(pairs);
  m.object_sub_activity(blocks(s.object_sub_activity, n));
  if (p.index > 0) {
    const auto& link = v.temporal.at(p.index - 1);
    m.temporal_object(blocks(link.object, n));
    m.temporal_sub_activity(bits_message(link.sub_activity));
  }
  if (p.last_in_video) m.occlusion(v.occlusion);
  m.true_sub_activity(label_to_wire(s.sub_activity));
  std::vector<uint8_t> aff;
  for (int o = 0; o < n; ++o) aff.push_back(label_to_wire(s.affordances.at(o)));
  m.true_affordances(aff);
  m.true_activity(label_to_wire(v.activity));
  m.subject(static_cast<uint8_t>(v.subject));
  return m;
}

ReceivedSegment from_message(const afford_msgs::msg::SegmentFeatures& m) {
  ReceivedSegment r;
  r.video_id = m.segment().video_id();
  r.number = static_cast<int>(m.segment().index());
  const Reader in{m, r.video_id.empty() ? std::string("<no id>") : r.video_id, r.number};
  if (r.video_id.empty()) in.fail("empty video id");
  if (m.segment().index() == 0 || m.segment().index() > 1000000u) in.fail("segment index must be 1-based");
  r.last = m.segment().last_in_video();
  if (m.num_objects() > kMaxWireObjects || m.max_objects() > kMaxWireObjects)
    in.fail(std::to_string(m.num_objects()) + " objects in " + std::to_string(m.max_objects()) + " slots");
  const std::size_t n = m.num_objects();
  r.num_objects = static_cast<int>(n);
  auto& l = r.layout;
  l.max_objects = static_cast<int>(m.max_objects());
  l.object_node = static_cast<int>(m.object_node_bits());
  l.sub_activity_node = static_cast<int>(m.sub_activity_node_bits());
  l.object_object = static_cast<int>(m.object_object_bits());
  l.object_sub_activity = static_cast<int>(m.object_sub_activity_bits());
  l.temporal_object = static_cast<int>(m.temporal_object_bits());
  l.temporal_sub_activity = static_cast<int>(m.temporal_sub_activity_bits());

  auto& s = r.segment;
  s.object_node = in.blocks(m.object_node(), n, "object_node");
  s.sub_activity_node = m.sub_activity_node().bits();
  const auto pairs = in.blocks(m.object_object(), n * n, "object_object");
  s.object_object.assign(n, std::vector<ds::SparseBits>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) s.object_object[i][j] = pairs[i * n + j];
  s.object_sub_activity = in.blocks(m.object_sub_activity(), n, "object_sub_activity");
  if (r.number == 1) {
    if (!m.temporal_object().empty() || !m.temporal_sub_activity().bits().empty())
      in.fail("the first segment of a video has temporal features");
  } else {
    ds::TemporalLink link;
    link.object = in.blocks(m.temporal_object(), n, "temporal_object");
    link.sub_activity = m.temporal_sub_activity().bits();
    r.link = std::move(link);
  }
  s.sub_activity = in.label(m.true_sub_activity(), ds::kNumSubActivities, "true_sub_activity");
  if (m.true_affordances().empty()) {
    s.affordances.assign(n, ds::kUnlabeled);   // ground truth unknown
  } else {
    if (m.true_affordances().size() != n)
      in.fail("true_affordances has " + std::to_string(m.true_affordances().size()) + " entries for " +
              std::to_string(n) + " objects");
    for (uint8_t a : m.true_affordances()) s.affordances.push_back(in.label(a, ds::kNumAffordances, "true affordance"));
  }
  return r;
}

afford_msgs::msg::LabelUpdate to_message(const st::Update& u,
                                         const std::vector<afford_msgs::msg::TemporalSegment>& segments,
                                         const std::vector<std::string>& object_types,
                                         const std::vector<double>& occlusion) {
  afford_msgs::msg::LabelUpdate m;
  const auto& trigger = segments.at(u.new_segment);
  m.header(trigger.header());
  m.video_id(u.video_id);
  m.segments_observed(static_cast<uint32_t>(u.segments_observed));
  m.new_segment(static_cast<uint32_t>(u.new_segment + 1));
  m.is_final(u.is_final);
  std::vector<afford_msgs::msg::SegmentLabels> out;
  for (const auto& r : u.segments) {
    afford_msgs::msg::SegmentLabels sl;
    const auto& ts = segments.at(r.segment);
    sl.header(ts.header());
    sl.segment(ts);
    sl.sub_activity(label_to_wire(r.sub_activity));
    sl.sub_activity_scores(r.sub_activity_scores);
    std::vector<afford_msgs::msg::ObjectAffordance> objects;
    for (std::size_t o = 0; o < r.affordances.size(); ++o) {
      afford_msgs::msg::ObjectAffordance oa;
      oa.track_id(static_cast<uint32_t>(o));
      if (o < object_types.size()) oa.object_type(object_types[o]);
      oa.affordance(label_to_wire(r.affordances[o]));
      if (o < r.affordance_scores.size()) oa.scores(r.affordance_scores[o]);
      objects.push_back(std::move(oa));
    }
    sl.objects(std::move(objects));
    out.push_back(std::move(sl));
  }
  m.segments(std::move(out));
  m.score(u.score);
  m.bound(u.bound);
  m.certified(u.certified);
  m.engine_status(u.status);
  m.inference_ms(u.inference_seconds * 1e3);
  m.occlusion(occlusion);
  return m;
}

}  // namespace afford_components
