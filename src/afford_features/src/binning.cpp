#include "afford_features/binning.hpp"

#include <algorithm>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::features {

namespace fs = std::filesystem;

Stumps bin_stumps(std::vector<double> v) {
  Stumps s{};
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const long n = static_cast<long>(v.size());
  auto at = [&](long one_based) { return v[one_based - 1]; };
  long b = n / 11, pos = std::max(b, 1L);
  s[0] = at(pos);
  for (int i = 2; i <= kBins; ++i) {
    const auto it = std::upper_bound(v.begin(), v.end(), s[i - 2]);
    if (it == v.end()) {
      std::fill(s.begin() + (i - 1), s.end(), s[i - 2]);
      break;
    }
    const long j = static_cast<long>(it - v.begin()) + 1;
    if (j <= pos + b) {
      pos += b;
      s[i - 1] = at(pos);
    } else {
      pos = j;
      s[i - 1] = at(j);
      b = (n - pos) / (11 - i);
      if (b == 0) {
        std::fill(s.begin() + i, s.end(), s[i - 1]);
        break;
      }
    }
  }
  return s;
}

void encode(const std::vector<double>& raw, const std::vector<Stumps>& stumps, dataset::SparseBits& bits) {
  for (std::size_t f = 0; f < raw.size(); ++f)
    for (int i = 0; i < kBins; ++i)
      if (raw[f] <= stumps[f][i]) bits.push_back(static_cast<std::uint16_t>(f * kBins + i));
}

namespace {
std::vector<Stumps> fit_rows(const std::vector<const std::vector<double>*>& rows, std::size_t dims) {
  std::vector<Stumps> out(dims);
  std::vector<double> col;
  for (std::size_t d = 0; d < dims; ++d) {
    col.clear();
    for (const auto* r : rows) col.push_back((*r)[d]);
    out[d] = bin_stumps(col);
  }
  return out;
}

const char* kFiles[] = {"binStumpsObj.txt", "binStumpsSkel.txt", "binStumpsObjObj.txt",
                        "binStumpsSkelObj.txt", "binStumpsTemporalObj.txt", "binStumpsTemporalSkel.txt"};
}  // namespace

BinStumps fit_bin_stumps(const std::vector<const VideoRaw*>& training) {
  std::vector<const std::vector<double>*> obj, skel, oo, os, to, ts;
  for (const auto* v : training) {
    for (const auto& s : v->segments) {
      for (const auto& o : s.object) obj.push_back(&o);
      skel.push_back(&s.skeleton);
      for (const auto& row : s.object_object)
        for (const auto& e : row) if (!e.empty()) oo.push_back(&e);
      for (const auto& e : s.object_skeleton) os.push_back(&e);
    }
    for (const auto& t : v->temporal) {
      for (const auto& o : t.object) to.push_back(&o);
      ts.push_back(&t.skeleton);
    }
  }
  if (skel.empty()) throw std::invalid_argument("no training segments to fit the bin thresholds on");
  BinStumps b;
  b.object = fit_rows(obj, kObjectRaw);
  b.skeleton = fit_rows(skel, skel.front()->size());
  b.object_object = fit_rows(oo, kObjectObjectRaw);
  b.object_skeleton = fit_rows(os, kObjectSkeletonRaw);
  b.temporal_object = fit_rows(to, kTemporalObjectRaw);
  b.temporal_skeleton = fit_rows(ts, kTemporalSkeletonRaw);
  return b;
}

void write_bin_stumps(const BinStumps& s, const fs::path& dir) {
  fs::create_directories(dir);
  const std::vector<Stumps>* blocks[] = {&s.object, &s.skeleton, &s.object_object,
                                         &s.object_skeleton, &s.temporal_object, &s.temporal_skeleton};
  for (int b = 0; b < 6; ++b) {
    std::string text;
    for (const auto& row : *blocks[b]) {
      for (int i = 0; i < kBins; ++i) text += (i ? "\t" : "") + raw::format_double(row[i]);
      text += "\n";
    }
    raw::write_text_file(dir / kFiles[b], text);
  }
}

BinStumps read_bin_stumps(const fs::path& dir) {
  BinStumps s;
  std::vector<Stumps>* blocks[] = {&s.object, &s.skeleton, &s.object_object,
                                   &s.object_skeleton, &s.temporal_object, &s.temporal_skeleton};
  const std::size_t expected[] = {kObjectRaw, 0, kObjectObjectRaw, kObjectSkeletonRaw, kTemporalObjectRaw, kTemporalSkeletonRaw};
  for (int b = 0; b < 6; ++b) {
    const fs::path file = dir / kFiles[b];
    const std::string text = raw::read_text_file(file);
    raw::LineCursor cur(text);
    std::string_view line;
    while (cur.next(line)) {
      if (raw::trim(line).empty()) continue;
      const raw::TextPosition at{&file, cur.line_number()};
      auto f = raw::split_fields(line, '\t');
      if (f.size() == 1) f = raw::split_fields(line, ',');
      if (f.size() != kBins) throw raw::ParseError(file, at.line, "", "expected 10 thresholds, got " + std::to_string(f.size()));
      Stumps row;
      for (int i = 0; i < kBins; ++i) row[i] = raw::parse_double(f[i], at, "threshold " + std::to_string(i + 1));
      blocks[b]->push_back(row);
    }
    const std::size_t n = blocks[b]->size();
    const bool ok = b == 1 ? (n == kSkeletonRaw || n == kSkeletonRawWithPose) : n == expected[b];
    if (!ok) throw raw::ParseError(file, 0, "", "has " + std::to_string(n) + " rows, expected " +
                                   (b == 1 ? std::string("63 or 103") : std::to_string(expected[b])));
  }
  return s;
}

}  // namespace afford::features
