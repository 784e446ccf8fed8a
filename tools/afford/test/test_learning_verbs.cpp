// `afford evaluate`, `afford train`, `afford label` as a user runs them: missing data, bad
// arguments, damaged models, and labeling real videos with a saved model.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <afford_test_support/run_command.hpp>

#include <afford_test_support/cad120.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "afford_dataset/body_units.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using Run = afford::testing::CommandResult;

Run run(const std::string& args) {
  return afford::testing::run_command(std::string(AFFORD_BIN) + " " + args);
}

using afford::testing::TempDir;

}  // namespace

TEST(LearningVerbs, EvaluateWithoutDataSaysWhatItNeedsInOneLine) {
  TempDir tmp;
  const auto r = run("evaluate " + (tmp.path / "nothing").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no CAD-120 features at"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("CAD120.mat"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(LearningVerbs, EvaluateRejectsUnknownRows) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth");
  const auto r = run("evaluate " + features.string() + " --rows full,bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown row 'bogus'"), std::string::npos) << r.out;
}

TEST(LearningVerbs, HelpExplainsEachVerb) {
  for (const char* verb : {"evaluate", "train", "label"}) {
    const auto r = run(std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.out.find("FEATURES_FOLDER"), std::string::npos) << verb << ": " << r.out;
  }
}

TEST(LearningVerbs, LabelUsesASavedModelAndRefusesADamagedOne) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth/CAD120.mat");
  TempDir tmp;
  // A model for the released layout (all-zero weights: every label ties, the engine picks one).
  afford::learning::MrfModel m;
  m.w.assign(afford::mrf::FeatureMap(m.layout, m.options).dimension(), 0.0);
  m.w[0] = 1.0;  // object node feature 0 for class 0 ("movable")
  m.segmentation = "groundtruth";
  const auto model = tmp.path / "m.model";
  afford::learning::save_model(m, model);
  const auto ok = run("label " + model.string() + " " + features.parent_path().string() +
                      " --video 0510175829");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("video 0510175829"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("segment  1"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("node labels agree"), std::string::npos) << ok.out;

  // Damaged copy: the dimension line no longer matches the layout.
  std::ifstream in(model);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find("dimension ");
  text.replace(at, text.find('\n', at) - at, "dimension 12");
  const auto bad = tmp.path / "bad.model";
  std::ofstream(bad) << text;
  const auto refused = run("label " + bad.string() + " " + features.parent_path().string());
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.out.find(bad.string()), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("dimension 12 does not match"), std::string::npos) << refused.out;

  const auto unknown = run("label " + model.string() + " " + features.parent_path().string() +
                           " --video 9999999999");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("9999999999"), std::string::npos) << unknown.out;
}

TEST(LearningVerbs, LabelTakesAModelFolderAndRefusesADamagedOne) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth/CAD120.mat");
  TempDir tmp;
  afford::learning::MrfModel m;
  m.w.assign(afford::mrf::FeatureMap(m.layout, m.options).dimension(), 0.0);
  m.w[0] = 1.0;
  m.segmentation = "groundtruth";
  m.features_source = features.string();  // the released features: no bin thresholds
  m.training_videos = {"0510175829"};
  const auto folder = tmp.path / "model";
  const afford::learning::TrainingRecord record;
  afford::learning::save_model_folder(folder, m, record);
  const auto ok = run("label " + folder.string() + " " + features.parent_path().string() +
                      " --video 0510175829");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("segment  1"), std::string::npos) << ok.out;

  // One weight edited after training: the manifest's checksum no longer matches.
  const auto file = folder / afford::learning::kModelFile;
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::string text = ss.str();
  text.replace(text.find("\n0 1\n"), 5, "\n0 2\n");
  std::ofstream(file) << text;
  const auto refused = run("label " + folder.string() + " " + features.parent_path().string());
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.out.find(file.string()), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("differs from the manifest"), std::string::npos) << refused.out;
}

