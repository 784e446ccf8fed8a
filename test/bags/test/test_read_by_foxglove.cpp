// Bags we write, read by an independent reader: MCAP's TypeScript reference reader with
// Foxglove's ROS 2 .msg parser and CDR deserializer (test/bags/js/read_bag.mjs, run with node as a
// real process; sqlite3 files through SQLite compiled to WebAssembly) decodes every message of
// afford's bags from the definitions embedded in them; the test compares each decoded field with
// the value it published. Five types (flat, image bytes, fixed and two-dimensional arrays, nested
// sequences of nested types, an empty sequence), recorded by the Recorder from real Fast DDS
// participants into MCAP with no, lz4 and zstd chunks and into sqlite3.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/Skeleton.h>
#include <sensor_msgs/msg/Image.h>
#include <std_msgs/msg/String.h>
#include <vision_msgs/msg/Detection3DArray.h>

#include "afford_bag/mcap_layout.hpp"
#include "afford_bag_transport/recorder.hpp"
#include "afford_introspection/raw_endpoints.hpp"
#include "afford_introspection/tools.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/run_command.hpp"
#include "afford_test_support/temp_dir.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using namespace std::chrono_literals;
namespace bt = afford::bag_transport;

namespace {

constexpr int kDomain = 190;
constexpr int kMessages = 12;  // per topic
const bool kIdlPath = [] { return setenv("AFFORD_IDL_PATH", AFFORD_INTERFACES_DIR, 1) == 0; }();

// ---- what was published, as the leaves the reader prints: "path" -> value, in field order ----

// A leaf's expected value: the exact text the reader prints (integers, booleans, JSON strings) or
// a floating-point number (compared as a number: JavaScript prints the shortest round-trip form).
struct Leaf {
  std::string path, text;
  bool floating = false;
  double number = 0;
};
using Leaves = std::vector<Leaf>;

std::string json_string(const std::string& s) {  // JSON.stringify's escapes
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += static_cast<char>(c);
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += static_cast<char>(c);
  }
  return out + "\"";
}

struct Flat {
  Leaves leaves;
  void add(const std::string& p, const std::string& v) { leaves.push_back({p, json_string(v), false, 0}); }
  void add(const std::string& p, bool v) { leaves.push_back({p, v ? "true" : "false", false, 0}); }
  void add(const std::string& p, double v) { leaves.push_back({p, "", true, v}); }
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  void add(const std::string& p, T v) { leaves.push_back({p, std::to_string(+v), false, 0}); }
  template <class C, class F>
  void seq(const std::string& p, const C& c, F each) {
    add(p + ".size", c.size());
    for (std::size_t i = 0; i < c.size(); ++i) each(p + "[" + std::to_string(i) + "]", c[i]);
  }
  template <class C>
  void values(const std::string& p, const C& c) {
    seq(p, c, [&](const std::string& q, const auto& v) { add(q, v); });
  }
};

std::string dot(const std::string& prefix, const char* name) { return prefix.empty() ? name : prefix + "." + name; }

// Foxglove reads builtin_interfaces/Time as its `time` primitive: {sec, nsec}.
void flatten(Flat& f, const std::string& p, const std_msgs::msg::Header& h) {
  f.add(dot(p, "stamp.sec"), h.stamp().sec());
  f.add(dot(p, "stamp.nsec"), h.stamp().nanosec());
  f.add(dot(p, "frame_id"), h.frame_id());
}
void flatten(Flat& f, const std::string& p, const geometry_msgs::msg::Point& v) {
  f.add(dot(p, "x"), v.x()), f.add(dot(p, "y"), v.y()), f.add(dot(p, "z"), v.z());
}
void flatten(Flat& f, const std::string& p, const geometry_msgs::msg::Vector3& v) {
  f.add(dot(p, "x"), v.x()), f.add(dot(p, "y"), v.y()), f.add(dot(p, "z"), v.z());
}
void flatten(Flat& f, const std::string& p, const geometry_msgs::msg::Pose& v) {
  flatten(f, dot(p, "position"), v.position());
  const auto& q = v.orientation();
  f.add(dot(p, "orientation.x"), q.x()), f.add(dot(p, "orientation.y"), q.y());
  f.add(dot(p, "orientation.z"), q.z()), f.add(dot(p, "orientation.w"), q.w());
}

