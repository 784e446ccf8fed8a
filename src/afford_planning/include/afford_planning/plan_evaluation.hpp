// The paper's "Using Affordances" experiment (Table "Robot Object Manipulation Results") and its
// "Assisting Humans" responses, reproduced on CAD-120's test subjects: each test subject's videos
// labelled by the model that never saw that subject (leave-one-subject-out), then for every object
// instance (one object slot of one video) the constraint predicted from one observation (that
// video's inferred affordances) and from many (every video of the subject with an object of the
// same type: the robot "observes various activities performed with the objects"), against the
// constraint of the true affordance labels; and the task the planner chooses for every video.
#pragma once

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/label_files.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_planning/planner.hpp"

namespace afford::planning {

// One test video as the robot saw it.
struct ObservedVideo {
  const dataset::Video* video = nullptr;  // its features and true labels
  std::vector<std::string> object_types;  // per object slot (activityLabel.txt order)
  mrf::Labeling predicted;                // every node present (learning::complete_labeling)
  std::vector<double> activity_scores;    // kNumActivities, or empty: the model has no classifier
};

// Problems with "feature slot k is object k of activityLabel.txt" for these videos, one line
// each: a video absent from the annotations, a different object count, more segments than
// labeling.txt, or a segment whose true labels in the features differ from labeling.txt's
// (sub-activity, or object k's affordance against column k). Empty when every video agrees.
std::vector<std::string> check_object_slots(const std::vector<const dataset::Video*>& videos,
                                            const dataset::LabelSet& annotations);

// Labels fold k's test videos (its subject's 31) with models[k] and scores their activity.
// Throws std::invalid_argument when a model was trained on one of its test videos, or when a
// test video is missing from the data or the annotations; learning::ModelError when a model does
// not fit the data.
std::vector<ObservedVideo> observe_test_subjects(const dataset::Dataset& data,
                                                 const dataset::Folds& folds,
                                                 const dataset::LabelSet& annotations,
                                                 const std::vector<learning::MrfModel>& models,
                                                 int jobs = 0);

// The constraint of one labelling of one video's object slot: movable when some segment has
// movable, keep upright when some segment has drinkable, pourable or pour-to.
AffordanceTally tally_slot(const mrf::Labeling& labels, int slot);

// Whose labels say what the right constraint of an instance is.
enum class TruthScope {
  Object,  // the object's: true labels of every video of the subject with an object of that type
  Video,   // the instance's own: true labels of that video's slot only
};

struct InstanceResult {
  std::string video_id;
  int subject = 0;
  int activity = -1;  // true activity of the video
  int slot = 0;
  std::string object_type;
  Constraint truth_object, truth_video;  // see TruthScope
  Constraint single;  // from this video's inferred affordances
  Constraint multi;   // from the inferred affordances of all the subject's videos of that type
  int multi_videos = 0;  // videos aggregated for `multi`
};

struct VideoDecision {
  std::string video_id;
  int subject = 0;
  int activity = -1;   // true
  Task expected = Task::None;  // response_to(true activity)
  Plan plan;           // on the video's last segment, single observation of its objects
};

struct PlanningEvaluation {
  std::vector<InstanceResult> instances;
  std::vector<VideoDecision> videos;
};

PlanningEvaluation evaluate_planning(const std::vector<ObservedVideo>& videos,
                                     const DecisionOptions& options = {});

struct Accuracy {
  int instances = 0, right = 0;
  double percent() const { return instances ? 100.0 * right / instances : 0.0; }
};

// The paper's two rows: object movement (predicted movable = true movable, over every instance)
// and constrained movement (predicted keep-upright = true keep-upright, over the truly movable
// instances, as the paper's 15 of 19), each with one observation and with many.
struct ManipulationRow {
  int subject = 0;  // 0 = all test subjects
  Accuracy movement_single, movement_multi, constrained_single, constrained_multi;
};
std::vector<ManipulationRow> manipulation_table(const PlanningEvaluation&, TruthScope);

// Per true activity: videos, how many got the expected task, how many of those would act on the
// last segment (after the subject is done), how many would carry out a wrong task, and the tasks
// chosen.
struct TaskRow {
  int activity = -1;
  Task expected = Task::None;
  int videos = 0, expected_chosen = 0, acted = 0, wrong_acts = 0;
  std::array<int, kNumTasks> chosen{};  // videos per chosen task
};
std::vector<TaskRow> task_table(const PlanningEvaluation&);

// The decision as the pipeline makes it, after every segment: for each test video and each
// prefix of s segments, the model labels the prefix alone (MAP over the segments so far), the
// activity SVM scores it (no occlusion features before the last segment: the pipeline forwards
// them with it), and plan() decides with the prefix's single-observation constraints.
struct OnlineDecision {
  std::string video_id;
  int subject = 0;
  int activity = -1;           // true
  Task expected = Task::None;  // response_to(true activity)
  int segments = 0;            // of the video
  int first_act = 0;           // first prefix (segments) whose plan acts with the expected task; 0: never
  int wrong_act = 0;           // first prefix whose plan acts with another task; 0: never
};
// Same checks as observe_test_subjects.
std::vector<OnlineDecision> decide_online(const dataset::Dataset& data, const dataset::Folds& folds,
                                          const dataset::LabelSet& annotations,
                                          const std::vector<learning::MrfModel>& models,
                                          const DecisionOptions& options = {}, int jobs = 0);

// Per true activity: videos, videos where the expected task was carried out at some segment (and
// the mean fraction of the video seen by then), videos where a wrong task was carried out.
void write_online_markdown(std::ostream&, const std::vector<OnlineDecision>&);

// The tables as Markdown (with the paper's figures beside ours), and the per-instance and
// per-video results as CSV (one header line; booleans 0/1).
void write_markdown(std::ostream&, const PlanningEvaluation&);
void write_instances_csv(std::ostream&, const PlanningEvaluation&);
void write_videos_csv(std::ostream&, const PlanningEvaluation&);

}  // namespace afford::planning
