// The authors' learner input files (text_format.hpp states the format), both ways. Writing is
// dense (every index with its 0/1 value, as format_svm_seg.pl does); reading accepts dense or
// sparse lines, objects in any order (the original's Perl hash order), matched by objId. Every
// check names the file, video and line.
#include "afford_dataset/text_format.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "afford_dataset/error.hpp"
#include "afford_files/atomic_write.hpp"
#include "afford_dataset/labels.hpp"

namespace afford::dataset {
namespace fs = std::filesystem;
namespace {

// ---------------------------------------------------------------- writing

void append_dense(std::string& out, const SparseBits& bits, int size) {
  std::size_t k = 0;
  char buf[16];
  for (int i = 0; i < size; ++i) {
    const bool one = k < bits.size() && bits[k] == i;
    if (one) ++k;
    const int len = std::snprintf(buf, sizeof buf, " %d:%d", i + 1, one ? 1 : 0);
    out.append(buf, static_cast<std::size_t>(len));
  }
  out += '\n';
}

std::string label_text(int label) { return std::to_string(label == kUnlabeled ? -1 : label + 1); }

void write_file(const fs::path& p, const std::string& text) {
  try {
    files::write_file_atomically(p, text);
  } catch (const files::FileWriteError& e) {
    throw Error(p.string(), "", "cannot write the file: " + e.reason());
  }
}

fs::path segment_path(const fs::path& data, const std::string& id, std::size_t s) {
  return data / (id + "_" + std::to_string(s + 1) + ".txt");
}
fs::path temporal_path(const fs::path& data, const std::string& id, std::size_t s) {
  return data / (id + "_" + std::to_string(s + 1) + "_" + std::to_string(s + 2) + ".txt");
}

void check_sizes(const Video& v, const fs::path& dir) {
  const auto n = static_cast<std::size_t>(v.num_objects);
  for (const auto& s : v.segments)
    if (s.object_node.size() != n || s.object_sub_activity.size() != n ||
        s.affordances.size() != n || s.object_object.size() != n)
      throw Error(dir.string(), v.id, "per-object vectors are not sized num_objects");
  for (const auto& t : v.temporal)
    if (t.object.size() != n) throw Error(dir.string(), v.id, "temporal object vector not sized num_objects");
  if (!v.segments.empty() && v.temporal.size() != v.segments.size() - 1)
    throw Error(dir.string(), v.id, "temporal links do not match the segments");
}

// ---------------------------------------------------------------- reading

struct Line {
  std::vector<long> head;  // the integers before the first k:v token
  SparseBits bits;
};

struct FileReader {
  std::string file, video;
  std::string text;
  std::size_t pos = 0;
  int line_no = 0;

  FileReader(const fs::path& p, std::string vid) : file(p.string()), video(std::move(vid)) {
    std::ifstream in(p, std::ios::binary);
    if (!in) fail("cannot open the file");
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(file, video, (line_no ? "line " + std::to_string(line_no) + ": " : "") + problem);
  }

  bool next_line(std::string_view& out) {
    while (pos < text.size()) {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      std::string_view l(text.data() + pos, end - pos);
      pos = end + 1;
      ++line_no;
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      if (l.find_first_not_of(" \t") != std::string_view::npos) { out = l; return true; }
    }
    return false;
  }

  std::string_view must_line(const std::string& what) {
    std::string_view l;
    if (!next_line(l)) { line_no = 0; fail("file ends before " + what); }
    return l;
  }

