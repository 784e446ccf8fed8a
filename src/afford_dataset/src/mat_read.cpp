// CAD120.mat -> Dataset (layout: data README "Feature files"). The two bulk cell arrays X and Xt
// come from MatBulkFile (fast, see mat_bulk_reader.hpp), all other variables from libmatio. Every
// cross-variable fact the README states is checked, and a failure names file, video and problem.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <set>

#include "afford_dataset/error.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/text_format.hpp"
#include "mat_bulk_reader.hpp"
#include "matio_util.hpp"
#include "text_util.hpp"

namespace afford::dataset {
namespace {

using detail::BinaryCell;
using detail::VarPtr;

const std::array<const char*, 13> kVariables = {
    "vid_id", "X", "Y", "A", "Xt", "Yt", "At", "vid_id_t", "subjects", "Yhigh",
    "occlusion_features", "FEATURE_LENGTH", "TEMPORAL_FEATURE_LENGTH"};
// `subjects` lists its 4 cells in this order (data README).
const std::array<int, 4> kSubjectOfCell = {1, 3, 4, 5};

std::string id_from_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%010lld", static_cast<long long>(std::llround(v)));
  return buf;
}

// Bytes given to libmatio by path: an anonymous in-memory file (memfd) where the system has one,
// else a temporary file, removed on destruction.
class MemoryFile {
 public:
  MemoryFile(const std::string& bytes, const std::string& for_file) {
#ifdef __linux__
    fd_ = memfd_create("afford_dataset_mat", MFD_CLOEXEC);
#endif
    if (fd_ >= 0) {
      path_ = "/proc/self/fd/" + std::to_string(fd_);
    } else {
      path_ = (std::filesystem::temp_directory_path() /
               ("afford_dataset_" + std::to_string(::getpid()) + "_" +
                std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".mat")).string();
      fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
      temp_ = true;
    }
    std::size_t done = 0;
    while (fd_ >= 0 && done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    if (fd_ < 0 || done != bytes.size())
      throw Error(for_file, "", "cannot stage its small variables for libmatio in " + path_);
  }
  ~MemoryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (temp_) ::unlink(path_.c_str());
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  bool temp_ = false;
  std::string path_;
};

std::string dims_text(const matvar_t* v) {
  std::string s;
  for (int i = 0; v && i < v->rank; ++i) s += (i ? "x" : "") + std::to_string(v->dims[i]);
  return s.empty() ? "0x0" : s;
}

struct Reader {
  std::string file;
  std::map<std::string, VarPtr> vars;  // every variable but X and Xt, read by libmatio
  FeatureLayout layout;

  [[noreturn]] void fail(const std::string& video, const std::string& problem) const {
    throw Error(file, video, problem);
  }

  const matvar_t* var(const std::string& name) const {
    const auto it = vars.find(name);
    if (it == vars.end() || !it->second) fail("", "variable " + name + " is missing");
    return it->second.get();
  }

  const matvar_t* cell_array(const std::string& name, std::size_t expected) const {
    const matvar_t* v = var(name);
    if (v->class_type != MAT_C_CELL) fail("", "variable " + name + " is not a cell array");
    if (expected && detail::numel(v) != expected)
      fail("", name + " has " + std::to_string(detail::numel(v)) + " cells, expected " +
                   std::to_string(expected) + " (one per video of vid_id)");
    return v;
  }

  const matvar_t* cell(const matvar_t* array, std::size_t i, const std::string& name,
                       const std::string& video) const {
    matvar_t* c = Mat_VarGetCell(const_cast<matvar_t*>(array), static_cast<int>(i));
    if (!c) fail(video, name + " cell " + std::to_string(i + 1) + " is missing");
    return c;
  }

  std::vector<double> numbers_of(const matvar_t* v, const std::string& what,
                                 const std::string& video = "") const {
    std::vector<double> out;
    if (!detail::numbers(v, out)) fail(video, what + " is not a real numeric array");
    return out;
  }

  double scalar(const std::string& name) const {
    const auto v = numbers_of(var(name), name);
    if (v.size() != 1) fail("", name + " is not a scalar");
    return v[0];
  }