void flatten(Flat& f, const std_msgs::msg::String& m) { f.add("data", m.data()); }

void flatten(Flat& f, const sensor_msgs::msg::Image& m) {
  flatten(f, "header", m.header());
  f.add("height", m.height()), f.add("width", m.width()), f.add("encoding", m.encoding());
  f.add("is_bigendian", m.is_bigendian()), f.add("step", m.step());
  f.values("data", m.data());
}

void flatten(Flat& f, const afford_msgs::msg::Skeleton& m) {
  flatten(f, "header", m.header());
  f.add("video_id", m.video_id()), f.add("frame", m.frame());
  f.seq("position", m.position(), [&](const std::string& q, const auto& v) { flatten(f, q, v); });
  f.values("position_confidence", m.position_confidence());
  // double orientation[11][9]: .msg has no two-dimensional arrays, so float64[99], row-major
  // (the CDR layout of the IDL array).
  std::vector<double> rows;
  for (const auto& row : m.orientation()) rows.insert(rows.end(), row.begin(), row.end());
  f.values("orientation", rows);
  f.values("orientation_confidence", m.orientation_confidence());
}

void flatten(Flat& f, const std::string& p, const afford_msgs::msg::SegmentLabels& s) {
  flatten(f, dot(p, "header"), s.header());
  const auto& t = s.segment();
  flatten(f, dot(p, "segment.header"), t.header());
  f.add(dot(p, "segment.video_id"), t.video_id()), f.add(dot(p, "segment.segmentation"), t.segmentation());
  f.add(dot(p, "segment.index"), t.index()), f.add(dot(p, "segment.start_frame"), t.start_frame());
  f.add(dot(p, "segment.end_frame"), t.end_frame());
  f.values(dot(p, "segment.sampled_frames"), t.sampled_frames());
  f.add(dot(p, "segment.last_in_video"), t.last_in_video());
  f.add(dot(p, "sub_activity"), s.sub_activity());
  f.values(dot(p, "sub_activity_scores"), s.sub_activity_scores());
  f.seq(dot(p, "objects"), s.objects(), [&](const std::string& q, const afford_msgs::msg::ObjectAffordance& o) {
    f.add(q + ".track_id", o.track_id()), f.add(q + ".object_type", o.object_type());
    f.add(q + ".affordance", o.affordance()), f.values(q + ".scores", o.scores());
  });
}

void flatten(Flat& f, const afford_msgs::msg::LabelUpdate& m) {
  flatten(f, "header", m.header());
  f.add("video_id", m.video_id()), f.add("segments_observed", m.segments_observed());
  f.add("new_segment", m.new_segment()), f.add("is_final", m.is_final());
  f.seq("segments", m.segments(), [&](const std::string& q, const auto& s) { flatten(f, q, s); });
  f.add("score", m.score()), f.add("bound", m.bound()), f.add("certified", m.certified());
  f.add("engine_status", m.engine_status()), f.add("inference_ms", m.inference_ms());
  f.add("latency_ms", m.latency_ms()), f.values("occlusion", m.occlusion());
}

void flatten(Flat& f, const vision_msgs::msg::Detection3DArray& m) {
  flatten(f, "header", m.header());
  f.seq("detections", m.detections(), [&](const std::string& d, const vision_msgs::msg::Detection3D& det) {
    flatten(f, d + ".header", det.header());
    f.seq(d + ".results", det.results(), [&](const std::string& r, const vision_msgs::msg::ObjectHypothesisWithPose& h) {
      f.add(r + ".hypothesis.class_id", h.hypothesis().class_id()), f.add(r + ".hypothesis.score", h.hypothesis().score());
      flatten(f, r + ".pose.pose", h.pose().pose());
      f.values(r + ".pose.covariance", h.pose().covariance());
    });
    flatten(f, d + ".bbox.center", det.bbox().center());
    flatten(f, d + ".bbox.size", det.bbox().size());
    f.add(d + ".id", det.id());
  });
}

template <class M>
Leaves leaves_of(const M& m) {
  Flat f;
  flatten(f, m);
  return f.leaves;
}

// ---- the published messages: every field set, from the index i ----