  // "a b c 1:0 2:1 ..." -> head {a,b,c}, bits {1} (0-based); `size` bounds the indices.
  Line parse(std::string_view l, std::size_t head_count, int size, const std::string& what) {
    Line out;
    const char* p = l.data();
    const char* end = l.data() + l.size();
    int last = 0;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      if (p == end) break;
      char* q = nullptr;
      const long a = std::strtol(p, &q, 10);
      if (q == p) fail(what + ": '" + std::string(p, std::min<std::ptrdiff_t>(end - p, 12)) + "' is not a number");
      p = q;
      if (p < end && *p == ':') {
        if (out.head.size() != head_count)
          fail(what + ": " + std::to_string(out.head.size()) + " label/id fields, expected " + std::to_string(head_count));
        ++p;
        const long b = std::strtol(p, &q, 10);
        if (q == p) fail(what + ": feature " + std::to_string(a) + " has no value");
        p = q;
        if (a < 1 || a > size) fail(what + ": feature index " + std::to_string(a) + " outside 1.." + std::to_string(size));
        if (a <= last) fail(what + ": feature indices not ascending at " + std::to_string(a));
        last = static_cast<int>(a);
        if (b == 1) out.bits.push_back(static_cast<std::uint16_t>(a - 1));
        else if (b != 0) fail(what + ": feature " + std::to_string(a) + " is " + std::to_string(b) + ", not 0 or 1");
      } else {
        if (last) fail(what + ": a plain number after the features");
        out.head.push_back(a);
      }
      if (p < end && *p != ' ' && *p != '\t') fail(what + ": unexpected character '" + std::string(1, *p) + "'");
    }
    if (out.head.size() != head_count)
      fail(what + ": " + std::to_string(out.head.size()) + " label/id fields, expected " + std::to_string(head_count));
    return out;
  }

