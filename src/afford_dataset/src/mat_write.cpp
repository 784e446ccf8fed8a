// Dataset -> CAD120.mat with the variables, order and storage of the released files: cell arrays
// of double-class arrays whose values are stored as uint8 (what MATLAB's save does for 0/1 data),
// zlib-compressed, so read_mat and the authors' MATLAB scripts read it alike.
#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "afford_dataset/error.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_files/atomic_write.hpp"
#include "matio_util.hpp"

namespace afford::dataset {
namespace {

using detail::VarPtr;

struct Writer {
  std::string file;       // the final name, in every message
  std::filesystem::path temporary;  // what libmatio writes; renamed over `file` when complete
  detail::MatPtr mat;
  bool committed = false;
  ~Writer() {
    mat.reset();
    std::error_code ec;
    if (!committed && !temporary.empty()) std::filesystem::remove(temporary, ec);
  }

  [[noreturn]] void fail(const std::string& video, const std::string& problem) const {
    throw Error(file, video, problem);
  }

  void write(matvar_t* raw, const char* name) {
    VarPtr v(raw);
    if (!v) fail("", std::string("libmatio cannot create variable ") + name + ": " + detail::last_matio_message());
    if (Mat_VarWrite(mat.get(), v.get(), MAT_COMPRESSION_ZLIB) != 0)
      fail("", std::string("cannot write variable ") + name + " (disk full? libmatio: " +
                   detail::last_matio_message() + ")");
  }
};

// matio copies nothing with MAT_F_DONT_COPY_DATA, so the buffers must outlive the variable; the
// default (copy) is used throughout, which keeps ownership simple.
matvar_t* binary_column(const std::vector<std::uint8_t>& values, std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_UINT8, 2, dims,
                       const_cast<std::uint8_t*>(values.data()), 0);
}

matvar_t* doubles(const char* name, const std::vector<double>& values, std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                       const_cast<double*>(values.data()), 0);
}

matvar_t* int32s(const char* name, const std::vector<std::int32_t>& values) {
  std::size_t dims[2] = {values.size(), 1};
  return Mat_VarCreate(name, MAT_C_INT32, MAT_T_INT32, 2, dims,
                       const_cast<std::int32_t*>(values.data()), 0);
}

matvar_t* chars(const std::string& s) {
  std::size_t dims[2] = {1, s.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s.data()), 0);
}

// A cell array (n x 1) owning the given cells. The cells are held as VarPtr until here, so a
// video refused half-way (Writer::fail) frees what the videos before it had built.
matvar_t* cells(const char* name, std::vector<VarPtr> items) {
  std::size_t dims[2] = {items.size(), 1};
  matvar_t* c = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  if (!c) return nullptr;
  for (std::size_t i = 0; i < items.size(); ++i) Mat_VarSetCell(c, static_cast<int>(i), items[i].release());
  return c;
}

std::int32_t id_number(const Writer& w, const std::string& id) {
  if (id.empty() || id.size() > 10 ||
      !std::all_of(id.begin(), id.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
    w.fail(id, "video id is not at most 10 digits; `subjects`, Yhigh and occlusion_features store ids as numbers");
  const long long v = std::stoll(id);
  if (v > INT32_MAX) w.fail(id, "video id does not fit the int32 ids of `subjects`");
  return static_cast<std::int32_t>(v);
}

void put_bits(const Writer& w, const Video& v, const SparseBits& bits, int size,
              std::size_t base, std::vector<std::uint8_t>& out, const std::string& what) {
  for (auto b : bits) {
    if (b >= size) w.fail(v.id, what + ": bit " + std::to_string(b) + " outside its " + std::to_string(size) + "-bit block");
    out[base + b] = 1;
  }
}

void put_segment(const Writer& w, const FeatureLayout& L, const Video& v, std::size_t s,
                 std::vector<std::uint8_t>& out, std::size_t base) {
  const Segment& seg = v.segments[s];
  const int n = v.num_objects;
  const std::string where = "segment " + std::to_string(s + 1);
  if (static_cast<int>(seg.object_node.size()) != n || static_cast<int>(seg.object_sub_activity.size()) != n ||
      static_cast<int>(seg.object_object.size()) != n || static_cast<int>(seg.affordances.size()) != n)
    w.fail(v.id, where + ": per-object vectors are not sized num_objects = " + std::to_string(n));
  for (int k = 0; k < n; ++k) {
    put_bits(w, v, seg.object_node[k], L.object_node, base + L.object_node_offset() + k * L.object_node, out, where + " object node");
    put_bits(w, v, seg.object_sub_activity[k], L.object_sub_activity,
             base + L.object_sub_activity_offset() + k * L.object_sub_activity, out, where + " object-sub-activity edge");
    if (static_cast<int>(seg.object_object[k].size()) != n) w.fail(v.id, where + ": object_object row not sized num_objects");
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      put_bits(w, v, seg.object_object[k][j], L.object_object,
               base + L.object_object_offset() + object_pair_slot(k, j, n) * L.object_object, out,
               where + " object-object edge");
    }
  }
  put_bits(w, v, seg.sub_activity_node, L.sub_activity_node, base + L.sub_activity_node_offset(), out, where + " sub-activity node");
}

}  // namespace