std_msgs::msg::Header header(int i, const std::string& frame) {
  std_msgs::msg::Header h;
  h.stamp().sec(1'700'000'000 + i);
  h.stamp().nanosec(static_cast<uint32_t>(i * 1'000'003 + 7));
  h.frame_id(frame);
  return h;
}

std_msgs::msg::String text(int i) {
  std_msgs::msg::String s;
  s.data("message " + std::to_string(i) + ": \"quoted\", back\\slash, tab\t, new\nline, caf\xc3\xa9");
  return s;
}

sensor_msgs::msg::Image image(int i) {
  sensor_msgs::msg::Image m;
  m.header(header(i, "camera_" + std::to_string(i)));
  m.height(3), m.width(4), m.encoding("rgb8"), m.is_bigendian(i % 2), m.step(12);
  std::vector<uint8_t> data(36);
  for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<uint8_t>(i * 37 + k * 11);
  m.data(data);
  return m;
}

afford_msgs::msg::Skeleton skeleton(int i) {
  afford_msgs::msg::Skeleton m;
  m.header(header(i, "kinect"));
  m.video_id("0510175411"), m.frame(static_cast<uint32_t>(i + 1));
  for (int j = 0; j < 15; ++j) {
    m.position()[j].x(j * 10.5 + i), m.position()[j].y(-j * 0.25 - 1e-9 * i), m.position()[j].z(1e-3 * i + j);
    m.position_confidence()[j] = (i + j) % 3 * 0.5;
  }
  for (int r = 0; r < 11; ++r) {
    for (int c = 0; c < 9; ++c) m.orientation()[r][c] = std::sin(r * 9 + c + 0.1 * i);
    m.orientation_confidence()[r] = r % 2;
  }
  return m;
}

afford_msgs::msg::LabelUpdate label_update(int i) {
  afford_msgs::msg::LabelUpdate m;
  m.header(header(i, "labeling"));
  m.video_id("1204142227"), m.segments_observed(static_cast<uint32_t>(i)), m.new_segment(static_cast<uint32_t>(i + 1));
  m.is_final(i == kMessages - 1);
  for (int s = 0; s < i % 3 + 1; ++s) {
    afford_msgs::msg::SegmentLabels l;
    l.header(header(i * 10 + s, "segment"));
    l.segment().header(header(i * 10 + s, "segment"));
    l.segment().video_id("1204142227"), l.segment().segmentation("uniform_20");
    l.segment().index(static_cast<uint32_t>(s + 1)), l.segment().start_frame(static_cast<uint32_t>(20 * s + 1));
    l.segment().end_frame(static_cast<uint32_t>(20 * s + 20));
    for (int k = 0; k < s + 2; ++k) l.segment().sampled_frames().push_back(static_cast<uint32_t>(20 * s + 1 + 5 * k));
    l.segment().last_in_video(s == i % 3);
    l.sub_activity(static_cast<uint8_t>((i + s) % 10));
    for (int k = 0; k < 10; ++k) l.sub_activity_scores().push_back(-1.0 / (k + 1) + i * 1e-3);
    for (int o = 0; o < s; ++o) {
      afford_msgs::msg::ObjectAffordance a;
      a.track_id(static_cast<uint32_t>(o + 1)), a.object_type(o ? "bowl" : "cup"), a.affordance(static_cast<uint8_t>(o + s));
      a.scores({0.25 * o, -2.5e-10, 1e300});
      l.objects().push_back(a);
    }
    m.segments().push_back(l);
  }
  m.score(12.75 + i), m.bound(13.0 + i / 3.0), m.certified(i % 2), m.engine_status(i % 2 ? "optimal" : "gap 0.25");
  m.inference_ms(0.1 * i), m.latency_ms(1.0 / 3 + i);
  if (i % 2) m.occlusion({0.0, 0.5, 1.0});  // even i: an empty sequence
  return m;
}

vision_msgs::msg::Detection3DArray detections(int i) {
  vision_msgs::msg::Detection3DArray m;
  m.header(header(i, "camera_depth"));
  for (int d = 0; d < i % 3; ++d) {  // 0, 1 or 2 detections
    vision_msgs::msg::Detection3D det;
    det.header(header(i, "camera_depth"));
    for (int r = 0; r < d + 1; ++r) {
      vision_msgs::msg::ObjectHypothesisWithPose h;
      h.hypothesis().class_id(r ? "bowl" : "microwave"), h.hypothesis().score(0.9 - 0.1 * r);
      h.pose().pose().position().x(0.5 * i), h.pose().pose().position().y(-0.25 * d), h.pose().pose().position().z(r);
      h.pose().pose().orientation().w(1.0), h.pose().pose().orientation().z(1e-5 * i);
      for (int k = 0; k < 36; ++k) h.pose().covariance()[k] = k % 7 == 0 ? 0.01 * (i + 1) : 0.0;
      det.results().push_back(h);
    }
    det.bbox().center().position().x(1.5 + d), det.bbox().center().orientation().w(1.0);
    det.bbox().size().x(0.1), det.bbox().size().y(0.2 + i), det.bbox().size().z(0.3);
    det.id("track_" + std::to_string(i * 10 + d));
    m.detections().push_back(det);
  }
  return m;
}

// ---- what the reader printed ----

struct Decoded {
  std::string log_time;
  std::vector<std::pair<std::string, std::string>> leaves;  // path, value as printed
};
using ByTopic = std::map<std::string, std::vector<Decoded>>;

ByTopic parse_flat(const std::string& out) {
  ByTopic by_topic;
  std::vector<Decoded>* current = nullptr;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    if (a == std::string::npos || b == std::string::npos) throw std::runtime_error("reader line without two tabs: " + line);
    const std::string first = line.substr(0, a), second = line.substr(a + 1, b - a - 1), third = line.substr(b + 1);
    if (first == "#") {
      current = &by_topic[second];
      current->push_back({third, {}});
    } else {
      if (!current) throw std::runtime_error("reader printed a field before any message: " + line);
      current->back().leaves.emplace_back(second, third);
    }
  }
  return by_topic;
}

