// DetectorModel: scoring and the versioned text file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "afford_perception/detector.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"
#include "features.hpp"

namespace afford::perception {

namespace {
constexpr const char* kMagic = "afford_detector";
// Probability from an SVM margin: a fixed Platt sigmoid (margin 0 -> 0.5, +-1 -> 0.95 / 0.05).
constexpr double kPlattSlope = 3.0;

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t j = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > j) out.push_back(line.substr(j, i - j));
  }
  return out;
}

void put(std::string& out, float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.9g", static_cast<double>(v));  // 9 digits: a float reads back exactly
  out += buf;
}

// Reads the model file line by line, with errors naming the file, line and field.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : file_(file), text_(raw::read_text_file(file)), cursor_(text_) {}
  // The next non-empty line, which must start with `key` and have `count` more words (-1: any).
  std::vector<std::string_view> line(const std::string& key, long count = -1) {
    std::string_view l;
    do {
      if (!cursor_.next(l)) throw raw::ParseError(file_, cursor_.line_number(), key, "file ends before '" + key + "'");
    } while (words(l).empty());
    auto w = words(l);
    if (w[0] != key)
      throw raw::ParseError(file_, cursor_.line_number(), key, "expected '" + key + "', found '" + std::string(w[0]) + "'");
    if (count >= 0 && static_cast<long>(w.size()) - 1 != count)
      throw raw::ParseError(file_, cursor_.line_number(), key, "expected " + std::to_string(count) + " values, found " +
                                                                   std::to_string(w.size() - 1));
    w.erase(w.begin());
    return w;
  }
  double number(std::string_view s, const std::string& field) const {
    const double v = raw::parse_double(s, {&file_, cursor_.line_number()}, field);
    if (!std::isfinite(v)) throw raw::ParseError(file_, cursor_.line_number(), field, "not a finite number");
    return v;
  }
  int integer(std::string_view s, const std::string& field, int lo, int hi) const {
    const int v = raw::parse_int(s, {&file_, cursor_.line_number()}, field);
    if (v < lo || v > hi)
      throw raw::ParseError(file_, cursor_.line_number(), field, std::to_string(v) + " is outside " + std::to_string(lo) +
                                                                    ".." + std::to_string(hi));
    return v;
  }
  std::vector<float> floats(const std::vector<std::string_view>& w, std::size_t from, const std::string& field) const {
    std::vector<float> out;
    out.reserve(w.size() - from);
    for (std::size_t i = from; i < w.size(); ++i) out.push_back(static_cast<float>(number(w[i], field)));
    return out;
  }
  void fail(const std::string& field, const std::string& problem) const {
    throw raw::ParseError(file_, cursor_.line_number(), field, problem);
  }

 private:
  std::filesystem::path file_;
  std::string text_;
  raw::LineCursor cursor_;
};
}  // namespace

std::vector<double> DetectorModel::svm_scores(const std::vector<float>& x) const {
  std::vector<double> out(classes_.size(), 0.0);
  if (x.size() != mean_.size()) return out;
  std::vector<float> z(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) z[i] = (x[i] - mean_[i]) * inv_scale_[i];
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    double m = bias_[c];
    for (std::size_t i = 0; i < z.size(); ++i) m += double(weights_[c][i]) * z[i];
    out[c] = 1.0 / (1.0 + std::exp(-kPlattSlope * m));
  }
  return out;
}

std::vector<double> DetectorModel::knn_scores(const std::vector<float>& h) const {
  std::vector<double> out(classes_.size(), 0.0);
  if (h.size() != static_cast<std::size_t>(detail::kVfhDims)) return out;
  std::vector<std::vector<double>> dist(classes_.size());
  for (std::size_t s = 0; s < vfh_.size(); ++s) {
    double d = 0;
    for (int i = 0; i < detail::kVfhDims; ++i) d += std::abs(double(vfh_[s][i]) - h[i]);
    dist[vfh_class_[s]].push_back(d);
  }
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    auto& d = dist[c];
    if (d.empty()) continue;
    const std::size_t k = std::min<std::size_t>(std::max(1, knn_k_), d.size());
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    double mean = 0;
    for (std::size_t i = 0; i < k; ++i) mean += d[i];
    mean /= double(k);
    out[c] = knn_d0_ / (knn_d0_ + mean);  // the inverse distance, 1 at distance 0, 1/2 at d0
  }
  return out;
}