  void expect_end() {
    std::string_view l;
    if (next_line(l)) fail("unexpected extra line");
  }
};

int label_from(const FileReader& r, long v, int count, const std::string& what) {
  if (v == -1) return kUnlabeled;
  if (v < 1 || v > count) r.fail(what + " label " + std::to_string(v) + " is not -1 or 1.." + std::to_string(count));
  return static_cast<int>(v) - 1;
}

int object_from(const FileReader& r, long id, int n, const std::string& what) {
  if (id < 1 || id > n) r.fail(what + ": object id " + std::to_string(id) + " outside 1.." + std::to_string(n));
  return static_cast<int>(id) - 1;
}

Segment read_segment(const fs::path& p, const std::string& video, std::size_t expected_seg,
                     const FeatureLayout& L, int& n_objects) {
  FileReader r(p, video);
  const Line h = r.parse(r.must_line("the header"), 6, 0, "header \"N1 E1 E2 12 10 seg\"");
  const long n = h.head[0];
  if (n < 0 || n > L.max_objects) r.fail("header: N1 = " + std::to_string(n) + " objects, expected 0.." + std::to_string(L.max_objects));
  if (h.head[1] != n * (n - 1)) r.fail("header: E1 = " + std::to_string(h.head[1]) + ", expected N1(N1-1) = " + std::to_string(n * (n - 1)));
  if (h.head[2] != n) r.fail("header: E2 = " + std::to_string(h.head[2]) + ", expected N1 = " + std::to_string(n));
  if (h.head[3] != kNumAffordances || h.head[4] != kNumSubActivities)
    r.fail("header: label counts " + std::to_string(h.head[3]) + " " + std::to_string(h.head[4]) + ", expected 12 10");
  if (h.head[5] != static_cast<long>(expected_seg))
    r.fail("header: segment number " + std::to_string(h.head[5]) + ", expected " + std::to_string(expected_seg) + " (its place in the video file)");
  if (n_objects >= 0 && n != n_objects)
    r.fail("header: " + std::to_string(n) + " objects, the video's earlier segments have " + std::to_string(n_objects));
  n_objects = static_cast<int>(n);
  const int N = static_cast<int>(n);
  Segment s;
  s.object_node.resize(N);
  s.object_sub_activity.resize(N);
  s.object_object.assign(N, std::vector<SparseBits>(N));
  s.affordances.assign(N, kUnlabeled);
  std::vector<bool> seen(N, false);
  for (int k = 0; k < N; ++k) {
    Line l = r.parse(r.must_line("object node line " + std::to_string(k + 1)), 2, L.object_node, "object node");
    const int o = object_from(r, l.head[1], N, "object node");
    if (seen[o]) r.fail("object node: object " + std::to_string(o + 1) + " appears twice");
    seen[o] = true;
    s.affordances[o] = label_from(r, l.head[0], kNumAffordances, "affordance");
    s.object_node[o] = std::move(l.bits);
  }
  {
    Line l = r.parse(r.must_line("the sub-activity line"), 2, L.sub_activity_node, "sub-activity node");
    if (l.head[1] != 1) r.fail("sub-activity node: second field is " + std::to_string(l.head[1]) + ", expected 1");
    s.sub_activity = label_from(r, l.head[0], kNumSubActivities, "sub-activity");
    s.sub_activity_node = std::move(l.bits);
  }
  std::vector<std::vector<bool>> pair_seen(N, std::vector<bool>(N, false));
  for (int e = 0; e < N * (N - 1); ++e) {
    Line l = r.parse(r.must_line("object-object line " + std::to_string(e + 1)), 4, L.object_object, "object-object edge");
    const int i = object_from(r, l.head[2], N, "object-object edge");
    const int j = object_from(r, l.head[3], N, "object-object edge");
    if (i == j || pair_seen[i][j]) r.fail("object-object edge " + std::to_string(i + 1) + "," + std::to_string(j + 1) + " repeated or self");
    pair_seen[i][j] = true;
    if (label_from(r, l.head[0], kNumAffordances, "affordance") != s.affordances[i] ||
        label_from(r, l.head[1], kNumAffordances, "affordance") != s.affordances[j])
      r.fail("object-object edge: labels differ from the object node lines");
    s.object_object[i][j] = std::move(l.bits);
  }
  std::vector<bool> os_seen(N, false);
  for (int k = 0; k < N; ++k) {
    Line l = r.parse(r.must_line("object-sub-activity line " + std::to_string(k + 1)), 3, L.object_sub_activity, "object-sub-activity edge");
    const int o = object_from(r, l.head[2], N, "object-sub-activity edge");
    if (os_seen[o]) r.fail("object-sub-activity edge: object " + std::to_string(o + 1) + " appears twice");
    os_seen[o] = true;
    if (label_from(r, l.head[0], kNumAffordances, "affordance") != s.affordances[o] ||
        label_from(r, l.head[1], kNumSubActivities, "sub-activity") != s.sub_activity)
      r.fail("object-sub-activity edge: labels differ from the node lines");
    s.object_sub_activity[o] = std::move(l.bits);
  }
  r.expect_end();
  return s;
}

TemporalLink read_temporal(const fs::path& p, const std::string& video, std::size_t s1,
                           const FeatureLayout& L, const Segment& a, const Segment& b, int n) {
  FileReader r(p, video);
  const Line h = r.parse(r.must_line("the header"), 4, 0, "header \"N1 1 s1 s2\"");
  if (h.head[0] != n) r.fail("header: " + std::to_string(h.head[0]) + " objects, the segments have " + std::to_string(n));
  if (h.head[1] != 1) r.fail("header: second field is " + std::to_string(h.head[1]) + ", expected 1");
  if (h.head[2] != static_cast<long>(s1) || h.head[3] != static_cast<long>(s1 + 1))
    r.fail("header: segments " + std::to_string(h.head[2]) + " " + std::to_string(h.head[3]) + ", expected " +
           std::to_string(s1) + " " + std::to_string(s1 + 1) + " (its place in the video file)");
  TemporalLink t;
  t.object.resize(n);
  std::vector<bool> seen(n, false);
  for (int k = 0; k < n; ++k) {
    Line l = r.parse(r.must_line("temporal object line " + std::to_string(k + 1)), 3, L.temporal_object, "temporal object edge");
    const int o = object_from(r, l.head[2], n, "temporal object edge");
    if (seen[o]) r.fail("temporal object edge: object " + std::to_string(o + 1) + " appears twice");
    seen[o] = true;
    if (label_from(r, l.head[0], kNumAffordances, "affordance") != a.affordances[o] ||
        label_from(r, l.head[1], kNumAffordances, "affordance") != b.affordances[o])
      r.fail("temporal object edge: labels differ from the segment files");
    t.object[o] = std::move(l.bits);
  }
  Line l = r.parse(r.must_line("the temporal sub-activity line"), 3, L.temporal_sub_activity, "temporal sub-activity edge");
  if (l.head[2] != 1) r.fail("temporal sub-activity edge: third field is " + std::to_string(l.head[2]) + ", expected 1");
  if (label_from(r, l.head[0], kNumSubActivities, "sub-activity") != a.sub_activity ||
      label_from(r, l.head[1], kNumSubActivities, "sub-activity") != b.sub_activity)
    r.fail("temporal sub-activity edge: labels differ from the segment files");
  t.sub_activity = std::move(l.bits);
  r.expect_end();
  return t;
}

// A path named inside `naming_file`: as written, else relative to it, else its file name beside
// it, in a segments/ or data/ folder beside it or beside its folder (original lists hold absolute
// paths of the machine that wrote them).
fs::path resolve(const std::string& written, const fs::path& naming_file) {
  const fs::path w(written);
  const fs::path base = naming_file.parent_path();
  const std::vector<fs::path> candidates = {
      w, base / w, base.parent_path() / w, base / w.filename(),
      base / "segments" / w.filename(), base / "data" / w.filename(),
      base.parent_path() / "data" / w.filename(), base.parent_path() / w.filename()};
  for (const auto& c : candidates) {
    if (c.is_relative() && c == w && !base.empty()) continue;  // relative: only against base
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c;
  }
  return {};
}

bool looks_like_video_file(const fs::path& p) {
  std::ifstream in(p);
  std::string first;
  if (!std::getline(in, first)) return false;
  std::istringstream ss(first);
  long s = -1, t = -1;
  std::string rest;
  return static_cast<bool>(ss >> s >> t) && !(ss >> rest);
}

// The sub-activity block size of a video's files: the highest index on the first segment's
// sub-activity line (dense files write all of them). 1030 selects the paper's layout; anything
// else keeps `layout` (and a sparse line with a high index then fails with a clear message).
FeatureLayout layout_of(const fs::path& video_file, FeatureLayout layout) {
  std::ifstream vf(video_file);
  std::string line, first_segment;
  if (!std::getline(vf, line) || !std::getline(vf, first_segment)) return layout;
  const fs::path seg = resolve(std::string(first_segment.substr(0, first_segment.find_last_not_of(" \t\r") + 1)), video_file);
  std::ifstream in(seg);
  long n = -1;
  if (seg.empty() || !std::getline(in, line) || !(std::istringstream(line) >> n) || n < 0) return layout;
  for (long k = 0; k <= n && std::getline(in, line); ++k) {}
  const std::size_t colon = line.rfind(':');
  if (colon == std::string::npos) return layout;
  const std::size_t start = line.find_last_of(" \t", colon) + 1;
  if (std::atol(line.substr(start, colon - start).c_str()) == 1030) layout.sub_activity_node = 1030;
  return layout;
}

}  // namespace