bool same(const Leaf& want, const std::string& got) {
  if (!want.floating) return got == want.text;
  char* end = nullptr;
  const double v = std::strtod(got.c_str(), &end);
  return end != got.c_str() && *end == '\0' && v == want.number;
}

std::string shown(const Leaf& l) {
  if (!l.floating) return l.text;
  std::ostringstream os;
  os.precision(17);
  os << l.number;
  return os.str();
}

// Every difference between what was published on `topic` (in order) and what the reader decoded.
std::vector<std::string> differences(const std::string& topic, const std::vector<Leaves>& published,
                                     const ByTopic& decoded) {
  std::vector<std::string> out;
  const auto it = decoded.find(topic);
  const std::size_t got_n = it == decoded.end() ? 0 : it->second.size();
  if (got_n != published.size())
    out.push_back(topic + ": " + std::to_string(got_n) + " messages decoded, " + std::to_string(published.size()) + " published");
  for (std::size_t i = 0; i < std::min(got_n, published.size()); ++i) {
    const auto& want = published[i];
    const auto& got = it->second[i].leaves;
    const std::string where = topic + " message " + std::to_string(i) + ": ";
    if (got.size() != want.size())
      out.push_back(where + std::to_string(got.size()) + " fields decoded, " + std::to_string(want.size()) + " published");
    for (std::size_t k = 0; k < std::min(got.size(), want.size()); ++k) {
      if (got[k].first != want[k].path) {
        out.push_back(where + "field " + std::to_string(k) + " is " + got[k].first + ", published " + want[k].path);
        break;  // the rest is shifted
      }
      if (!same(want[k], got[k].second))
        out.push_back(where + want[k].path + " = " + got[k].second + ", published " + shown(want[k]));
    }
  }
  return out;
}

// Why the reader cannot run here, or "".
std::string reader_missing() {
  if (afford::testing::run_command("command -v node").code != 0)
    return "node is not installed (tools/setup.sh installs nodejs and npm)";
  if (!std::filesystem::exists(std::filesystem::path(READ_BAG_DIR) / "node_modules" / "@mcap" / "core"))
    return std::string("the reader's packages are not installed: run tools/setup.sh (npm ci in ") + READ_BAG_DIR + ")";
  return "";
}

}  // namespace