  std::string text_of(const matvar_t* v, const std::string& what) const {
    std::string s;
    if (!detail::text(v, s)) fail("", what + " is not a string");
    return s;
  }

  // Ids of a struct field / cell holding numbers (int, leading zero dropped).
  std::vector<std::string> ids_of(const matvar_t* v, const std::string& what) const {
    std::vector<std::string> ids;
    for (double d : numbers_of(v, what)) {
      if (d < 0 || d != std::floor(d) || d >= 1e10) fail("", what + " holds a non-id value");
      ids.push_back(id_from_number(d));
    }
    return ids;
  }

  const matvar_t* field(const std::string& name, const char* f) const {
    const matvar_t* s = var(name);
    if (s->class_type != MAT_C_STRUCT) fail("", "variable " + name + " is not a struct");
    const matvar_t* v = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(s), f, 0);
    if (!v) fail("", name + "." + f + " is missing");
    return v;
  }
};

// A labels-by-segment view of one A / At cell: 5 slots x 12 rows per column (segment).
struct AffordanceColumns {
  std::vector<double> values;
  std::size_t columns = 0;
};

void decode_segment_bits(const Reader& r, const std::string& video, std::size_t s,
                         const std::vector<std::uint32_t>& ones, std::size_t begin,
                         std::size_t end, std::size_t base, int n,
                         const std::vector<std::pair<int, int>>& pair_of_block, Segment& seg) {
  const FeatureLayout& L = r.layout;
  const auto where = [&](std::size_t f) {
    return "segment " + std::to_string(s + 1) + " feature " + std::to_string(f + 1);
  };
  for (std::size_t k = begin; k < end; ++k) {
    const int f = static_cast<int>(ones[k] - base);
    if (f < L.sub_activity_node_offset()) {
      const int slot = f / L.object_node;
      if (slot >= n) r.fail(video, where(f) + ": object node features in empty slot " + std::to_string(slot + 1));
      seg.object_node[slot].push_back(static_cast<std::uint16_t>(f % L.object_node));
    } else if (f < L.object_object_offset()) {
      seg.sub_activity_node.push_back(static_cast<std::uint16_t>(f - L.sub_activity_node_offset()));
    } else if (f < L.object_sub_activity_offset()) {
      const int rel = f - L.object_object_offset();
      const int block = rel / L.object_object;
      if (block >= static_cast<int>(pair_of_block.size()))
        r.fail(video, where(f) + ": object-object features in unused pair block " +
                          std::to_string(block + 1) + " (" + std::to_string(n) + " objects use " +
                          std::to_string(pair_of_block.size()) + ")");
      const auto [i, j] = pair_of_block[block];
      seg.object_object[i][j].push_back(static_cast<std::uint16_t>(rel % L.object_object));
    } else {
      const int rel = f - L.object_sub_activity_offset();
      const int slot = rel / L.object_sub_activity;
      if (slot >= n) r.fail(video, where(f) + ": object-sub-activity features in empty slot " + std::to_string(slot + 1));
      seg.object_sub_activity[slot].push_back(static_cast<std::uint16_t>(rel % L.object_sub_activity));
    }
  }
}

// Index range [begin, end) of `ones` that falls in [lo, hi).
std::pair<std::size_t, std::size_t> range_of(const std::vector<std::uint32_t>& ones,
                                             std::size_t lo, std::size_t hi) {
  const auto b = std::lower_bound(ones.begin(), ones.end(), lo);
  const auto e = std::lower_bound(b, ones.end(), hi);
  return {static_cast<std::size_t>(b - ones.begin()), static_cast<std::size_t>(e - ones.begin())};
}


// The two bulk cell arrays, inflated.
struct BulkCells {
  std::vector<BinaryCell> X, Xt;
};

// Bulk variables first (their zlib streams are checked while inflating), then the integrity of
// every other compressed variable. X and Xt are separate zlib streams: inflate them on two
// threads.
BulkCells inflate_bulk(const detail::MatBulkFile& bulk) {
  auto xt_future = std::async(std::launch::async, [&bulk] { return bulk.binary_cells("Xt"); });
  BulkCells out;
  try {
    out.X = bulk.binary_cells("X");
  } catch (...) {
    xt_future.wait();  // never leave the thread running on `bulk` while unwinding
    throw;
  }
  out.Xt = xt_future.get();
  bulk.verify_compressed({"X", "Xt"});
  return out;
}

// libmatio reads the small variables from a copy of the file without X and Xt (in memory).
void read_small_variables(const detail::MatBulkFile& bulk, Reader& r) {
  const MemoryFile small(bulk.without({"X", "Xt"}), r.file);
  detail::MatPtr mat(Mat_Open(small.path().c_str(), MAT_ACC_RDONLY));
  if (!mat) r.fail("", "libmatio cannot open it: " + detail::last_matio_message());
  for (const auto& name : bulk.names()) {
    if (name == "X" || name == "Xt") continue;
    VarPtr v(Mat_VarReadNext(mat.get()));
    if (!v) r.fail("", "variable " + name + " cannot be read (libmatio: " +
                           detail::last_matio_message() + ")");
    r.vars[name] = std::move(v);
  }
}

// Layout: the released block sizes, or the paper's 1030-bit sub-activity block (40 body-pose
// quaternions more: the paper's 1030, Section "Features"); any other length is a wrong dimension.
void read_layout(Reader& r) {
  const double fl = r.scalar("FEATURE_LENGTH"), tfl = r.scalar("TEMPORAL_FEATURE_LENGTH");
  const int released = r.layout.segment_length();
  if (fl != released && fl != released + 400)
    r.fail("", "FEATURE_LENGTH is " + std::to_string(static_cast<long long>(fl)) + "; CAD-120 segments have " +
                   std::to_string(released) + " bits (630-bit skeleton block) or " +
                   std::to_string(released + 400) + " (1030)");
  r.layout.sub_activity_node += static_cast<int>(fl) - released;
  if (tfl != fl + r.layout.temporal_length())
    r.fail("", "TEMPORAL_FEATURE_LENGTH is " + std::to_string(static_cast<long long>(tfl)) +
                   ", expected FEATURE_LENGTH + " + std::to_string(r.layout.temporal_length()));
}

// The per-video cell arrays, each with one cell per video of vid_id, and the sizes of a
// segment's and a temporal link's feature blocks.
struct VideoArrays {
  const matvar_t *vid, *vid_t, *Y, *A, *Yt, *At;
  const BulkCells& bulk;
  std::size_t count, seg_len, tmp_len;
};

VideoArrays video_arrays(const Reader& r, const BulkCells& bulk) {
  const matvar_t* vid = r.cell_array("vid_id", 0);
  const std::size_t V = detail::numel(vid);
  const std::size_t seg_len = r.layout.segment_length();
  const VideoArrays c{vid, r.cell_array("vid_id_t", V), r.cell_array("Y", V), r.cell_array("A", V),
                      r.cell_array("Yt", V), r.cell_array("At", V), bulk, V, seg_len,
                      seg_len + r.layout.temporal_length()};
  if (bulk.X.size() != V || bulk.Xt.size() != V)
    r.fail("", "X has " + std::to_string(bulk.X.size()) + " and Xt " + std::to_string(bulk.Xt.size()) +
                   " cells, expected " + std::to_string(V) + " (one per video of vid_id)");
  return c;
}

// Video i's id, the same in vid_id and vid_id_t, and listed once.
std::string read_video_id(const Reader& r, const VideoArrays& c, std::size_t i,
                          std::set<std::string>& seen) {
  const std::string id = r.text_of(r.cell(c.vid, i, "vid_id", ""), "vid_id cell " + std::to_string(i + 1));
  if (!detail::is_video_id(id))
    r.fail(id, "vid_id cell " + std::to_string(i + 1) + " is not a 10-digit video id");
  if (!seen.insert(id).second) r.fail(id, "listed twice in vid_id");
  const std::string id_t = r.text_of(r.cell(c.vid_t, i, "vid_id_t", id), "vid_id_t cell");
  if (id_t != id) r.fail(id, "vid_id_t cell " + std::to_string(i + 1) + " is " + id_t);
  return id;
}

// Y (sub-activity per segment) and A (slots x affordances by segment) of one video, with the
// sizes of Y, A, X and Xt checked against each other.
struct VideoLabels {
  std::vector<double> y, a;
};

VideoLabels read_labels(const Reader& r, const VideoArrays& c, std::size_t i, const std::string& id) {
  const int slots = r.layout.max_objects, K = kNumAffordances;
  const BinaryCell &X = c.bulk.X[i], &Xt = c.bulk.Xt[i];
  VideoLabels out;
  out.y = r.numbers_of(r.cell(c.Y, i, "Y", id), "Y", id);
  const std::size_t S = out.y.size();
  if (S == 0) r.fail(id, "Y is empty: a video needs at least one segment");
  const matvar_t* a_cell = r.cell(c.A, i, "A", id);
  out.a = r.numbers_of(a_cell, "A", id);
  if (a_cell->rank != 2 || a_cell->dims[0] != static_cast<std::size_t>(slots * K) ||
      a_cell->dims[1] != S)
    r.fail(id, "A is " + dims_text(a_cell) + ", expected " + std::to_string(slots * K) + "x" +
                   std::to_string(S) + " (slots x affordances by segments of Y)");
  if (!X.problem.empty()) r.fail(id, "X: " + X.problem);
  if (!Xt.problem.empty()) r.fail(id, "Xt: " + Xt.problem);
  if (X.numel != S * c.seg_len)
    r.fail(id, "X has " + std::to_string(X.numel) + " values, expected " +
                   std::to_string(S) + " segments x " + std::to_string(c.seg_len));
  if (Xt.numel != (S - 1) * c.tmp_len)
    r.fail(id, "Xt has " + std::to_string(Xt.numel) + " values, expected " +
                   std::to_string(S - 1) + " links x " + std::to_string(c.tmp_len));
  return out;
}

// Per segment, each slot's affordance or kUnlabeled (at most 8 slots).
using SlotAffordances = std::vector<std::array<int, 8>>;

// The affordance of every slot in every segment from A (one 1 per labelled slot), and in
// `objects` the highest labelled slot + 1.
SlotAffordances read_affordances(const Reader& r, const std::string& id,
                                 const std::vector<double>& a, std::size_t S, int& objects) {
  const int slots = r.layout.max_objects, K = kNumAffordances;
  SlotAffordances aff(S);
  if (slots > 8) r.fail("", "more than 8 object slots are not supported");
  int n = 0;
  for (std::size_t s = 0; s < S; ++s) {
    aff[s].fill(kUnlabeled);
    for (int k = 0; k < slots; ++k) {
      int count = 0;
      for (int c = 0; c < K; ++c) {
        const double val = a[s * slots * K + k * K + c];
        if (val != 0 && val != 1)
          r.fail(id, "A segment " + std::to_string(s + 1) + " slot " + std::to_string(k + 1) +
                         " holds " + std::to_string(val) + ", not 0 or 1");
        if (val == 1) { ++count; aff[s][k] = c; }
      }
      if (count > 1)
        r.fail(id, "segment " + std::to_string(s + 1) + " object " + std::to_string(k + 1) +
                       " has " + std::to_string(count) + " affordances, expected one");
      if (count) n = std::max(n, k + 1);
    }
  }
  objects = n;
  return aff;
}

// Slots with features count as objects too (an unlabelled object): the object count is at
// least the highest slot with object or object-sub-activity features + 1.
int objects_with_features(const FeatureLayout& L, const BinaryCell& X, std::size_t seg_len, int n) {
  for (std::uint32_t f : X.ones) {
    const std::size_t g = f % seg_len;
    const int o = static_cast<int>(g);
    if (o < L.sub_activity_node_offset()) n = std::max(n, o / L.object_node + 1);
    else if (o >= L.object_sub_activity_offset())
      n = std::max(n, (o - L.object_sub_activity_offset()) / L.object_sub_activity + 1);
  }
  return n;
}

// The segments' labels and features; every slot 1..n must hold an object in some segment.
void decode_segments(const Reader& r, const BinaryCell& X, std::size_t seg_len,
                     const std::vector<double>& y, const SlotAffordances& aff, Video& v) {
  const int n = v.num_objects;
  const std::size_t S = y.size();
  std::vector<std::pair<int, int>> pair_of_block(n * (n - 1));
  for (int p = 0; p < n; ++p)
    for (int q = 0; q < n; ++q)
      if (p != q) pair_of_block[object_pair_slot(p, q, n)] = {p, q};

  v.segments.resize(S);
  std::vector<bool> slot_used(n, false);
  for (std::size_t s = 0; s < S; ++s) {
    Segment& seg = v.segments[s];
    const double lab = y[s];
    if (lab != std::floor(lab) || lab < 0 || lab > kNumSubActivities)
      r.fail(v.id, "Y segment " + std::to_string(s + 1) + " is " + std::to_string(lab) +
                       ", not a sub-activity label 1.." + std::to_string(kNumSubActivities));
    seg.sub_activity = lab == 0 ? kUnlabeled : static_cast<int>(lab) - 1;
    seg.object_node.resize(n);
    seg.object_sub_activity.resize(n);
    seg.object_object.assign(n, std::vector<SparseBits>(n));
    seg.affordances.assign(aff[s].begin(), aff[s].begin() + n);
    const auto [b, e] = range_of(X.ones, s * seg_len, (s + 1) * seg_len);
    decode_segment_bits(r, v.id, s, X.ones, b, e, s * seg_len, n, pair_of_block, seg);
    for (int k = 0; k < n; ++k)
      if (seg.affordances[k] != kUnlabeled || !seg.object_node[k].empty()) slot_used[k] = true;
  }
  for (int k = 0; k < n; ++k)
    if (!slot_used[k])
      r.fail(v.id, "object slot " + std::to_string(k + 1) + " is empty in every segment but slot " +
                       std::to_string(n) + " is used: objects must fill slots 1.." +
                       std::to_string(n));
}

// Temporal part: Xt's segment copy must equal X, Yt/At must equal Y/A for segments 2..S; then
// each link's temporal features.
void decode_temporal(const Reader& r, const VideoArrays& c, std::size_t i,
                     const VideoLabels& labels, Video& v) {
  const FeatureLayout& L = r.layout;
  const int slots = L.max_objects, K = kNumAffordances, n = v.num_objects;
  const std::size_t S = labels.y.size(), seg_len = c.seg_len, tmp_len = c.tmp_len;
  const BinaryCell &X = c.bulk.X[i], &Xt = c.bulk.Xt[i];
  const std::vector<double> yt = r.numbers_of(r.cell(c.Yt, i, "Yt", v.id), "Yt", v.id);
  const matvar_t* at_cell = r.cell(c.At, i, "At", v.id);
  const std::vector<double> at = r.numbers_of(at_cell, "At", v.id);
  if (yt.size() != S - 1) r.fail(v.id, "Yt has " + std::to_string(yt.size()) + " values, expected " + std::to_string(S - 1));
  if (at.size() != (S - 1) * slots * K)
    r.fail(v.id, "At is " + dims_text(at_cell) + ", expected " + std::to_string(slots * K) + "x" + std::to_string(S - 1));
  if (!std::equal(yt.begin(), yt.end(), labels.y.begin() + 1))
    r.fail(v.id, "Yt differs from Y for segments 2.." + std::to_string(S));
  if (!std::equal(at.begin(), at.end(), labels.a.begin() + slots * K))
    r.fail(v.id, "At differs from A for segments 2.." + std::to_string(S));
  v.temporal.resize(S - 1);
  for (std::size_t t = 0; t + 1 < S; ++t) {
    const auto [sb, se] = range_of(Xt.ones, t * tmp_len, t * tmp_len + seg_len);
    const auto [xb, xe] = range_of(X.ones, (t + 1) * seg_len, (t + 2) * seg_len);
    bool same = (se - sb) == (xe - xb);
    for (std::size_t k = 0; same && k < se - sb; ++k)
      same = Xt.ones[sb + k] - t * tmp_len == X.ones[xb + k] - (t + 1) * seg_len;
    if (!same)
      r.fail(v.id, "Xt link " + std::to_string(t + 1) + " (segments " + std::to_string(t + 1) +
                       "->" + std::to_string(t + 2) + "): its segment features differ from X's segment " +
                       std::to_string(t + 2));
    TemporalLink& link = v.temporal[t];
    link.object.resize(n);
    const auto [tb, te] = range_of(Xt.ones, t * tmp_len + seg_len, (t + 1) * tmp_len);
    for (std::size_t k = tb; k < te; ++k) {
      const int f = static_cast<int>(Xt.ones[k] - t * tmp_len - seg_len);
      if (f < L.temporal_sub_activity_offset()) {
        const int slot = f / L.temporal_object;
        if (slot >= n)
          r.fail(v.id, "Xt link " + std::to_string(t + 1) + ": temporal object features in empty slot " + std::to_string(slot + 1));
        link.object[slot].push_back(static_cast<std::uint16_t>(f % L.temporal_object));
      } else {
        link.sub_activity.push_back(static_cast<std::uint16_t>(f - L.temporal_sub_activity_offset()));
      }
    }
  }
}

// Video i of the per-video arrays: id, labels, objects, segments, temporal links.
void read_video(const Reader& r, const VideoArrays& c, std::size_t i, std::set<std::string>& seen,
                Video& v) {
  v.id = read_video_id(r, c, i, seen);
  const VideoLabels labels = read_labels(r, c, i, v.id);
  int n = 0;
  const SlotAffordances aff = read_affordances(r, v.id, labels.a, labels.y.size(), n);
  v.num_objects = objects_with_features(r.layout, c.bulk.X[i], c.seg_len, n);
  decode_segments(r, c.bulk.X[i], c.seg_len, labels.y, aff, v);
  decode_temporal(r, c, i, labels, v);
}

// The per-video facts stored as tables keyed by video id (subjects, Yhigh, occlusion_features):
// ids not in vid_id are noted and ignored.
struct VideosById {
  Dataset& ds;
  std::map<std::string, Video*> by_id;