void DetectorModel::save(const std::filesystem::path& file) const {
  std::string out = std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
  out += "appearance_dims " + std::to_string(mean_.size()) + "\nvfh_dims " + std::to_string(detail::kVfhDims) + "\n";
  out += "classes " + std::to_string(classes_.size());
  for (const auto& c : classes_) {
    if (c.empty() || c.find_first_of(" \t\r\n") != std::string::npos)
      throw std::invalid_argument("detector class name '" + c + "' is empty or has white space");
    out += " " + c;
  }
  out += "\nmean";
  for (float v : mean_) put(out, v);
  out += "\ninv_scale";
  for (float v : inv_scale_) put(out, v);
  out += "\n";
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    out += "svm " + classes_[c];
    put(out, bias_[c]);
    for (float v : weights_[c]) put(out, v);
    out += "\n";
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "knn %d %.17g %zu\n", knn_k_, knn_d0_, vfh_.size());
  out += buf;
  for (std::size_t s = 0; s < vfh_.size(); ++s) {
    out += "vfh " + std::to_string(vfh_class_[s]);
    for (float v : vfh_[s]) put(out, v);
    out += "\n";
  }
  out += "end\n";
  raw::write_text_file(file, out);
}

DetectorModel DetectorModel::load(const std::filesystem::path& file) {
  Reader r(file);
  DetectorModel m;
  {
    std::string_view first;
    const auto head = r.line(kMagic, 1);
    first = head[0];
    const int version = r.integer(first, "version", 0, 1 << 30);
    if (version != kVersion)
      r.fail("version", "detector model version " + std::to_string(version) + ", this build reads version " +
                            std::to_string(kVersion) + " (retrain with afford train-detector)");
  }
  const int dims = r.integer(r.line("appearance_dims", 1)[0], "appearance_dims", 1, 1 << 20);
  if (dims != detail::kAppearanceDims)
    r.fail("appearance_dims", std::to_string(dims) + " appearance features, this build computes " +
                                  std::to_string(detail::kAppearanceDims));
  const int vfh_dims = r.integer(r.line("vfh_dims", 1)[0], "vfh_dims", 1, 1 << 20);
  if (vfh_dims != detail::kVfhDims) r.fail("vfh_dims", "VFH has " + std::to_string(detail::kVfhDims) + " bins");
  const auto cls = r.line("classes");
  if (cls.empty()) r.fail("classes", "no class count");
  const int n = r.integer(cls[0], "classes", 1, 10000);
  if (static_cast<int>(cls.size()) != n + 1)
    r.fail("classes", std::to_string(n) + " classes announced, " + std::to_string(cls.size() - 1) + " named");
  for (int c = 0; c < n; ++c) m.classes_.emplace_back(cls[c + 1]);
  m.mean_ = r.floats(r.line("mean", dims), 0, "mean");
  m.inv_scale_ = r.floats(r.line("inv_scale", dims), 0, "inv_scale");
  for (int c = 0; c < n; ++c) {
    const auto w = r.line("svm", dims + 2);
    if (w[0] != m.classes_[c])
      r.fail("svm", "weights for '" + std::string(w[0]) + "' where class " + std::to_string(c + 1) + " is '" +
                        m.classes_[c] + "'");
    m.bias_.push_back(static_cast<float>(r.number(w[1], "svm bias")));
    m.weights_.push_back(r.floats(w, 2, "svm weight"));
  }
  const auto knn = r.line("knn", 3);
  m.knn_k_ = r.integer(knn[0], "knn k", 1, 1000);
  m.knn_d0_ = r.number(knn[1], "knn d0");
  if (m.knn_d0_ <= 0) r.fail("knn d0", "must be > 0");
  const int samples = r.integer(knn[2], "knn samples", 0, 10000000);
  for (int s = 0; s < samples; ++s) {
    const auto w = r.line("vfh", vfh_dims + 1);
    m.vfh_class_.push_back(r.integer(w[0], "vfh class", 0, n - 1));
    m.vfh_.push_back(r.floats(w, 1, "vfh bin"));
  }
  r.line("end", 0);
  return m;
}

}  // namespace afford::perception