TEST(ReadByFoxglove, EveryMessageOfOurBagsDecodesToWhatWasPublished) {
  if (const auto why = reader_missing(); !why.empty()) GTEST_SKIP() << why;
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  afford::testing::TempDir tmp("afford_foxglove");

  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "foxglove_source");
  const QoS qos = QoS(100).reliable();
  const std::string t_text = unique_topic("text"), t_image = unique_topic("image"), t_skeleton = unique_topic("skeleton"),
                    t_labels = unique_topic("labels"), t_detections = unique_topic("detections");
  auto p_text = node->create_publisher<std_msgs::msg::String>(t_text, qos);
  auto p_image = node->create_publisher<sensor_msgs::msg::Image>(t_image, qos);
  auto p_skeleton = node->create_publisher<afford_msgs::msg::Skeleton>(t_skeleton, qos);
  auto p_labels = node->create_publisher<afford_msgs::msg::LabelUpdate>(t_labels, qos);
  auto p_detections = node->create_publisher<vision_msgs::msg::Detection3DArray>(t_detections, qos);
  const std::vector<std::string> topics{t_text, t_image, t_skeleton, t_labels, t_detections};

  // One recorder (own participant) per storage, all recording the same publications: MCAP with
  // each chunk compression (small chunks, so each bag has several and the reader merges them) and
  // sqlite3 (schema 4: the definitions embedded in message_definitions).
  struct Storage {
    std::string name, id, compression, extension;
  };
  const std::vector<Storage> storages{{"mcap_none", "mcap", "", ".mcap"}, {"mcap_lz4", "mcap", "lz4", ".mcap"},
                                      {"mcap_zstd", "mcap", "zstd", ".mcap"}, {"sqlite3", "sqlite3", "", ".db3"}};
  std::deque<afford::introspection::Session> sessions;  // a Recorder keeps a reference to its session
  std::vector<std::unique_ptr<bt::Recorder>> recorders;
  for (const auto& s : storages) {
    sessions.push_back(afford::introspection::open_session(0ms));
    bt::RecordOptions o;
    o.uri = tmp / s.name;
    o.storage.storage_id = s.id;
    o.storage.compression = s.compression;
    o.storage.chunk_size = 4096;
    o.topics = topics;
    recorders.push_back(std::make_unique<bt::Recorder>(sessions.back(), o));
    recorders.back()->start();
  }
  for (auto& r : recorders) ASSERT_TRUE(wait_until([&] { return r->recorded_topics().size() == topics.size(); }, 20s));
  const std::size_t n = storages.size();
  ASSERT_TRUE(wait_until([&] {
    return p_text->subscription_count() == n && p_image->subscription_count() == n && p_skeleton->subscription_count() == n &&
           p_labels->subscription_count() == n && p_detections->subscription_count() == n;
  }, 20s)) << "the recorders did not all subscribe";

  std::map<std::string, std::vector<Leaves>> published;
  for (int i = 0; i < kMessages; ++i) {
    p_text->publish(text(i)), published[t_text].push_back(leaves_of(text(i)));
    p_image->publish(image(i)), published[t_image].push_back(leaves_of(image(i)));
    p_skeleton->publish(skeleton(i)), published[t_skeleton].push_back(leaves_of(skeleton(i)));
    p_labels->publish(label_update(i)), published[t_labels].push_back(leaves_of(label_update(i)));
    p_detections->publish(detections(i)), published[t_detections].push_back(leaves_of(detections(i)));
    std::this_thread::sleep_for(5ms);
  }
  const std::uint64_t total = kMessages * topics.size();
  for (auto& r : recorders) {
    ASSERT_TRUE(wait_until([&] { return r->stats().messages == total; }, 20s)) << r->stats().messages << " of " << total;
    r->stop();
    EXPECT_TRUE(r->stats().problems.empty());
  }

  for (const auto& s : storages) {
    const auto file = tmp / s.name / (s.name + "_0" + s.extension);
    SCOPED_TRACE(file.string());
    ASSERT_TRUE(std::filesystem::exists(file));
    if (s.id == "mcap") {
      EXPECT_GT(afford::bag::inspect_mcap(file).chunk_count, 3) << "the reader should merge several chunks";
    }
    const auto out = tmp / (s.name + ".txt");
    const auto run = afford::testing::run_command("node " + std::string(READ_BAG_DIR) + "/read_bag.mjs --flat " +
                                                  file.string() + " > " + out.string());
    ASSERT_EQ(run.code, 0) << "the independent reader refused " << file << ": " << run.out;
    std::ifstream in(out);
    const ByTopic decoded = parse_flat(std::string(std::istreambuf_iterator<char>(in), {}));
    std::size_t count = 0;
    for (const auto& [topic, messages] : decoded) count += messages.size();
    EXPECT_EQ(count, total);
    for (const auto& topic : topics)
      for (const auto& d : differences(topic, published[topic], decoded)) ADD_FAILURE() << d;

    if (s.compression == "zstd") {
      // The comparison can fail: one changed published value is named, a missing message counted.
      auto wrong = published[t_labels];
      Leaf* changed = nullptr;
      for (auto& l : wrong[4])
        if (l.path == "segments[1].objects[0].scores[2]") changed = &l;
      ASSERT_NE(changed, nullptr);
      changed->number = 1e299;
      const auto found = differences(t_labels, wrong, decoded);
      ASSERT_EQ(found.size(), 1u);
      EXPECT_NE(found[0].find("message 4: segments[1].objects[0].scores[2] = 1e+300, published 1"), std::string::npos)
          << found[0];
      wrong.pop_back();
      EXPECT_FALSE(differences(t_labels, wrong, decoded).empty());
    }
  }
}

