// Experiments on the high-level activity classifier without retraining any SSVM: each fold's saved
// full model (afford evaluate's models/) labels every video once (exact MAP), then every
// combination of activity features x training set x formulation (Crammer-Singer, one-vs-rest,
// an RBF kernel approximated by random Fourier features) x standardisation is
// trained and scored per fold. The test subject is only ever scored: C is chosen by
// leave-one-subject-out over the 3 training subjects, validated on their held-out (cvfold)
// predictions, as at test time.
//
//   bench_activity [FEATURES_FOLDER] [--models DIR] [--folds DIR] [--jobs N]
//       [--features "frac,occ=10;frac,chunks=2,occ=10"] [--train cvfold,gt,gt+cvfold,...]
//       [--multiclass cs,ovr,rbfG] [--standardize 0,1] [--C 0.01,0.1,...] [--confusion] [--errors]
//
// Training sets (all from the 3 training subjects): cvfold = predictions for their 30 cvfold
// videos (the SSVM never saw them); all-pred = those plus the SSVM's own predictions for its 63
// training videos; gt = ground-truth labels of all 93; gt+cvfold, gt+all-pred = unions.
// With --inner DIR (models pair_AB.model, A < B, each an SSVM trained on the fold files of folds A
// and B only): xsubj = each training subject's 31 videos labelled by the SSVM of the two other
// training subjects (cross-subject errors, as the test subject's), C chosen by leave-one-subject-
// out validated on those same rows; xsubj+cvfold adds the cvfold predictions (still validated on
// the xsubj rows).
// "test on GT" is a diagnostic (the test subject's true labels as features), never a method.
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "afford_dataset/dataset.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_learning/model/activity_classifier.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"

using namespace afford;
using learning::ActivityFeatureOptions;
using learning::ActivitySet;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

enum class Role { Train, HeldOut, Test, Cross };

struct FoldData {
  int subject = 0;
  std::vector<const dataset::Video*> videos;
  std::vector<Role> role;
  std::vector<mrf::Labeling> predicted;
};

std::vector<double> features_of(const dataset::Video& v, const mrf::Labeling& y,
                                const ActivityFeatureOptions& o) {
  return learning::activity_features(y.sub_activity, y.affordance, v.occlusion, o);
}

// Random Fourier features (Rahimi & Recht 2007) of the standardised features: a linear SVM on
// them approximates an RBF-kernel SVM, exp(-gamma |x - y|^2), gamma = factor / dimension.
struct RandomFourier {
  std::vector<double> mean, sd, b;
  std::vector<std::vector<double>> w;
  RandomFourier(const std::vector<std::vector<double>>& rows, double factor, int D = 1000) {
    const std::size_t d = rows[0].size();
    mean.assign(d, 0.0);
    sd.assign(d, 0.0);
    for (const auto& r : rows)
      for (std::size_t f = 0; f < d; ++f) mean[f] += r[f] / rows.size();
    for (const auto& r : rows)
      for (std::size_t f = 0; f < d; ++f) sd[f] += (r[f] - mean[f]) * (r[f] - mean[f]) / rows.size();
    for (auto& s : sd) s = s > 1e-18 ? std::sqrt(s) : 1.0;
    std::mt19937 rng(12345);
    std::normal_distribution<double> g(0.0, std::sqrt(2.0 * factor / d));
    std::uniform_real_distribution<double> u(0.0, 2 * M_PI);
    w.assign(D, std::vector<double>(d));
    for (auto& row : w)
      for (auto& v : row) v = g(rng);
    for (int k = 0; k < D; ++k) b.push_back(u(rng));
  }
  std::vector<double> operator()(const std::vector<double>& x) const {
    std::vector<double> z(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      double t = b[k];
      for (std::size_t f = 0; f < x.size(); ++f) t += w[k][f] * (x[f] - mean[f]) / sd[f];
      z[k] = std::sqrt(2.0 / w.size()) * std::cos(t);
    }
    return z;
  }
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
double se(const std::vector<double>& v) {  // population SD / sqrt(n), as the metrics
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / v.size()) / std::sqrt(static_cast<double>(v.size()));
}

}  // namespace