void write_mat(const Dataset& ds, const std::filesystem::path& path) {
  detail::quiet_matio();
  Writer w;
  w.file = path.string();
  const FeatureLayout& L = ds.layout;
  const int slots = L.max_objects, K = kNumAffordances;
  for (const auto& v : ds.videos) {
    if (v.num_objects < 0 || v.num_objects > slots)
      w.fail(v.id, std::to_string(v.num_objects) + " objects do not fit the " + std::to_string(slots) + " object slots");
    if (v.segments.empty()) w.fail(v.id, "a video needs at least one segment");
    if (v.temporal.size() != v.segments.size() - 1)
      w.fail(v.id, std::to_string(v.temporal.size()) + " temporal links for " + std::to_string(v.segments.size()) + " segments");
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);  // a failed run leaves no file, rather than a stale one
  // Written under a temporary name and renamed when whole (afford_files): a run stopped or out
  // of disk never leaves a truncated CAD120.mat that readers would take for features.
  w.temporary = files::temporary_name(path);
  w.mat.reset(Mat_CreateVer(w.temporary.c_str(), "MATLAB 5.0 MAT-file, written by afford_dataset", MAT_FT_MAT5));
  if (!w.mat) w.fail("", "cannot create the file: " + detail::last_matio_message());

  const std::size_t seg_len = L.segment_length(), tmp_len = seg_len + L.temporal_length();
  std::vector<VarPtr> X, Y, A, Xt, Yt, At, ids, ids_t;
  for (const auto& v : ds.videos) {
    const std::size_t S = v.segments.size();
    std::vector<std::uint8_t> x(S * seg_len, 0), xt((S - 1) * tmp_len, 0);
    std::vector<double> y(S), yt(S - 1);
    std::vector<std::uint8_t> a(S * slots * K, 0), at((S - 1) * slots * K, 0);
    for (std::size_t s = 0; s < S; ++s) {
      const Segment& seg = v.segments[s];
      put_segment(w, L, v, s, x, s * seg_len);
      if (seg.sub_activity != kUnlabeled && (seg.sub_activity < 0 || seg.sub_activity >= kNumSubActivities))
        w.fail(v.id, "segment " + std::to_string(s + 1) + ": sub-activity " + std::to_string(seg.sub_activity) + " is not a label");
      y[s] = seg.sub_activity == kUnlabeled ? 0 : seg.sub_activity + 1;
      for (int k = 0; k < v.num_objects; ++k) {
        const int l = seg.affordances[k];
        if (l == kUnlabeled) continue;
        if (l < 0 || l >= K) w.fail(v.id, "segment " + std::to_string(s + 1) + ": affordance " + std::to_string(l) + " is not a label");
        a[s * slots * K + k * K + l] = 1;
      }
    }
    for (std::size_t t = 0; t + 1 < S; ++t) {
      const TemporalLink& link = v.temporal[t];
      put_segment(w, L, v, t + 1, xt, t * tmp_len);
      if (static_cast<int>(link.object.size()) != v.num_objects)
        w.fail(v.id, "temporal link " + std::to_string(t + 1) + ": object vector not sized num_objects");
      for (int k = 0; k < v.num_objects; ++k)
        put_bits(w, v, link.object[k], L.temporal_object,
                 t * tmp_len + seg_len + L.temporal_object_offset() + k * L.temporal_object, xt, "temporal object edge");
      put_bits(w, v, link.sub_activity, L.temporal_sub_activity,
               t * tmp_len + seg_len + L.temporal_sub_activity_offset(), xt, "temporal sub-activity edge");
      yt[t] = y[t + 1];
      std::copy(a.begin() + (t + 1) * slots * K, a.begin() + (t + 2) * slots * K, at.begin() + t * slots * K);
    }
    X.emplace_back(binary_column(x, x.size(), 1));
    Xt.emplace_back(binary_column(xt, xt.size(), xt.empty() ? 0 : 1));
    Y.emplace_back(doubles(nullptr, y, S, 1));
    Yt.emplace_back(doubles(nullptr, yt, S - 1, 1));
    A.emplace_back(binary_column(a, slots * K, S));
    At.emplace_back(binary_column(at, slots * K, S - 1));
    ids.emplace_back(chars(v.id));
    ids_t.emplace_back(chars(v.id));
  }
  const std::vector<double> fl{static_cast<double>(seg_len)}, tfl{static_cast<double>(tmp_len)};
  // The released files' variable order.
  w.write(cells("X", std::move(X)), "X");
  w.write(cells("Y", std::move(Y)), "Y");
  w.write(cells("A", std::move(A)), "A");
  w.write(cells("vid_id", std::move(ids)), "vid_id");
  w.write(doubles("FEATURE_LENGTH", fl, 1, 1), "FEATURE_LENGTH");
  w.write(cells("Xt", std::move(Xt)), "Xt");
  w.write(cells("Yt", std::move(Yt)), "Yt");
  w.write(cells("At", std::move(At)), "At");
  w.write(doubles("TEMPORAL_FEATURE_LENGTH", tfl, 1, 1), "TEMPORAL_FEATURE_LENGTH");
  w.write(cells("vid_id_t", std::move(ids_t)), "vid_id_t");

  // subjects: one cell per subject 1, 3, 4, 5; videos with another subject cannot be stored.
  const std::array<int, 4> subject_of_cell = {1, 3, 4, 5};
  std::vector<VarPtr> subj;
  for (int s : subject_of_cell) {
    std::vector<std::int32_t> members;
    for (const auto& v : ds.videos)
      if (v.subject == s) members.push_back(id_number(w, v.id));
    subj.emplace_back(int32s(nullptr, members));
  }
  for (const auto& v : ds.videos)
    if (v.subject && std::find(subject_of_cell.begin(), subject_of_cell.end(), v.subject) == subject_of_cell.end())
      w.fail(v.id, "subject " + std::to_string(v.subject) + " is not one of CAD-120's subjects 1, 3, 4, 5");
  w.write(cells("subjects", std::move(subj)), "subjects");

  {  // Yhigh: videos with a high-level label; keySet in labels.hpp order.
    std::vector<std::int32_t> vid;
    std::vector<double> lab;
    for (const auto& v : ds.videos) {
      if (v.activity == kUnlabeled) continue;
      if (v.activity < 0 || v.activity >= kNumActivities) w.fail(v.id, "activity " + std::to_string(v.activity) + " is not a label");
      vid.push_back(id_number(w, v.id));
      lab.push_back(v.activity + 1);
    }
    std::vector<VarPtr> keys;
    for (auto name : kActivityShortNames) keys.emplace_back(chars(std::string(name)));
    const char* fields[3] = {"vidID", "labels", "keySet"};
    std::size_t dims[2] = {1, 1};
    matvar_t* s = Mat_VarCreateStruct("Yhigh", 2, dims, fields, 3);
    Mat_VarSetStructFieldByName(s, "vidID", 0, int32s(nullptr, vid));
    Mat_VarSetStructFieldByName(s, "labels", 0, doubles(nullptr, lab, lab.size(), 1));
    Mat_VarSetStructFieldByName(s, "keySet", 0, cells(nullptr, std::move(keys)));
    w.write(s, "Yhigh");
  }
  {  // occlusion_features: videos with occlusion values, all with the same chunk count.
    std::vector<std::int32_t> vid;
    std::size_t chunks = 0;
    for (const auto& v : ds.videos) {
      if (v.occlusion.empty()) continue;
      if (chunks && v.occlusion.size() != chunks)
        w.fail(v.id, std::to_string(v.occlusion.size()) + " occlusion chunks, other videos have " + std::to_string(chunks));
      chunks = v.occlusion.size();
      vid.push_back(id_number(w, v.id));
    }
    std::vector<double> f(vid.size() * chunks);
    std::size_t r = 0;
    for (const auto& v : ds.videos) {
      if (v.occlusion.empty()) continue;
      for (std::size_t c = 0; c < chunks; ++c) f[c * vid.size() + r] = v.occlusion[c];
      ++r;
    }
    const char* fields[2] = {"vidID", "features"};
    std::size_t dims[2] = {1, 1};
    matvar_t* s = Mat_VarCreateStruct("occlusion_features", 2, dims, fields, 2);
    Mat_VarSetStructFieldByName(s, "vidID", 0, int32s(nullptr, vid));
    Mat_VarSetStructFieldByName(s, "features", 0, doubles(nullptr, f, vid.size(), chunks));
    w.write(s, "occlusion_features");
  }
  if (Mat_Close(w.mat.release()) != 0) w.fail("", "cannot finish the file (disk full?)");  // flushes it
  // libmatio does not report every failed write (a full disk can leave a truncated file with
  // every call "successful"): read the file back before it takes the final name.
  try {
    if (read_mat(w.temporary).videos.size() != ds.videos.size()) w.fail("", "the file read back differs (disk full?)");
  } catch (const Error& e) {
    w.fail("", std::string("the file does not read back (disk full?): ") + e.what());
  }
  try {
    files::commit_temporary(w.temporary, path);
  } catch (const files::FileWriteError& e) {
    w.fail("", "cannot write the file: " + e.reason());
  }
  w.committed = true;
}

}  // namespace afford::dataset
