#include "afford_learning/model/model_file.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "afford_dataset/labels.hpp"
#include "afford_files/atomic_write.hpp"
#include "afford_mrf/feature_map.hpp"

namespace afford::learning {
namespace {

template <std::size_t N>
std::string join(const std::array<std::string_view, N>& names) {
  std::string s;
  for (auto n : names) s += (s.empty() ? "" : " ") + std::string(n);
  return s;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Reads the model line by line; every getter names the field it expected.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : name_(file.string()), in_(file) {
    if (!in_) fail("cannot open the model file");
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw ModelError(name_, (line_no_ ? "line " + std::to_string(line_no_) + ": " : "") + problem);
  }
  // The rest of the next line after `key `.
  std::string field(const std::string& key) {
    std::string line;
    do {
      if (!std::getline(in_, line)) fail("file ends before '" + key + "' (truncated?)");
      ++line_no_;
    } while (!line.empty() && line[0] == '#');
    if (line.compare(0, key.size(), key) != 0 || (line.size() > key.size() && line[key.size()] != ' '))
      fail("expected '" + key + "', found '" + line.substr(0, 40) + "'");
    return line.size() > key.size() ? line.substr(key.size() + 1) : std::string();
  }
  template <class T>
  T parse(const std::string& text, const std::string& what) {
    std::istringstream is(text);
    T v;
    if (!(is >> v)) fail("bad value for " + what + ": '" + text + "'");
    return v;
  }
  std::istream& stream() { return in_; }
  int& line_no() { return line_no_; }

 private:
  std::string name_;
  std::ifstream in_;
  int line_no_ = 0;
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

std::string layout_text(const dataset::FeatureLayout& l) {
  std::ostringstream os;
  os << "max_objects=" << l.max_objects << " object_node=" << l.object_node
     << " sub_activity_node=" << l.sub_activity_node << " object_object=" << l.object_object
     << " object_sub_activity=" << l.object_sub_activity
     << " temporal_object=" << l.temporal_object
     << " temporal_sub_activity=" << l.temporal_sub_activity;
  return os.str();
}

std::string options_text(const mrf::ModelOptions& o) {
  std::ostringstream os;
  os << "object_nodes=" << o.object_nodes << " sub_activity_nodes=" << o.sub_activity_nodes
     << " object_object_edges=" << o.object_object_edges
     << " object_sub_activity_edges=" << o.object_sub_activity_edges
     << " temporal_edges=" << o.temporal_edges;
  return os.str();
}

// "a=1 b=2" -> values in the given key order; fails on a missing or extra key.
std::vector<std::string> keyed(Reader& r, const std::string& text,
                               const std::vector<std::string>& keys, const std::string& what) {
  const auto ws = words(text);
  if (ws.size() != keys.size())
    r.fail(what + ": expected " + std::to_string(keys.size()) + " fields, found " +
           std::to_string(ws.size()));
  std::vector<std::string> values;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (ws[k].compare(0, keys[k].size() + 1, keys[k] + "=") != 0)
      r.fail(what + ": expected '" + keys[k] + "=', found '" + ws[k] + "'");
    values.push_back(ws[k].substr(keys[k].size() + 1));
  }
  return values;
}

}  // namespace

void save_model(const MrfModel& m, const std::filesystem::path& file) {
  const int dim = mrf::FeatureMap(m.layout, m.options).dimension();
  if (static_cast<int>(m.w.size()) != dim)
    throw ModelError(file.string(), "refusing to save: " + std::to_string(m.w.size()) +
                                        " weights, the layout and variant need " +
                                        std::to_string(dim));
  {
    files::AtomicFile atomic(file);
    std::ostream& out = atomic.stream();
    out << "afford-mrf-model " << kModelFormatVersion << "\n"
        << "# SSVM weights of the CAD-120 MRF (layout: afford_mrf/feature_map.hpp) and how they were trained\n"
        << "layout " << layout_text(m.layout) << "\n"
        << "variant " << m.options.name() << "\n"
        << "options " << options_text(m.options) << "\n"
        << "dimension " << dim << "\n"
        << "sub_activities " << join(dataset::kSubActivityNames) << "\n"
        << "affordances " << join(dataset::kAffordanceNames) << "\n"
        << "activities " << join(dataset::kActivityNames) << "\n"
        << "segmentation " << m.segmentation << "\n"
        << "features_source " << m.features_source << "\n"
        << "training_videos " << m.training_videos.size();
    for (const auto& id : m.training_videos) out << " " << id;
    out << "\n"
        << "C " << number(m.C) << "\n"
        << "epsilon " << number(m.epsilon) << "\n"
        << "oracle " << m.oracle << "\n"
        << "training iterations=" << m.iterations << " converged=" << m.converged
        << " primal=" << number(m.primal) << " dual=" << number(m.dual) << "\n";
    int nnz = 0;
    for (double v : m.w) nnz += v != 0.0;
    out << "weights " << nnz << "\n";
    for (int i = 0; i < dim; ++i)
      if (m.w[i] != 0.0) out << i << " " << number(m.w[i]) << "\n";
    if (m.activity) {
      const auto& a = *m.activity;
      out << "activity_classifier C=" << number(a.C) << " loo_accuracy=" << number(a.loo_accuracy)
          << " classes=" << a.svm.num_classes() << " features=" << a.svm.num_features()
          << " bias=" << a.svm.bias() << " feature_set=" << a.features.describe() << "\n";
      out << "activity_weights";
      for (double v : a.svm.weights()) out << " " << number(v);
      out << "\n";
    } else {
      out << "activity_classifier none\n";
    }
    out << "end\n";
    try {
      atomic.commit();
    } catch (const files::FileWriteError& e) {
      throw ModelError(file.string(), "cannot write the model file: " + e.reason());
    }
  }
}

MrfModel load_model(const std::filesystem::path& file) {
  Reader r(file);
  MrfModel m;
  const auto magic = words(r.field("afford-mrf-model"));
  if (magic.size() != 1 || magic[0] != std::to_string(kModelFormatVersion))
    r.fail("format version '" + (magic.empty() ? "" : magic[0]) + "' is not the supported " +
           std::to_string(kModelFormatVersion));
  {
    const auto v = keyed(r, r.field("layout"),
                         {"max_objects", "object_node", "sub_activity_node", "object_object",
                          "object_sub_activity", "temporal_object", "temporal_sub_activity"},
                         "layout");
    int* dst[] = {&m.layout.max_objects,  &m.layout.object_node,
                  &m.layout.sub_activity_node, &m.layout.object_object,
                  &m.layout.object_sub_activity, &m.layout.temporal_object,
                  &m.layout.temporal_sub_activity};
    for (int k = 0; k < 7; ++k) {
      *dst[k] = r.parse<int>(v[k], "layout");
      if (*dst[k] <= 0) r.fail("layout sizes must be positive");
    }
  }
  const std::string variant = r.field("variant");
  {
    const auto v = keyed(r, r.field("options"),
                         {"object_nodes", "sub_activity_nodes", "object_object_edges",
                          "object_sub_activity_edges", "temporal_edges"},
                         "options");
    bool* dst[] = {&m.options.object_nodes, &m.options.sub_activity_nodes,
                   &m.options.object_object_edges, &m.options.object_sub_activity_edges,
                   &m.options.temporal_edges};
    for (int k = 0; k < 5; ++k) {
      if (v[k] != "0" && v[k] != "1") r.fail("options: switches are 0 or 1, found '" + v[k] + "'");
      *dst[k] = v[k] == "1";
    }
  }
  if (m.options.name() != variant)
    r.fail("variant '" + variant + "' does not match its switches (" + m.options.name() + ")");
  const int dim = r.parse<int>(r.field("dimension"), "dimension");
  const int expected = mrf::FeatureMap(m.layout, m.options).dimension();
  if (dim != expected)
    r.fail("dimension " + std::to_string(dim) + " does not match the layout and variant, which give " +
           std::to_string(expected));
  if (r.field("sub_activities") != join(dataset::kSubActivityNames))
    r.fail("the sub-activity label map differs from this build's (labels.hpp)");
  if (r.field("affordances") != join(dataset::kAffordanceNames))
    r.fail("the affordance label map differs from this build's (labels.hpp)");
  if (r.field("activities") != join(dataset::kActivityNames))
    r.fail("the high-level activity label map differs from this build's (labels.hpp)");
  m.segmentation = r.field("segmentation");
  m.features_source = r.field("features_source");
  {
    auto ids = words(r.field("training_videos"));
    if (ids.empty()) r.fail("training_videos: no count");
    const auto count = r.parse<std::size_t>(ids[0], "training_videos count");
    if (ids.size() != count + 1)
      r.fail("training_videos: count " + ids[0] + " but " + std::to_string(ids.size() - 1) + " ids");
    m.training_videos.assign(ids.begin() + 1, ids.end());
  }
  m.C = r.parse<double>(r.field("C"), "C");
  m.epsilon = r.parse<double>(r.field("epsilon"), "epsilon");
  m.oracle = r.field("oracle");
  {
    const auto v = keyed(r, r.field("training"), {"iterations", "converged", "primal", "dual"},
                         "training");
    m.iterations = r.parse<int>(v[0], "iterations");
    m.converged = v[1] == "1";
    m.primal = r.parse<double>(v[2], "primal");
    m.dual = r.parse<double>(v[3], "dual");
  }
  const int nnz = r.parse<int>(r.field("weights"), "weights count");
  if (nnz < 0 || nnz > dim) r.fail("weights: count " + std::to_string(nnz) + " outside [0, dimension]");
  m.w.assign(dim, 0.0);
  int last = -1;
  for (int k = 0; k < nnz; ++k) {
    std::string line;
    if (!std::getline(r.stream(), line))
      r.fail("file ends after " + std::to_string(k) + " of " + std::to_string(nnz) +
             " weights (truncated?)");
    ++r.line_no();
    std::istringstream is(line);
    int i;
    double v;
    std::string extra;
    if (!(is >> i >> v) || (is >> extra)) r.fail("bad weight line '" + line.substr(0, 40) + "'");
    if (i <= last || i >= dim)
      r.fail("weight index " + std::to_string(i) + " out of order or outside [0, " +
             std::to_string(dim) + ")");
    m.w[i] = v;
    last = i;
  }
  const auto act = r.field("activity_classifier");
  if (act != "none") {
    // Files without feature_set= (before the activity feature options) used fractions + the 10
    // occlusion chunks.
    const bool legacy = words(act).size() == 5;
    std::vector<std::string> keys = {"C", "loo_accuracy", "classes", "features", "bias"};
    if (!legacy) keys.push_back("feature_set");
    const auto v = keyed(r, act, keys, "activity_classifier");
    ActivityClassifier a;
    a.C = r.parse<double>(v[0], "activity C");
    a.loo_accuracy = r.parse<double>(v[1], "activity loo_accuracy");
    const int classes = r.parse<int>(v[2], "activity classes");
    const int features = r.parse<int>(v[3], "activity features");
    const bool bias = v[4] == "1";
    try {
      a.features = ActivityFeatureOptions::parse(legacy ? "frac,occ=10" : v[5]);
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
    if (classes != dataset::kNumActivities || features != activity_feature_count(a.features))
      r.fail("activity classifier has " + std::to_string(classes) + " classes x " +
             std::to_string(features) + " features; its feature set " + a.features.describe() +
             " has " + std::to_string(dataset::kNumActivities) + " x " +
             std::to_string(activity_feature_count(a.features)));
    std::vector<double> w;
    for (const auto& s : words(r.field("activity_weights"))) w.push_back(r.parse<double>(s, "activity weight"));
    const std::size_t want = static_cast<std::size_t>(classes) * (features + (bias ? 1 : 0));
    if (w.size() != want)
      r.fail("activity_weights: " + std::to_string(w.size()) + " values, expected " +
             std::to_string(want));
    a.svm = LinearMulticlass(std::move(w), classes, features, bias);
    m.activity = std::move(a);
  }
  r.field("end");
  return m;
}

void check_layout(const MrfModel& m, const dataset::FeatureLayout& layout,
                  const std::string& model_name, const std::string& what) {
  if (m.layout != layout)
    throw ModelError(model_name, "feature layout (" + layout_text(m.layout) + ") does not fit " +
                                     what + " (" + layout_text(layout) + ")");
}

void check_fits(const MrfModel& m, const dataset::Dataset& d, const std::string& model_name) {
  check_layout(m, d.layout, model_name, "the data " + d.source);
  for (const auto& v : d.videos)
    if (v.num_objects > m.layout.max_objects)
      throw ModelError(model_name, "video " + v.id + " of " + d.source + " has " +
                                       std::to_string(v.num_objects) +
                                       " objects, the model was built for at most " +
                                       std::to_string(m.layout.max_objects));
}

}  // namespace afford::learning