TEST(LearningVerbs, TrainWritesAModelFolderOrAPlainFile) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds, "folds");
  TempDir tmp;
  // Features with bin thresholds beside them, as afford featurize writes them.
  const auto features = tmp.path / "features";
  fs::create_directories(features);
  fs::create_symlink(mat, features / "CAD120.mat");
  std::ofstream(features / "binStumpsObj.txt") << "1\t2\t3\t4\t5\t6\t7\t8\t9\t10\n";
  afford::dataset::write_hand_frame(features, true);
  afford::dataset::write_body_units(features, true);
  // A short run (3 planes, one subject): the files, not the weights, are under test.
  const std::string train = "train " + features.string() + " --folds " + folds.string() +
                            " --subjects 2 --activity-training cvfold --max-iterations 3 -q -j 2 -o ";
  const auto file = run(train + (tmp.path / "m.txt").string());
  ASSERT_EQ(file.code, 0) << file.out;
  const auto folder = run(train + (tmp.path / "model").string());
  ASSERT_EQ(folder.code, 0) << folder.out;
  EXPECT_NE(folder.out.find("model folder, 1 bin-threshold files"), std::string::npos) << folder.out;
  const auto loaded = afford::learning::load_model_folder(tmp.path / "model");
  ASSERT_EQ(loaded.bin_stumps.size(), 1u);
  EXPECT_EQ(loaded.manifest.at("training_folds"), "2");
  std::ifstream a(tmp.path / "m.txt"), b(tmp.path / "model" / afford::learning::kModelFile);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());  // the same model file either way
  const auto labelled = run("label " + (tmp.path / "model").string() + " " + features.string() +
                            " --video 0510175829");
  EXPECT_EQ(labelled.code, 0) << labelled.out;
  EXPECT_EQ(loaded.manifest.at("canonical_hand"), "yes");  // from the features' hand_frame.txt
  // The same bits recorded as computed in the other hand frame: refused, naming both frames.
  const auto recorded = tmp.path / "recorded_hands";
  fs::create_directories(recorded);
  fs::create_symlink(mat, recorded / "CAD120.mat");
  afford::dataset::write_hand_frame(recorded, false);
  const auto mismatch = run("label " + (tmp.path / "model").string() + " " + recorded.string() + " --video 0510175829");
  EXPECT_NE(mismatch.code, 0) << mismatch.out;
  EXPECT_NE(mismatch.out.find("canonical_hand: yes"), std::string::npos) << mismatch.out;
  EXPECT_NE(mismatch.out.find(recorded.string() + " has canonical_hand: no"), std::string::npos) << mismatch.out;
  // The same for the body units: the model's record is canonical_body: yes.
  EXPECT_EQ(loaded.manifest.at("canonical_body"), "yes");
  const auto millimetres = tmp.path / "millimetres";
  fs::create_directories(millimetres);
  fs::create_symlink(mat, millimetres / "CAD120.mat");
  afford::dataset::write_hand_frame(millimetres, true);
  afford::dataset::write_body_units(millimetres, false);  // the model's features were in body units
  const auto units = run("label " + (tmp.path / "model").string() + " " + millimetres.string() + " --video 0510175829");
  EXPECT_NE(units.code, 0) << units.out;
  EXPECT_NE(units.out.find(millimetres.string() + " has canonical_body: no"), std::string::npos) << units.out;
  // A folder with files but no manifest is not written into.
  const auto refused = run(train + features.string());
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.out.find("not a model folder"), std::string::npos) << refused.out;
}

TEST(LearningVerbs, TrainAndEvaluateRejectBadSubjectSetsAndActivityTraining) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth");
  const std::string train = "train " + features.string() + " -o /dev/null ";
  const std::array<std::pair<const char*, const char*>, 4> cases = {{
      {"--subjects 2,5", "'5' is not a fold number 1..4"},
      {"--subjects 2,2", "fold 2 is listed twice"},
      {"--subjects 2 --activity-training cross-subject", "needs at least 2 subjects"},
      {"--fold 1 --subjects 2,3", "--fold and --subjects exclude each other"},
  }};
  for (const auto& [args, message] : cases) {
    const auto r = run(train + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": " << r.out;
  }
  const auto r = run("evaluate " + features.string() + " --activity-training bogus");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown activity training 'bogus'"), std::string::npos) << r.out;
}

// --if-missing reuses a model folder of the same variant and folds without training, and refuses
// one of other folds or a damaged one instead of silently reusing or overwriting it.
TEST(LearningVerbs, TrainIfMissingReusesOnlyAMatchingIntactModel) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth/CAD120.mat");
  TempDir tmp;
  afford::learning::MrfModel m;
  m.w.assign(afford::mrf::FeatureMap(m.layout, m.options).dimension(), 0.0);
  m.w[0] = 1.0;
  m.segmentation = "groundtruth";
  m.features_source = features.string();
  m.training_videos = {"0510175829"};
  afford::learning::TrainingRecord record;
  record.training_folds = {1, 2, 3};  // --fold 1 leaves fold 1 out
  const auto folder = tmp.path / "fold1";
  afford::learning::save_model_folder(folder, m, record);
  const auto before = afford::learning::file_fingerprint(folder / afford::learning::kModelFile);

  const std::string train = "train " + features.parent_path().string() + " -o " + folder.string();
  const auto kept = run(train + " --fold 1 --if-missing");
  EXPECT_EQ(kept.code, 0) << kept.out;
  EXPECT_NE(kept.out.find("kept " + folder.string()), std::string::npos) << kept.out;
  EXPECT_EQ(afford::learning::file_fingerprint(folder / afford::learning::kModelFile), before);

  const auto other = run(train + " --fold 2 --if-missing");
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("trained on folds 2 3 4, not a full model on folds 1 3 4"), std::string::npos)
      << other.out;

  std::ofstream(folder / afford::learning::kModelFile, std::ios::app) << "damage\n";
  const auto damaged = run(train + " --fold 1 --if-missing");
  EXPECT_EQ(damaged.code, 2) << damaged.out;
  EXPECT_NE(damaged.out.find("is not a usable model"), std::string::npos) << damaged.out;
}

