// `afford bench inference FEATURES`: time the MAP engines on every video of a features folder
// with the same potentials, print per-engine statistics, the glpk/exact ratio measured in this
// run, and check that the engines reach the same score on every video.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "afford_dataset/mat_file.hpp"
#include "afford_inference/engine.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/potentials.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace afford::cli {
namespace bench_inference_verb {

struct Options {
  std::string features;
  std::string model;
  std::string engines = "exact,glpk";
  double weights_scale = 0.01;
  double edge_scale = 1.0;
  double time_limit = 300;
  unsigned seed = 1;
  int max_videos = 0;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The weights of the model folder or file `path` (model_folder.hpp) if it is a full model of
// this layout; ExitError otherwise.
std::vector<double> full_model_weights(const std::string& path, int dimension) {
  learning::MrfModel m;
  try {
    m = learning::load_model_folder(path).model;
  } catch (const std::exception& e) {
    throw ExitError{2, e.what()};
  }
  if (m.options != mrf::ModelOptions::full() || static_cast<int>(m.w.size()) != dimension)
    throw ExitError{2, path + ": not a full model of this layout (" + m.options.name() + ", " +
                           std::to_string(m.w.size()) + " weights)"};
  return m.w;
}

std::vector<double> load_weights(const std::string& path, int dimension) {
  if (std::filesystem::is_directory(path)) return full_model_weights(path, dimension);
  std::ifstream in(path);
  if (!in) throw ExitError{2, "cannot open model file " + path};
  {  // a model file written by `afford train` (afford_learning/model/model_file.hpp)?
    std::string first;
    while (std::getline(in, first) && first.find_first_not_of(" \t\r") == std::string::npos) {}
    const auto at = first.find_first_not_of(" \t\r");
    const bool numeric = at != std::string::npos &&
                         (std::isdigit(static_cast<unsigned char>(first[at])) || first[at] == '-' ||
                          first[at] == '+' || first[at] == '.' || first[at] == '#');
    if (!numeric) return full_model_weights(path, dimension);
    in.clear();
    in.seekg(0);
  }
  std::vector<double> w;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    try {
      std::size_t used = 0;
      w.push_back(std::stod(line.substr(first), &used));
    } catch (const std::exception&) {
      throw ExitError{2, path + ":" + std::to_string(line_no) + ": not a number: '" + line + "'"};
    }
  }
  if (static_cast<int>(w.size()) != dimension)
    throw ExitError{2, path + ": " + std::to_string(w.size()) + " weights, the full model has " +
                           std::to_string(dimension)};
  return w;
}

// iid normal weights: node blocks sd = scale, edge blocks sd = scale * edge_scale.
std::vector<double> random_weights(const mrf::FeatureMap& fm, double scale, double edge_scale,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> w(fm.dimension());
  const auto& o = fm.offsets();
  const int edge_start = o.object_object >= 0 ? o.object_object
                         : o.object_sub_activity >= 0 ? o.object_sub_activity
                         : o.temporal_object >= 0 ? o.temporal_object
                         : o.temporal_sub_activity >= 0 ? o.temporal_sub_activity
                                                        : fm.dimension();
  std::normal_distribution<double> node(0, scale), edge(0, scale * edge_scale);
  for (int i = 0; i < fm.dimension(); ++i) w[i] = i < edge_start ? node(rng) : edge(rng);
  return w;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

void run(const Options& opt) {
  const auto names = split(opt.engines);
  if (names.empty()) throw ExitError{2, "--engines: no engine named"};
  inference::EngineOptions eo;
  eo.time_limit_seconds = opt.time_limit;
  eo.seed = opt.seed;
  std::vector<std::unique_ptr<inference::Engine>> engines;
  try {
    for (const auto& n : names) engines.push_back(inference::make_engine(n, eo));
  } catch (const std::invalid_argument& e) {
    throw ExitError{2, std::string("--engines: ") + e.what()};
  }
  dataset::Dataset ds;
  try {
    ds = dataset::read_features(opt.features);
  } catch (const std::exception& e) {
    throw ExitError{1, e.what()};
  }
  const mrf::FeatureMap fm(ds.layout, mrf::ModelOptions::full());
  std::vector<double> w;
  std::string weights_note;
  if (!opt.model.empty()) {
    w = load_weights(opt.model, fm.dimension());
    weights_note = "weights from " + opt.model;
  } else {
    w = random_weights(fm, opt.weights_scale, opt.edge_scale, opt.seed);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "random weights N(0, %g^2) per entry (edge blocks x%g), seed %u", opt.weights_scale,
                  opt.edge_scale, opt.seed);
    weights_note = buf;
  }
  const std::size_t nv = opt.max_videos > 0
                             ? std::min<std::size_t>(opt.max_videos, ds.videos.size())
                             : ds.videos.size();
  std::cout << "bench inference: " << ds.source << ", " << nv << " videos, " << weights_note
            << ", time limit " << opt.time_limit << " s\n";
  // wall-clock (the engines' own timing) and this process's CPU time: on a loaded machine the
  // wall time of a millisecond solve is mostly waiting, its CPU time is the work
  std::vector<std::vector<double>> secs(engines.size()), cpu(engines.size());
  std::vector<int> certified(engines.size(), 0);
  std::vector<double> ratios, cpu_ratios;   // glpk / exact per video
  const int ie = static_cast<int>(std::find(names.begin(), names.end(), "exact") - names.begin());
  const int ig = static_cast<int>(std::find(names.begin(), names.end(), "glpk") - names.begin());
  const bool compare = ie < static_cast<int>(names.size()) && ig < static_cast<int>(names.size());
  int mismatches = 0, segments = 0;
  for (std::size_t k = 0; k < nv; ++k) {
    const auto& v = ds.videos[k];
    segments += static_cast<int>(v.segments.size());
    const mrf::Potentials p = mrf::build_potentials(v, fm, w);
    std::vector<inference::Result> res;
    for (std::size_t e = 0; e < engines.size(); ++e) {
      const std::clock_t c0 = std::clock();
      res.push_back(engines[e]->solve(p));
      cpu[e].push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      secs[e].push_back(res.back().seconds);
      certified[e] += res.back().certified;
    }
    std::fprintf(stderr, "[%zu/%zu] %s n=%d S=%zu", k + 1, nv, v.id.c_str(), v.num_objects,
                 v.segments.size());
    for (std::size_t e = 0; e < engines.size(); ++e)
      std::fprintf(stderr, "  %s %.3f ms (cpu %.3f) [%s]", names[e].c_str(), res[e].seconds * 1e3,
                   cpu[e].back() * 1e3, res[e].status.c_str());
    std::fprintf(stderr, "\n");
    if (compare) {
      const auto& a = res[ie];
      const auto& b = res[ig];
      ratios.push_back(b.seconds / std::max(a.seconds, 1e-9));
      cpu_ratios.push_back(cpu[ig].back() / std::max(cpu[ie].back(), 1e-6));   // clock() ticks 1 us
      const double tol = 1e-6 * (1 + std::fabs(b.score));
      std::string problem;
      if (!a.certified) problem = "exact not certified (" + a.status + ")";
      else if (b.certified && std::fabs(a.score - b.score) > tol) problem = "scores differ";
      else if (!b.certified && std::isfinite(b.bound) && a.score < b.score - tol)
        problem = "glpk (uncertified) beats exact";   // (no bound: glpk has no labeling at all)
      else if (!b.certified) problem = "glpk not optimal: " + b.status;
      if (!problem.empty()) {
        ++mismatches;
        std::printf("MISMATCH video %s: exact %.12g (%s), glpk %.12g (%s): %s\n", v.id.c_str(),
                    a.score, a.status.c_str(), b.score, b.status.c_str(), problem.c_str());
      }
    }
  }
  std::printf("\n%zu videos, %d segments\n", nv, segments);
  auto table = [&](const char* what, const std::vector<std::vector<double>>& t) {
    std::printf("%s\n%-8s %12s %12s %12s %12s %10s\n", what, "engine", "median ms", "p90 ms",
                "max ms", "mean ms", "certified");
    for (std::size_t e = 0; e < engines.size(); ++e) {
      double mean = 0;
      for (double s : t[e]) mean += s;
      mean /= std::max<std::size_t>(1, t[e].size());
      std::printf("%-8s %12.3f %12.3f %12.3f %12.3f %6d/%zu\n", names[e].c_str(),
                  1e3 * quantile(t[e], 0.5), 1e3 * quantile(t[e], 0.9), 1e3 * quantile(t[e], 1.0),
                  1e3 * mean, certified[e], t[e].size());
    }
  };
  auto ratio_lines = [&](const char* what, const std::vector<std::vector<double>>& t,
                         const std::vector<double>& r) {
    std::printf("ratio glpk/exact%s: %.0fx\n", what, quantile(r, 0.5));
    std::printf("ratio glpk/exact%s worst case (smallest per-video ratio): %.0fx\n", what,
                *std::min_element(r.begin(), r.end()));
    std::printf("ratio glpk/exact%s of the max times: %.0fx\n", what,
                quantile(t[ig], 1.0) / std::max(quantile(t[ie], 1.0), 1e-9));
  };
  table("wall-clock time per video:", secs);
  table("CPU time per video (this process):", cpu);
  if (compare && !ratios.empty()) {
    ratio_lines("", secs, ratios);
    ratio_lines(" (CPU time)", cpu, cpu_ratios);
    if (mismatches == 0)
      std::printf("same score on every video: yes (%zu videos)\n", ratios.size());
    else
      std::printf("same score on every video: NO, %d mismatches (listed above)\n", mismatches);
  }
}

void add_bench_inference(CLI::App& root) {
  auto opt = std::make_shared<Options>();
  auto* cmd = bench_command(root)->add_subcommand(
      "inference",
      "Time the MAP inference engines on every video of a features folder.\n"
      "Same potentials for every engine; prints per engine the time per video (median, p90,\n"
      "max, mean), 'ratio glpk/exact: <N>x' (median over videos of the per-video ratio, both\n"
      "measured in this run), the worst-case ratio, the same for CPU time (clock(): on a loaded\n"
      "machine the wall time of a short solve is mostly waiting), and whether exact and glpk reach the same\n"
      "score on every video (mismatches are listed).\n"
      "Weights: --model PATH, a model folder or file written by `afford train` (full variant) or a plain text\n"
      "file with one weight per line (107,020 for the full model on the released features;\n"
      "'#' lines skipped), else random weights: every entry\n"
      "iid N(0, S^2) with S = --weights-scale (edge blocks scaled by --edge-scale). The MAP is\n"
      "invariant to the overall scale; --edge-scale < 1 mimics trained models whose node terms\n"
      "dominate.");
  cmd->add_option("features", opt->features, "features folder (CAD120.mat inside), .mat file or text-format list")
      ->required();
  cmd->add_option("--model", opt->model, "model folder or file of `afford train`, or one weight per line");
  cmd->add_option("--engines", opt->engines, "comma-separated engines: exact, glpk, lp, qpbo")
      ->capture_default_str();
  cmd->add_option("--weights-scale", opt->weights_scale, "sd of the random weights")
      ->capture_default_str();
  cmd->add_option("--edge-scale", opt->edge_scale,
                  "sd of the random edge-block weights relative to the node blocks")
      ->capture_default_str();
  cmd->add_option("--time-limit", opt->time_limit, "time cap per video and engine, seconds")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "random weights and tie-breaking seed")->capture_default_str();
  cmd->add_option("--videos", opt->max_videos, "only the first N videos (0 = all)")
      ->capture_default_str();
  cmd->callback([opt] { run(*opt); });
}

AFFORD_REGISTER_VERB("bench inference", add_bench_inference);

}  // namespace bench_inference_verb
}  // namespace afford::cli