  explicit VideosById(Dataset& d) : ds(d) {
    for (auto& v : ds.videos) by_id[v.id] = &v;
  }
  Video* find(const std::string& where, const std::string& id) {
    const auto it = by_id.find(id);
    if (it != by_id.end()) return it->second;
    ds.notes.push_back(where + " lists video " + id + ", which is not in vid_id (ignored)");
    return nullptr;
  }
};

// subjects: 4 cells of ids, subjects 1, 3, 4, 5.
void read_subjects(const Reader& r, VideosById& videos) {
  const matvar_t* subj = r.cell_array("subjects", 0);
  if (detail::numel(subj) != kSubjectOfCell.size())
    r.fail("", "subjects has " + std::to_string(detail::numel(subj)) + " cells, expected 4 (subjects 1, 3, 4, 5)");
  for (std::size_t c = 0; c < kSubjectOfCell.size(); ++c)
    for (const auto& id : r.ids_of(r.cell(subj, c, "subjects", ""), "subjects cell " + std::to_string(c + 1))) {
      Video* v = videos.find("subjects", id);
      if (!v) continue;
      if (v->subject) r.fail(id, "listed under two subjects in `subjects`");
      v->subject = kSubjectOfCell[c];
    }
}

// Yhigh: high-level activity per video, labels index keySet (short names).
void read_activities(const Reader& r, VideosById& videos) {
  const auto ids = r.ids_of(r.field("Yhigh", "vidID"), "Yhigh.vidID");
  const auto labels = r.numbers_of(r.field("Yhigh", "labels"), "Yhigh.labels");
  const matvar_t* keys = r.field("Yhigh", "keySet");
  if (keys->class_type != MAT_C_CELL) r.fail("", "Yhigh.keySet is not a cell array");
  std::vector<int> activity_of_key;
  for (std::size_t k = 0; k < detail::numel(keys); ++k) {
    const std::string name = r.text_of(r.cell(keys, k, "Yhigh.keySet", ""), "Yhigh.keySet cell");
    const auto a = activity_index(name);
    if (!a) r.fail("", "Yhigh.keySet holds unknown activity '" + name + "'");
    activity_of_key.push_back(*a);
  }
  if (labels.size() != ids.size())
    r.fail("", "Yhigh.labels has " + std::to_string(labels.size()) + " values for " +
                   std::to_string(ids.size()) + " ids in Yhigh.vidID");
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const double l = labels[k];
    if (l != std::floor(l) || l < 1 || l > static_cast<double>(activity_of_key.size()))
      r.fail(ids[k], "Yhigh.labels is " + std::to_string(l) + ", not an index into Yhigh.keySet");
    Video* v = videos.find("Yhigh", ids[k]);
    if (v) v->activity = activity_of_key[static_cast<std::size_t>(l) - 1];
  }
}

