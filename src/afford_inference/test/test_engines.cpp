// Engines against brute-force enumeration on small random MRFs with every node and edge kind,
// lp against qpbo, loss-augmented inference, thread safety.
#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <random>

#include "afford_inference/engine.hpp"
#include "afford_mrf/labeling.hpp"
#include "random_potentials.hpp"

namespace afford::inference {
namespace {

using testing::brute_force_map;
using testing::chain_dp_map;
using testing::random_potentials;

double tol(double x) { return 1e-7 * (1 + std::fabs(x)); }

struct Shape { int n, S; mrf::ModelOptions o; };

// Small enough to enumerate (<= ~2M labelings), covering all edge kinds.
std::vector<Shape> small_shapes() {
  return {{1, 1, mrf::ModelOptions::full()},  {1, 2, mrf::ModelOptions::full()},
          {2, 1, mrf::ModelOptions::full()},  {1, 3, mrf::ModelOptions::full()},
          {2, 2, mrf::ModelOptions::full()},  {3, 1, mrf::ModelOptions::full()},
          {2, 3, mrf::ModelOptions::object_only()}, {1, 5, mrf::ModelOptions::sub_activity_only()},
          {2, 2, mrf::ModelOptions::no_temporal()}, {2, 2, mrf::ModelOptions::no_object_object()},
          {1, 2, mrf::ModelOptions::nodes_only()}};
}

class Engines : public ::testing::TestWithParam<double> {};   // param: pairwise / unary scale

TEST_P(Engines, AgreeWithBruteForce) {
  std::mt19937 rng(1234 + static_cast<int>(GetParam() * 10));
  const auto exact = make_engine("exact"), glpk = make_engine("glpk"), lp = make_engine("lp"),
             qpbo = make_engine("qpbo");
  int trials = 0, integral_lp = 0, glpk_checked = 0;
  for (const auto& sh : small_shapes())
    for (int rep = 0; rep < 3; ++rep) {
      const auto p = random_potentials(rng, sh.n, sh.S, sh.o, 1.0, GetParam());
      std::vector<int> arg;
      const double map = brute_force_map(p, &arg);
      const std::string what = sh.o.name() + " n=" + std::to_string(sh.n) + " S=" + std::to_string(sh.S);
      const auto re = exact->solve(p);
      EXPECT_TRUE(re.certified) << what << " " << re.status;
      EXPECT_NEAR(re.score, map, tol(map)) << what;
      EXPECT_NEAR(mrf::score(p, re.labeling), re.score, tol(map)) << what;
      EXPECT_NEAR(re.bound, map, tol(map)) << what;
      // GLPK's branch and bound on the paper's (weak) linearisation takes seconds beyond a few
      // nodes on frustrated scores: it is checked where it finishes quickly.
      const std::size_t nodes = p.graph.nodes.size();
      if (nodes <= 4 || (GetParam() <= 0.2 && nodes <= 6)) {
        const auto rg = glpk->solve(p);
        EXPECT_TRUE(rg.certified) << what << " " << rg.status;
        EXPECT_NEAR(rg.score, map, tol(map)) << what;
        EXPECT_NEAR(mrf::score(p, rg.labeling), rg.score, tol(map)) << what;
        ++glpk_checked;
      }
      const auto rl = lp->solve(p), rq = qpbo->solve(p);
      ASSERT_TRUE(rl.relaxed && rq.relaxed);
      EXPECT_GE(rl.bound, map - tol(map)) << what;     // a relaxation bounds the MAP
      EXPECT_GE(rq.bound, map - tol(map)) << what;
      EXPECT_NEAR(rl.bound, rq.bound, tol(map)) << what << ": lp and qpbo optimum differ";
      EXPECT_NEAR(mrf::score(p, *rq.relaxed), rq.score, tol(map));
      for (const auto& row : rq.relaxed->node)
        for (double v : row) EXPECT_TRUE(v == 0 || v == 0.5 || v == 1) << v;
      if (rq.certified) {
        ++integral_lp;
        EXPECT_NEAR(rq.score, map, tol(map)) << what;
        EXPECT_NEAR(mrf::score(p, rq.labeling), map, tol(map)) << what;
      }
      if (rl.certified) {
        EXPECT_NEAR(rl.score, map, tol(map)) << what;
      }
      ++trials;
    }
  RecordProperty("integral_relaxations", integral_lp);
  EXPECT_EQ(trials, 33);
  EXPECT_GE(glpk_checked, 12);
}

// 0.2: unary-dominated (like trained weights); 1 and 3: frustrated, fractional LPs.
INSTANTIATE_TEST_SUITE_P(Scales, Engines, ::testing::Values(0.2, 1.0, 3.0));

TEST(Engines, LossAugmentedAgreeWithBruteForce) {
  std::mt19937 rng(99);
  const auto exact = make_engine("exact"), glpk = make_engine("glpk"), qpbo = make_engine("qpbo");
  for (int rep = 0; rep < 6; ++rep) {
    auto p = random_potentials(rng, 1, 2, mrf::ModelOptions::full(), 0.1, 0.05);
    dataset::Video v;
    v.id = "random";
    v.num_objects = 1;
    v.segments.resize(2);
    v.temporal.resize(1);
    std::uniform_int_distribution<int> a(0, 11), s(0, 9);
    for (auto& seg : v.segments) {
      seg.sub_activity = s(rng);
      seg.affordances = {rep % 2 ? -1 : a(rng)};
    }
    const auto truth = mrf::truth_of(v);
    mrf::add_loss_augmentation(p, v, truth);
    const double map = brute_force_map(p);
    EXPECT_NEAR(exact->solve(p).score, map, tol(map));
    EXPECT_NEAR(glpk->solve(p).score, map, tol(map));
    EXPECT_GE(qpbo->solve(p).bound, map - tol(map));
  }
}

// Long chains (too many labelings to enumerate) against the segment-state dynamic program,
// with temporal edges as strong as the node terms and stronger: the pairwise LP is loose there,
// so these run the segment search (candidate lists, Viterbi over them), not just a certificate.
TEST(Engines, ExactAgreesWithChainDynamicProgramOnLongChains) {
  std::mt19937 rng(4321);
  const auto exact = make_engine("exact");
  int searched = 0, runs = 0;
  for (double edge_sd : {0.3, 1.0, 3.0})
    for (const auto& [n, S] : {std::pair{1, 8}, {2, 4}, {1, 12}})
      for (const auto& o : {mrf::ModelOptions::full(), mrf::ModelOptions::no_object_object(),
                            mrf::ModelOptions::object_only()}) {
        const auto p = random_potentials(rng, n, S, o, 1.0, edge_sd);
        const double map = chain_dp_map(p);
        const auto r = exact->solve(p);
        const std::string what = o.name() + " n=" + std::to_string(n) + " S=" + std::to_string(S) +
                                 " edge sd " + std::to_string(edge_sd);
        ASSERT_TRUE(r.certified) << what << ": " << r.status;
        EXPECT_NEAR(r.score, map, tol(map)) << what;
        EXPECT_NEAR(mrf::score(p, r.labeling), map, tol(map)) << what;
        searched += r.status.find("segment search") != std::string::npos;
        ++runs;
      }
  EXPECT_EQ(runs, 27);
  EXPECT_GE(searched, 5) << "too few problems needed the segment search";
}

// The chain DP itself against enumeration, so the test above rests on something checked.
TEST(Engines, ChainDynamicProgramMatchesBruteForce) {
  std::mt19937 rng(17);
  for (int rep = 0; rep < 4; ++rep) {
    const auto p = random_potentials(rng, 1, 3, mrf::ModelOptions::full(), 1.0, 2.0);
    EXPECT_NEAR(chain_dp_map(p), brute_force_map(p), 1e-9);
  }
}

TEST(Engines, ExactRefusesASegmentWithTooManyNodes) {
  std::mt19937 rng(3);
  const auto p = random_potentials(rng, 8, 1, mrf::ModelOptions::full(), 1.0, 0.1);
  try {
    make_engine("exact")->solve(p);
    FAIL() << "9 nodes in one segment accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment 0"), std::string::npos) << e.what();
  }
}