// `afford segment --method uniform --size N` cuts N-frame segments (the option was once read and
// not passed on: every uniform segmentation had 20 frames whatever was asked).
TEST(LearningVerbs, SegmentUniformCutsTheGivenSize) {
  TempDir tmp;
  const auto sim = tmp.path / "sim";
  ASSERT_EQ(run("simulate " + sim.string() + " --videos-per-pair 1 --activities having_meal -q").code, 0);
  const auto first_segment_frames = [&](int size) {
    const auto out = tmp.path / ("seg" + std::to_string(size));
    const auto r = run("segment " + sim.string() + " -o " + out.string() + " --method uniform --size " + std::to_string(size) + " -q");
    EXPECT_EQ(r.code, 0) << r.out;
    std::ifstream in(out / "Segmentation.txt");
    std::string line;
    std::getline(in, line);  // id;1:f,f,...;2:...
    const auto begin = line.find(";1:");
    const auto end = line.find(';', begin + 1);
    if (begin == std::string::npos || end == std::string::npos) return -1;
    const std::string frames = line.substr(begin + 3, end - begin - 3);
    return static_cast<int>(std::count(frames.begin(), frames.end(), ',')) + 1;
  };
  EXPECT_EQ(first_segment_frames(20), 20);
  EXPECT_EQ(first_segment_frames(26), 26);
  EXPECT_NE(run("segment " + sim.string() + " -o " + (tmp.path / "bad").string() + " --method uniform --size 0 -q").code, 0);
}

// `afford segment --follow-pace`: the reference fitted without the test subject is recorded in
// pace.txt, the person's pace per subject with --pace-of person; the pace options alone, on the
// ground truth, or with an unknown source are refused.
TEST(LearningVerbs, SegmentFollowPaceRecordsItsReference) {
  TempDir tmp;
  const auto sim = tmp.path / "sim";
  ASSERT_EQ(run("simulate " + sim.string() + " --videos-per-pair 1 --activities having_meal -q").code, 0);
  const auto seg = [&](const std::string& name, const std::string& flags) {
    return run("segment " + sim.string() + " -o " + (tmp.path / name).string() + " " + flags + " -q");
  };
  const auto r = seg("paced", "--method uniform --follow-pace --pace-of person --test-subject 4");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("reference body pace"), std::string::npos) << r.out;
  std::ifstream in(tmp.path / "paced" / "pace.txt");
  const std::string pace{std::istreambuf_iterator<char>(in), {}};
  EXPECT_NE(pace.find("fitted_on: subjects other than 4"), std::string::npos) << pace;
  EXPECT_NE(pace.find("follows: person"), std::string::npos) << pace;
  EXPECT_NE(pace.find("subject_4_body_pace: "), std::string::npos) << pace;
  EXPECT_EQ(seg("a", "--method uniform --test-subject 4").code, 2);
  EXPECT_EQ(seg("b", "--method gt --follow-pace").code, 2);
  EXPECT_EQ(seg("c", "--method m1 --follow-pace --pace-of nobody").code, 2);
  EXPECT_EQ(seg("d", "--method m1 --follow-pace --pace-reference -1").code, 2);
}

// SIGINT / SIGTERM during `afford train` (the batch verbs' shared case: train, evaluate,
// featurize, segment, simulate, label, train-detector, perceive keep the default action, so the
// process ends at once with the signal and the shell reports 128 + n, 130 / 143): nothing is
// left under the final names that is not whole, because every file is written to a temporary
// name and renamed (afford_files) and a model folder counts only with its manifest, written last.
TEST(LearningVerbs, TrainStoppedBySigintOrSigtermLeavesNoPartialModel) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds, "folds");
  for (const int sig : {SIGINT, SIGTERM}) {
    TempDir tmp;
    const auto out = tmp.path / "model";
    const auto log = tmp.path / "train.log";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (!freopen(log.c_str(), "w", stderr)) _exit(126);
      // One subject, cvfold activity rows (the cross-subject ones need two), and a tolerance
      // tight enough that training takes far longer than the 1.5 s before the signal (over 20 s
      // here; at the default tolerance it can end first, and then the signal tests nothing).
      execl(AFFORD_BIN, AFFORD_BIN, "train", mat.parent_path().c_str(), "--folds", folds.c_str(), "--subjects", "2",
            "--activity-training", "cvfold", "--epsilon", "0.0001", "-q", "-j", "1", "-o", out.c_str(), nullptr);
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // loading done, training
    ASSERT_EQ(kill(pid, sig), 0);
    int status = 0;
    waitpid(pid, &status, 0);
    std::ifstream in(log);
    std::stringstream err;
    err << in.rdbuf();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      // Finished before the signal (a very fast machine): then the folder must be whole.
      EXPECT_NO_THROW(afford::learning::load_model_folder(out)) << err.str();
      continue;
    }
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status << "\n" << err.str();
    EXPECT_EQ(WTERMSIG(status), sig);  // the shell reports 128 + sig
    EXPECT_FALSE(fs::exists(out / afford::learning::kManifestFile)) << err.str();
    EXPECT_FALSE(fs::exists(out / afford::learning::kModelFile)) << err.str();
  }
}