int main(int argc, char** argv) {
  std::string features = evaluation::default_features_folder().string(),
              models = "results/groundtruth/models", folds, feature_list = "frac,occ=10",
              train_list = "cvfold", mc_list = "cs", std_list = "1", c_list, inner;  // the library defaults
  int jobs = 0;
  bool confusion = false, errors = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--models") models = next();
    else if (a == "--folds") folds = next();
    else if (a == "--inner") inner = next();
    else if (a == "--jobs") jobs = std::stoi(next());
    else if (a == "--features") feature_list = next();
    else if (a == "--train") train_list = next();
    else if (a == "--multiclass") mc_list = next();
    else if (a == "--standardize") std_list = next();
    else if (a == "--C") c_list = next();
    else if (a == "--confusion") confusion = true;
    else if (a == "--errors") errors = true;
    else if (a == "--help" || a == "-h") {
      std::cout << "bench_activity [FEATURES_FOLDER] [--models DIR] [--folds DIR] [--inner DIR] [--jobs N] "
                   "[--features F1;F2] [--train cvfold,all-pred,gt,gt+cvfold,gt+all-pred,xsubj,xsubj+cvfold] "
                   "[--multiclass cs,ovr,rbfG] [--standardize 0,1] [--C c1,c2,...] [--confusion] [--errors]\n";
      return 0;
    } else features = a;
  }
  const auto folds_dir = folds.empty() ? evaluation::default_folds_folder(features) : std::filesystem::path(folds);
  if (const auto missing = evaluation::missing_data(features, folds_dir)) {
    std::cerr << "bench_activity: " << *missing << "\n";
    return 2;
  }
  try {
    const auto data = dataset::read_features(features);
    const auto fl = dataset::read_folds(folds_dir, data);
    std::vector<FoldData> fd(4);
    for (int k = 0; k < 4; ++k) {
      const auto& fold = fl.folds[k];
      const auto file = std::filesystem::path(models) / ("full_fold" + std::to_string(k + 1) + ".model");
      const auto model = learning::load_model(file);
      learning::check_fits(model, data, file.string());
      fd[k].subject = fold.subject;
      auto add = [&](const std::vector<std::string>& ids, Role r) {
        for (const auto& id : ids)
          if (const auto* v = data.find(id); v && v->activity >= 0) {
            fd[k].videos.push_back(v);
            fd[k].role.push_back(r);
          }
      };
      add(fold.train, Role::Train);
      add(fold.held_out, Role::HeldOut);
      add(fold.test(), Role::Test);
      fd[k].predicted = learning::label_videos(model, fd[k].videos, "exact", jobs);
      if (!inner.empty())
        for (int j = 0; j < 4; ++j) {
          if (j == k) continue;
          // The SSVM of the two training subjects other than j labels all of subject j's videos.
          std::string pair;
          for (int o = 0; o < 4; ++o)
            if (o != k && o != j) pair += std::to_string(o + 1);
          const auto ifile = std::filesystem::path(inner) / ("pair_" + pair + ".model");
          const auto im = learning::load_model(ifile);
          learning::check_fits(im, data, ifile.string());
          std::vector<const dataset::Video*> vj;
          for (const auto* ids : {&fl.folds[j].fold, &fl.folds[j].cvfold})
            for (const auto& id : *ids)
              if (const auto* v = data.find(id); v && v->activity >= 0) vj.push_back(v);
          auto pj = learning::label_videos(im, vj, "exact", jobs);
          for (std::size_t i = 0; i < vj.size(); ++i) {
            fd[k].videos.push_back(vj[i]);
            fd[k].role.push_back(Role::Cross);
            fd[k].predicted.push_back(std::move(pj[i]));
          }
        }
      // Label accuracy per role: are the held-out predictions the activity SVM trains on as noisy
      // as the test subject's?
      std::array<int, 4> right{}, total{};
      for (std::size_t i = 0; i < fd[k].videos.size(); ++i) {
        const auto truth = mrf::truth_of(*fd[k].videos[i]);
        const int r = static_cast<int>(fd[k].role[i]);
        for (std::size_t s = 0; s < truth.sub_activity.size(); ++s, ++total[r])
          right[r] += truth.sub_activity[s] == fd[k].predicted[i].sub_activity[s];
      }
      std::fprintf(stderr, "fold %d: labelled %zu videos with %s; sub-activity accuracy: SSVM training videos %.1f, held-out (cvfold) %.1f, test subject %.1f, cross-subject (--inner) %.1f\n",
                   k + 1, fd[k].videos.size(), file.string().c_str(), 100.0 * right[0] / total[0],
                   100.0 * right[1] / total[1], 100.0 * right[2] / total[2],
                   total[3] ? 100.0 * right[3] / total[3] : 0.0);
    }

    learning::ActivityTrainingOptions base;
    if (!c_list.empty()) {
      base.C_grid.clear();
      for (const auto& c : split(c_list, ',')) base.C_grid.push_back(std::stod(c));
    }
    std::printf("| features | training set | multiclass | std | fold 1 | fold 2 | fold 3 | fold 4 | mean ± se | C per fold | inner LOSO (mean) | test on GT (diagnostic) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    // Per fold, every configuration's inner leave-one-subject-out accuracy and test accuracy, for
    // the nested selection at the end (the configuration chosen by inner accuracy alone).
    struct Outcome { std::string name; double inner, test; };
    std::array<std::vector<Outcome>, 4> outcomes;
    for (const auto& fdesc : split(feature_list, ';')) {
      const auto fo = ActivityFeatureOptions::parse(fdesc);
      for (const auto& scheme : split(train_list, ','))
        for (const auto& mc : split(mc_list, ','))
          for (const auto& st : split(std_list, ',')) {
            auto to = base;
            to.multiclass = mc == "ovr" ? learning::Multiclass::OneVsRest : learning::Multiclass::CrammerSinger;
            to.standardize = st == "1";
            const bool gt = scheme.rfind("gt", 0) == 0;
            const bool cv = scheme == "cvfold" || scheme == "gt+cvfold" || scheme == "all-pred" || scheme == "gt+all-pred";
            const bool resub = scheme == "all-pred" || scheme == "gt+all-pred";
            const bool xs = scheme == "xsubj" || scheme == "xsubj+cvfold";
            const bool xs_cv = scheme == "xsubj+cvfold";
            if (xs && inner.empty()) throw std::invalid_argument("training set '" + scheme + "' needs --inner");
            if (!gt && !cv && !xs) throw std::invalid_argument("unknown training set '" + scheme + "'");
            std::vector<double> acc, acc_gt, inner;
            std::string cs;
            std::vector<std::vector<int>> conf(dataset::kNumActivities, std::vector<int>(dataset::kNumActivities, 0));
            for (int k = 0; k < 4; ++k) {
              const auto& f = fd[k];
              ActivitySet train, val;
              std::vector<std::size_t> test;
              for (std::size_t i = 0; i < f.videos.size(); ++i) {
                const auto& v = *f.videos[i];
                if (f.role[i] == Role::Test) { test.push_back(i); continue; }
                const auto pred = features_of(v, f.predicted[i], fo);
                if (xs) {  // validated on the cross-subject rows only
                  if (f.role[i] == Role::Cross) {
                    train.add(pred, v.activity, v.subject);
                    val.add(pred, v.activity, v.subject);
                  } else if (xs_cv && f.role[i] == Role::HeldOut) {
                    train.add(pred, v.activity, v.subject);
                  }
                  continue;
                }
                if (f.role[i] == Role::Cross) continue;
                if (gt) train.add(features_of(v, mrf::truth_of(v), fo), v.activity, v.subject);
                if ((cv && f.role[i] == Role::HeldOut) || (resub && f.role[i] == Role::Train))
                  train.add(pred, v.activity, v.subject);
                if (f.role[i] == Role::HeldOut) val.add(pred, v.activity, v.subject);
              }
              // "rbfG": Crammer-Singer on random Fourier features, gamma = G / dimension.
              std::optional<RandomFourier> rff;
              if (mc.rfind("rbf", 0) == 0) {
                rff.emplace(train.x, std::stod(mc.substr(3)));
                for (auto* set : {&train, &val})
                  for (auto& r : set->x) r = (*rff)(r);
                to.standardize = false;
              }
              auto map = [&](std::vector<double> x) { return rff ? (*rff)(x) : x; };
              const auto clf = learning::train_activity_classifier(train, val, to);
              int right = 0, right_gt = 0;
              for (auto i : test) {
                const auto& v = *f.videos[i];
                const int p = clf.predict(map(features_of(v, f.predicted[i], fo)));
                right += p == v.activity;
                if (errors && p != v.activity) {
                  // How good were the labels the classifier saw for the videos it got wrong?
                  const auto truth = mrf::truth_of(v);
                  int sub_ok = 0, aff_ok = 0, aff_n = 0;
                  for (std::size_t s = 0; s < v.segments.size(); ++s) {
                    sub_ok += f.predicted[i].sub_activity[s] == truth.sub_activity[s];
                    for (int o = 0; o < v.num_objects; ++o, ++aff_n)
                      aff_ok += f.predicted[i].affordance[s][o] == truth.affordance[s][o];
                  }
                  const auto gt_pred = clf.predict(map(features_of(v, truth, fo)));
                  std::fprintf(stderr, "  fold %d %s true %s predicted %s (from GT labels: %s); sub-activities %d/%zu, affordances %d/%d right\n",
                               k + 1, v.id.c_str(), std::string(dataset::kActivityNames[v.activity]).c_str(),
                               std::string(dataset::kActivityNames[p]).c_str(),
                               std::string(dataset::kActivityNames[gt_pred]).c_str(), sub_ok,
                               v.segments.size(), aff_ok, aff_n);
                }
                ++conf[p][v.activity];
                right_gt += clf.predict(map(features_of(v, mrf::truth_of(v), fo))) == v.activity;
              }
              acc.push_back(100.0 * right / test.size());
              inner.push_back(100.0 * clf.loo_accuracy);
              outcomes[k].push_back({fo.describe() + " | " + scheme + " | " + mc + " | " + st,
                                     inner.back(), acc.back()});
              acc_gt.push_back(100.0 * right_gt / test.size());
              std::ostringstream c;
              c << clf.C;
              cs += (k ? "/" : "") + c.str();
            }
            std::printf("| %s | %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f ± %.1f | %s | %.1f | %.1f |\n",
                        fo.describe().c_str(), scheme.c_str(), mc.c_str(), st.c_str(), acc[0], acc[1],
                        acc[2], acc[3], mean(acc), se(acc), cs.c_str(), mean(inner), mean(acc_gt));
            if (confusion) {
              std::printf("\nconfusion (rows predicted, columns true, 4 folds):\n");
              for (int p = 0; p < dataset::kNumActivities; ++p) {
                std::printf("%20s", std::string(dataset::kActivityNames[p]).c_str());
                for (int t = 0; t < dataset::kNumActivities; ++t) std::printf(" %3d", conf[p][t]);
                std::printf("\n");
              }
              std::printf("\n");
            }
            std::fflush(stdout);
          }
    }
    // Nested selection: per fold the configuration with the best inner accuracy (first listed on
    // ties), scored on the test subject; the only figure here free of choosing on test results.
    std::vector<double> nested;
    std::printf("\nnested selection (per fold, the configuration with the best inner LOSO accuracy):\n");
    for (int k = 0; k < 4; ++k) {
      const Outcome* best = nullptr;
      for (const auto& o : outcomes[k])
        if (!best || o.inner > best->inner) best = &o;
      nested.push_back(best->test);
      std::printf("  fold %d: %s (inner %.1f) -> test %.1f\n", k + 1, best->name.c_str(), best->inner, best->test);
    }
    std::printf("  mean %.1f ± %.1f\n", mean(nested), se(nested));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_activity: " << e.what() << "\n";
    return 1;
  }
}