// occlusion_features: vidID x chunks.
void read_occlusion(const Reader& r, VideosById& videos) {
  const auto ids = r.ids_of(r.field("occlusion_features", "vidID"), "occlusion_features.vidID");
  const matvar_t* f = r.field("occlusion_features", "features");
  const auto values = r.numbers_of(f, "occlusion_features.features");
  if (f->rank != 2 || f->dims[0] != ids.size())
    r.fail("", "occlusion_features.features is " + dims_text(f) + ", expected " +
                   std::to_string(ids.size()) + " rows (one per vidID)");
  const std::size_t chunks = f->dims[1];
  for (std::size_t k = 0; k < ids.size(); ++k) {
    Video* v = videos.find("occlusion_features", ids[k]);
    if (!v) continue;
    auto& occ = v->occlusion;
    occ.resize(chunks);
    for (std::size_t c = 0; c < chunks; ++c) occ[c] = values[c * ids.size() + k];
  }
}

// What the file leaves out for a video, as notes.
void note_missing_facts(Dataset& ds) {
  for (const auto& v : ds.videos) {
    if (!v.subject) ds.notes.push_back("video " + v.id + " is in no subject of `subjects` (subject 0)");
    if (v.activity == kUnlabeled) ds.notes.push_back("video " + v.id + " has no high-level label in Yhigh");
    if (v.occlusion.empty()) ds.notes.push_back("video " + v.id + " has no occlusion features");
  }
}

}  // namespace