void write_text_format(const Dataset& ds, const fs::path& dir) {
  std::error_code ec;
  const fs::path root = fs::absolute(dir);
  const fs::path data = root / "data", segs = root / "segments";
  fs::create_directories(data, ec);
  fs::create_directories(segs, ec);
  if (!fs::is_directory(data) || !fs::is_directory(segs)) throw Error(root.string(), "", "cannot create the output folders");
  const FeatureLayout& L = ds.layout;
  std::string list;
  for (const auto& v : ds.videos) {
    check_sizes(v, root);
    const int n = v.num_objects;
    std::string video = std::to_string(v.segments.size()) + " " + std::to_string(v.temporal.size()) + "\n";
    for (std::size_t s = 0; s < v.segments.size(); ++s) {
      const Segment& seg = v.segments[s];
      std::string t;
      t.reserve(static_cast<std::size_t>(L.segment_length()) * 7);
      t += std::to_string(n) + " " + std::to_string(n * (n - 1)) + " " + std::to_string(n) + " " +
           std::to_string(kNumAffordances) + " " + std::to_string(kNumSubActivities) + " " + std::to_string(s + 1) + "\n";
      for (int k = 0; k < n; ++k) {
        t += label_text(seg.affordances[k]) + " " + std::to_string(k + 1);
        append_dense(t, seg.object_node[k], L.object_node);
      }
      t += label_text(seg.sub_activity) + " 1";
      append_dense(t, seg.sub_activity_node, L.sub_activity_node);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          if (i == j) continue;
          t += label_text(seg.affordances[i]) + " " + label_text(seg.affordances[j]) + " " +
               std::to_string(i + 1) + " " + std::to_string(j + 1);
          append_dense(t, seg.object_object[i][j], L.object_object);
        }
      for (int k = 0; k < n; ++k) {
        t += label_text(seg.affordances[k]) + " " + label_text(seg.sub_activity) + " " + std::to_string(k + 1);
        append_dense(t, seg.object_sub_activity[k], L.object_sub_activity);
      }
      const fs::path p = segment_path(data, v.id, s);
      write_file(p, t);
      video += p.string() + "\n";
    }
    for (std::size_t s = 0; s < v.temporal.size(); ++s) {
      const TemporalLink& link = v.temporal[s];
      const Segment &a = v.segments[s], &b = v.segments[s + 1];
      std::string t = std::to_string(n) + " 1 " + std::to_string(s + 1) + " " + std::to_string(s + 2) + "\n";
      for (int k = 0; k < n; ++k) {
        t += label_text(a.affordances[k]) + " " + label_text(b.affordances[k]) + " " + std::to_string(k + 1);
        append_dense(t, link.object[k], L.temporal_object);
      }
      t += label_text(a.sub_activity) + " " + label_text(b.sub_activity) + " 1";
      append_dense(t, link.sub_activity, L.temporal_sub_activity);
      const fs::path p = temporal_path(data, v.id, s);
      write_file(p, t);
      video += p.string() + "\n";
    }
    const fs::path vf = segs / (v.id + ".txt");
    write_file(vf, video);
    list += vf.string() + "\n";
  }
  write_file(root / "all.txt", list);
}