// Every message type of the interface packages: the definition afford embeds in bags (made from
// the IDL) parses with Foxglove's .msg parser, names only types it defines, and decodes a message
// of the type (every field at its default, encoded by afford). A broken definition is refused.
TEST(ReadByFoxglove, EveryInterfaceTypesDefinitionParses) {
  if (const auto why = reader_missing(); !why.empty()) GTEST_SKIP() << why;
  afford::testing::TempDir tmp("afford_foxglove_definitions");
  std::vector<std::string> types;
  std::string files;
  for (const auto& package : std::filesystem::directory_iterator(AFFORD_INTERFACES_DIR)) {
    if (!std::filesystem::is_directory(package.path() / "msg")) continue;
    for (const auto& idl : std::filesystem::directory_iterator(package.path() / "msg")) {
      if (idl.path().extension() != ".idl") continue;
      const std::string pkg = package.path().filename().string(), name = idl.path().stem().string();
      types.push_back(pkg + "/msg/" + name);
      const auto base = tmp / (pkg + ".msg." + name);
      std::ofstream(base.string() + ".msg") << afford::introspection::ros2msg_definition(types.back());
      const auto cdr = afford::introspection::encode_message(types.back(), "{}");
      std::ofstream(base.string() + ".cdr", std::ios::binary).write(reinterpret_cast<const char*>(cdr.data()), cdr.size());
      files += " " + base.string() + ".msg";
    }
  }
  ASSERT_GT(types.size(), 50u) << "the interface packages were not found in " << AFFORD_INTERFACES_DIR;
  tmp.write("broken.msg.Undefined.msg", "int32 a\nafford_msgs/NoSuchType b\n");

  const auto run = afford::testing::run_command("node " + std::string(READ_BAG_DIR) + "/parse_definitions.mjs" + files +
                                                " " + (tmp / "broken.msg.Undefined.msg").string());
  std::map<std::string, std::string> verdict;  // type -> "ok" or the reader's reason
  std::istringstream in(run.out);
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find('\t');
    if (a == std::string::npos) continue;
    const auto b = line.find('\t', a + 1);
    verdict[line.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1)] =
        line.substr(0, a) == "ok" ? "ok" : line.substr(b == std::string::npos ? a + 1 : b + 1);
  }
  EXPECT_EQ(run.code, 1) << run.out;  // the broken one
  for (const auto& t : types) {
    const auto it = verdict.find(t);
    if (it == verdict.end()) ADD_FAILURE() << t << ": no verdict from the reader\n" << run.out;
    else EXPECT_EQ(it->second, "ok") << t << ":\n" << afford::introspection::ros2msg_definition(t);
  }
  ASSERT_TRUE(verdict.count("broken/msg/Undefined"));
  EXPECT_NE(verdict["broken/msg/Undefined"].find("NoSuchType"), std::string::npos) << verdict["broken/msg/Undefined"];
  std::cout << types.size() << " message types' definitions parsed and decoded by the independent reader\n";
}