// Graphs too big to enumerate: exact and glpk must still agree (3 objects, 2 segments).
TEST(Engines, ExactMatchesGlpkOnLargerGraphs) {
  std::mt19937 rng(5);
  const auto exact = make_engine("exact"), glpk = make_engine("glpk");
  for (int rep = 0; rep < 3; ++rep) {
    const auto p = random_potentials(rng, 3, 2, mrf::ModelOptions::full(), 1.0, 0.1);
    const auto re = exact->solve(p), rg = glpk->solve(p);
    ASSERT_TRUE(re.certified) << re.status;
    ASSERT_TRUE(rg.certified) << rg.status;
    EXPECT_NEAR(re.score, rg.score, tol(rg.score));
  }
}

TEST(Engines, ThreadSafe) {
  std::mt19937 rng(77);
  std::vector<mrf::Potentials> ps;
  for (int i = 0; i < 8; ++i)
    ps.push_back(random_potentials(rng, 1 + i % 2, 2, mrf::ModelOptions::full(), 1.0, 0.1));
  for (const auto& name : engine_names()) {
    const auto eng = make_engine(name);
    std::vector<double> seq;
    for (const auto& p : ps) seq.push_back(eng->solve(p).score);
    std::vector<std::future<double>> par;
    for (const auto& p : ps)
      par.push_back(std::async(std::launch::async, [&eng, &p] { return eng->solve(p).score; }));
    for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(par[i].get(), seq[i]) << name;
  }
}

TEST(Engines, UnknownNameListsTheKnownOnes) {
  try {
    make_engine("simplex");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exact, glpk, lp, qpbo"), std::string::npos) << e.what();
  }
}

TEST(Engines, GlpkTimeLimitFallsBackToLp) {
  std::mt19937 rng(8);
  const auto p = random_potentials(rng, 4, 6, mrf::ModelOptions::full(), 1.0, 3.0);
  EngineOptions o;
  o.time_limit_seconds = 0.05;
  const auto r = make_engine("glpk", o)->solve(p);
  if (!r.certified) {
    EXPECT_EQ(r.status.find("time limit"), 0u) << r.status;
    if (r.status.find("LP fallback, gap") != std::string::npos) {
      EXPECT_GE(r.bound, r.score);
    }
  }
  EXPECT_NEAR(mrf::score(p, r.labeling), r.score, tol(r.score));
  EXPECT_LT(r.seconds, 5.0);
}

}  // namespace
}  // namespace afford::inference