Dataset read_mat(const std::filesystem::path& cad120_mat) {
  detail::quiet_matio();
  Reader r;
  r.file = cad120_mat.string();
  if (!std::filesystem::exists(cad120_mat)) r.fail("", "no such file");
  if (std::filesystem::is_directory(cad120_mat)) r.fail("", "is a folder, not a .mat file");

  detail::MatBulkFile bulk(cad120_mat);
  for (const char* name : kVariables)
    if (!bulk.has(name)) r.fail("", std::string("variable ") + name + " is missing");
  const BulkCells cells = inflate_bulk(bulk);
  read_small_variables(bulk, r);
  read_layout(r);

  Dataset ds;
  ds.layout = r.layout;
  ds.source = r.file;
  const VideoArrays arrays = video_arrays(r, cells);
  std::set<std::string> seen;
  ds.videos.resize(arrays.count);
  for (std::size_t i = 0; i < arrays.count; ++i) read_video(r, arrays, i, seen, ds.videos[i]);

  VideosById videos(ds);
  read_subjects(r, videos);
  read_activities(r, videos);
  read_occlusion(r, videos);
  note_missing_facts(ds);
  return ds;
}

Dataset read_features(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  if (!fs::exists(p)) throw Error(p.string(), "", "no such file or folder");
  if (fs::is_directory(p)) {
    if (fs::exists(p / "CAD120.mat")) return read_mat(p / "CAD120.mat");
    if (fs::exists(p / "all.txt")) return read_text_format(p);
    std::vector<std::string> inside;  // the user named the folder above the segmentations?
    for (const auto& e : fs::directory_iterator(p))
      if (e.is_directory() && fs::exists(e.path() / "CAD120.mat")) inside.push_back(e.path().filename().string());
    std::sort(inside.begin(), inside.end());
    std::string hint;
    for (const auto& name : inside) hint += (hint.empty() ? "" : ", ") + name;
    throw Error(p.string(), "", "folder holds neither CAD120.mat nor a text-format all.txt" +
                                    (hint.empty() ? std::string() : "; these subfolders do: " + hint));
  }
  if (p.extension() == ".mat") return read_mat(p);
  return read_text_format(p);
}

}  // namespace afford::dataset
