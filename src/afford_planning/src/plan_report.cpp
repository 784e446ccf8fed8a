// The evaluation's tables as Markdown and its results as CSV.
#include <cstdio>
#include <string>

#include "afford_dataset/labels.hpp"
#include "afford_planning/plan_evaluation.hpp"

namespace afford::planning {

namespace {

// Table "Robot Object Manipulation Results" of the paper (Kodiak PR2, 19 object instances of 9
// objects in 7 activities): # instances, accuracy with one observation, with many.
struct PaperRow {
  const char* task;
  int instances;
  double single, multi;
};
constexpr PaperRow kPaperMovement{"object movement", 19, 100, 100};
constexpr PaperRow kPaperConstrained{"constrained movement", 15, 80, 100};

std::string pct(const Accuracy& a) {
  if (a.instances == 0) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f (%d/%d)", a.percent(), a.right, a.instances);
  return buffer;
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string activity_name(int a) {
  return a >= 0 && a < dataset::kNumActivities ? std::string(dataset::kActivityNames[a]) : "-";
}

const char* scope_text(TruthScope scope) {
  return scope == TruthScope::Object
             ? "truth: the object's true affordances over all of the subject's videos with that "
               "object type"
             : "truth: the instance's own video's true affordances";
}

void summary_table(std::ostream& out, const PlanningEvaluation& e, TruthScope scope) {
  const auto rows = manipulation_table(e, scope);
  const auto& all = rows.back();
  out << "Object manipulation, all test subjects (" << scope_text(scope) << "):\n\n"
      << "| task | # instances | accuracy (%) | accuracy (%) multi. obsrv. | paper # | paper (%) "
         "| paper multi. obsrv. (%) |\n"
      << "|---|---|---|---|---|---|---|\n";
  auto line = [&](const PaperRow& paper, const Accuracy& single, const Accuracy& multi) {
    out << "| " << paper.task << " | " << single.instances << " | " << pct(single) << " | "
        << pct(multi) << " | " << paper.instances << " | " << num(paper.single) << " | "
        << num(paper.multi) << " |\n";
  };
  line(kPaperMovement, all.movement_single, all.movement_multi);
  line(kPaperConstrained, all.constrained_single, all.constrained_multi);
  out << "\nPer test subject:\n\n"
      << "| subject | movement | movement multi. | constrained | constrained multi. |\n"
      << "|---|---|---|---|---|\n";
  for (const auto& r : rows)
    out << "| " << (r.subject ? std::to_string(r.subject) : std::string("all")) << " | "
        << pct(r.movement_single) << " | " << pct(r.movement_multi) << " | "
        << pct(r.constrained_single) << " | " << pct(r.constrained_multi) << " |\n";
  out << "\n";
}

}  // namespace

void write_markdown(std::ostream& out, const PlanningEvaluation& e) {
  summary_table(out, e, TruthScope::Object);
  summary_table(out, e, TruthScope::Video);
  out << "Assistive task chosen on each video's last segment (predicted activity):\n\n"
      << "| activity | expected task | videos | expected task chosen | acts | wrong task acted |"
         " chosen (none/clear/water/milk/move) |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const auto& r : task_table(e)) {
    out << "| " << dataset::kActivityNames[r.activity] << " | " << task_name(r.expected) << " | "
        << r.videos << " | " << r.expected_chosen << " | "
        << (r.expected == Task::None ? std::string("-") : std::to_string(r.acted)) << " | "
        << r.wrong_acts << " | ";
    for (int t = 0; t < kNumTasks; ++t) out << (t ? "/" : "") << r.chosen[t];
    out << " |\n";
  }
  out << "\n";
}

void write_online_markdown(std::ostream& out, const std::vector<OnlineDecision>& decisions) {
  struct Row {
    int videos = 0, acted = 0, wrong = 0;
    double seen = 0;  // sum over acted videos of first_act / segments
  };
  std::vector<Row> rows(dataset::kNumActivities);
  for (const auto& d : decisions) {
    if (d.activity < 0 || d.activity >= dataset::kNumActivities) continue;
    auto& r = rows[d.activity];
    ++r.videos;
    if (d.first_act) {
      ++r.acted;
      r.seen += static_cast<double>(d.first_act) / d.segments;
    }
    r.wrong += d.wrong_act > 0;
  }
  out << "Online: plan() after every segment (labels and activity of the segments so far):\n\n"
      << "| activity | expected task | videos | carried out | mean fraction of the video seen "
         "when it was | a wrong task carried out at some segment |\n"
      << "|---|---|---|---|---|---|\n";
  for (int a = 0; a < dataset::kNumActivities; ++a) {
    const auto& r = rows[a];
    const Task expected = response_to(a);
    out << "| " << dataset::kActivityNames[a] << " | " << task_name(expected) << " | " << r.videos
        << " | " << (expected == Task::None ? std::string("-") : std::to_string(r.acted)) << " | "
        << (r.acted ? num(r.seen / r.acted) : std::string("-")) << " | " << r.wrong << " |\n";
  }
  out << "\n";
}

void write_instances_csv(std::ostream& out, const PlanningEvaluation& e) {
  out << "video_id,subject,activity,slot,object_type,true_movable_object,true_upright_object,"
         "true_movable_video,true_upright_video,single_movable,single_upright,multi_movable,"
         "multi_upright,multi_videos\n";
  for (const auto& r : e.instances)
    out << r.video_id << "," << r.subject << "," << activity_name(r.activity) << ","
        << r.slot + 1 << "," << r.object_type << "," << r.truth_object.movable << ","
        << r.truth_object.keep_upright << "," << r.truth_video.movable << ","
        << r.truth_video.keep_upright << "," << r.single.movable << "," << r.single.keep_upright
        << "," << r.multi.movable << "," << r.multi.keep_upright << "," << r.multi_videos << "\n";
}

void write_videos_csv(std::ostream& out, const PlanningEvaluation& e) {
  out << "video_id,subject,activity,predicted_activity,margin,expected_task,task,act,reason,"
         "targets\n";
  for (const auto& d : e.videos) {
    std::string targets;
    for (const auto& o : d.plan.objects)
      if (o.is_target) targets += (targets.empty() ? "" : ";") + o.object_type;
    out << d.video_id << "," << d.subject << "," << activity_name(d.activity) << ","
        << activity_name(d.plan.activity) << "," << num(d.plan.margin) << "," << task_name(d.expected) << ","
        << task_name(d.plan.task) << "," << d.plan.act << "," << reason_name(d.plan.reason) << ","
        << targets << "\n";
  }
}

}  // namespace afford::planning