void write_text_list(const std::vector<fs::path>& video_files, const fs::path& list_file) {
  std::string list;
  for (const auto& p : video_files) list += fs::absolute(p).string() + "\n";
  write_file(list_file, list);
}

Video read_text_video(const fs::path& video_file, const FeatureLayout& L) {
  Video v;
  v.id = video_file.stem().string();
  FileReader r(video_file, v.id);
  const Line h = r.parse(r.must_line("the header"), 2, 0, "header \"S T\"");
  const long S = h.head[0], T = h.head[1];
  if (S < 1 || S > 100000) r.fail("header: " + std::to_string(S) + " segments");
  if (T != S - 1) r.fail("header: " + std::to_string(T) + " temporal files for " + std::to_string(S) + " segments, expected S-1");
  int n = -1;
  std::vector<fs::path> seg_files, tmp_files;
  for (long k = 0; k < S + T; ++k) {
    const std::string_view l = r.must_line(std::to_string(S) + " segment and " + std::to_string(T) + " temporal paths");
    const std::string written(l.substr(l.find_first_not_of(" \t")));
    const fs::path p = resolve(written.substr(0, written.find_last_not_of(" \t") + 1), video_file);
    if (p.empty()) r.fail("cannot find the file '" + written + "'");
    (k < S ? seg_files : tmp_files).push_back(p);
  }
  r.expect_end();
  for (long s = 0; s < S; ++s) v.segments.push_back(read_segment(seg_files[s], v.id, s + 1, L, n));
  v.num_objects = n;
  for (long t = 0; t < T; ++t)
    v.temporal.push_back(read_temporal(tmp_files[t], v.id, t + 1, L, v.segments[t], v.segments[t + 1], n));
  return v;
}

Dataset read_text_format(const fs::path& dir_or_list) {
  Dataset ds;
  ds.source = dir_or_list.string();
  fs::path list = dir_or_list;
  if (fs::is_directory(dir_or_list)) list = dir_or_list / "all.txt";
  if (!fs::is_regular_file(list)) throw Error(list.string(), "", "no such list or video file");
  if (looks_like_video_file(list)) {
    ds.layout = layout_of(list, ds.layout);
    ds.videos.push_back(read_text_video(list, ds.layout));
    return ds;
  }
  FileReader r(list, "");
  std::string_view l;
  std::vector<std::string> ids;
  while (r.next_line(l)) {
    const std::string written(l.substr(l.find_first_not_of(" \t"), l.find_last_not_of(" \t") - l.find_first_not_of(" \t") + 1));
    const fs::path p = resolve(written, list);
    if (p.empty()) r.fail("cannot find the video file '" + written + "'");
    if (ds.videos.empty()) ds.layout = layout_of(p, ds.layout);
    Video v = read_text_video(p, ds.layout);
    if (ds.find(v.id)) r.fail("video " + v.id + " listed twice");
    ds.videos.push_back(std::move(v));
  }
  if (ds.videos.empty()) throw Error(list.string(), "", "the list names no video file");
  ds.notes.push_back("text format: subject, high-level activity and occlusion are not part of it");
  return ds;
}

}  // namespace afford::dataset
