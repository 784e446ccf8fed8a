#include "afford_streaming/segment_check.hpp"

namespace afford::streaming {

const char* to_string(Problem p) {
  switch (p) {
    case Problem::LayoutMismatch: return "layout mismatch";
    case Problem::Malformed: return "malformed";
    case Problem::OutOfOrder: return "out of order";
    case Problem::Duplicate: return "duplicate";
    case Problem::UnknownVideo: return "unknown video";
  }
  return "?";
}

StreamError::StreamError(Problem problem, std::string video, int segment, const std::string& what)
    : std::runtime_error("video " + video + (segment > 0 ? " segment " + std::to_string(segment) : "") +
                         ": " + to_string(problem) + ": " + what),
      problem_(problem), video_(std::move(video)), segment_(segment) {}

namespace {

struct Checker {
  const std::string& video;
  int segment;
  void fail(const std::string& what) const { throw StreamError(Problem::Malformed, video, segment, what); }

  void bits(const dataset::SparseBits& b, int size, const std::string& block) const {
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b[i] >= size)
        fail(block + " has bit " + std::to_string(b[i]) + ", the block has " + std::to_string(size) + " bits");
      if (i > 0 && b[i] <= b[i - 1]) fail(block + " bits are not ascending and unique");
    }
  }
  void count(std::size_t got, int expected, const std::string& what) const {
    if (got != static_cast<std::size_t>(expected))
      fail(what + ": " + std::to_string(got) + " entries, expected " + std::to_string(expected));
  }
};

}  // namespace

void check_segment(const dataset::Segment& s, const std::optional<dataset::TemporalLink>& link,
                   bool first, int n, const dataset::FeatureLayout& l, const std::string& video,
                   int number) {
  const Checker c{video, number};
  if (n < 1 || n > l.max_objects)
    throw StreamError(Problem::LayoutMismatch, video, number,
                      std::to_string(n) + " objects, the model has " + std::to_string(l.max_objects) +
                          " object slots");
  c.count(s.object_node.size(), n, "object node blocks");
  c.count(s.object_sub_activity.size(), n, "object-sub-activity blocks");
  c.count(s.affordances.size(), n, "true affordances");
  c.count(s.object_object.size(), n, "object-object rows");
  for (int o = 0; o < n; ++o) {
    const std::string obj = " of object " + std::to_string(o + 1);
    c.bits(s.object_node[o], l.object_node, "object node block" + obj);
    c.bits(s.object_sub_activity[o], l.object_sub_activity, "object-sub-activity block" + obj);
    c.count(s.object_object[o].size(), n, "object-object row" + obj);
    for (int p = 0; p < n; ++p) {
      const std::string pair = "object-object block (" + std::to_string(o + 1) + "," + std::to_string(p + 1) + ")";
      if (o == p && !s.object_object[o][p].empty()) c.fail(pair + " is on the diagonal and must be empty");
      c.bits(s.object_object[o][p], l.object_object, pair);
    }
  }
  c.bits(s.sub_activity_node, l.sub_activity_node, "sub-activity node block");
  if (first && link) c.fail("the first segment of a video has temporal features");
  if (!first && !link) c.fail("no temporal features from the previous segment");
  if (link) {
    c.count(link->object.size(), n, "temporal object blocks");
    for (int o = 0; o < n; ++o)
      c.bits(link->object[o], l.temporal_object, "temporal object block of object " + std::to_string(o + 1));
    c.bits(link->sub_activity, l.temporal_sub_activity, "temporal sub-activity block");
  }
}

}  // namespace afford::streaming
