#include "afford_assist/stream_report.hpp"

#include <cstdio>
#include <stdexcept>

#include "afford_dataset/labels.hpp"

namespace afford::assist {

namespace {

std::string activity_name(int a) {
  if (a < 0 || a >= dataset::kNumActivities) return "-";
  return std::string(dataset::kActivityNames[static_cast<size_t>(a)]);
}

std::string percent(const Accuracy& a) {
  if (a.total == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100.0 * a.value());
  return buf;
}

// Predicted (or missing) labels against the truth, over the truth's labelled nodes.
void score_segments(const std::vector<TruthSegment>& truth, const mrf::Labeling& labels,
                    Accuracy& sub_activity, Accuracy& affordance) {
  for (size_t k = 0; k < truth.size(); ++k) {
    const auto& t = truth[k];
    if (t.index == 0) continue;  // its features were not seen
    static const std::vector<int> none;
    const bool labelled = k < labels.sub_activity.size();
    LabelAccuracy a;
    a.add(t.sub_activity, t.affordances, labelled ? labels.sub_activity[k] : -1,
          labelled && k < labels.affordance.size() ? labels.affordance[k] : none);
    sub_activity += a.sub_activity;
    affordance += a.affordance;
  }
}

}  // namespace

StreamScore::Video& StreamScore::video(const std::string& id) {
  auto it = videos_.find(id);
  if (it == videos_.end()) {
    order_.push_back(id);
    it = videos_.try_emplace(id).first;
    it->second.labels = StreamedLabeling(id);
  }
  return it->second;
}

void StreamScore::add_truth(const TruthSegment& s) {
  if (s.video_id.empty()) throw std::invalid_argument("features without a video id");
  if (s.index < 1)
    throw std::invalid_argument("video " + s.video_id + ": segment index " + std::to_string(s.index));
  auto& v = video(s.video_id);
  if (v.truth.size() < static_cast<size_t>(s.index)) v.truth.resize(static_cast<size_t>(s.index));
  v.truth[static_cast<size_t>(s.index - 1)] = s;
  if (s.last_in_video) v.truth_ended = true;
}

void StreamScore::add_labels(const LabelUpdateView& u) {
  if (u.video_id.empty()) throw std::invalid_argument("labels without a video id");
  video(u.video_id).labels.apply(u);
}

void StreamScore::add_activity(const ActivityView& a) {
  if (a.video_id.empty()) throw std::invalid_argument("activity estimate without a video id");
  auto& v = video(a.video_id);
  v.activity = a;
  v.has_activity = true;
}

void StreamScore::add_plan(const PlanView& p) {
  if (p.video_id.empty()) throw std::invalid_argument("assistive task without a video id");
  auto& v = video(p.video_id);
  v.plan = p;
  v.has_plan = true;
}

bool StreamScore::complete() const {
  if (!ended_) return false;
  for (const auto& [id, v] : videos_)
    if (!v.truth.empty() && !(v.truth_ended && v.has_plan && v.plan.is_final)) return false;
  return true;
}

StreamReport StreamScore::report() const {
  StreamReport r;
  r.stream_ended = ended_;
  r.rejected = rejected_;
  for (const auto& id : order_) {
    const Video& v = videos_.at(id);
    VideoReport vr;
    vr.video_id = id;
    for (const auto& t : v.truth) {
      if (t.index == 0) continue;
      ++vr.segments_truth;
      vr.subject = t.subject;
      vr.true_activity = t.activity;
    }
    vr.segments_labeled = v.labels.segments();
    if (v.has_activity) {
      vr.estimated_activity = v.activity.activity;
      vr.estimate_final = v.activity.is_final;
    }
    vr.has_plan = v.has_plan;
    vr.plan = v.plan;
    score_segments(v.truth, v.labels.first(), vr.sub_activity_causal, vr.affordance_causal);
    score_segments(v.truth, v.labels.current(), vr.sub_activity_final, vr.affordance_final);
    if (vr.true_activity >= 0) {
      ++r.activity.total;
      if (vr.estimated_activity == vr.true_activity) ++r.activity.correct;
    }
    if (v.has_plan && v.plan.is_final && v.plan.act) ++r.acted;
    if (!v.truth_ended || !v.has_plan || !v.plan.is_final) {
      std::string why = !v.truth_ended ? "its last segment never came" : "no final plan";
      r.incomplete.push_back(id + ": " + why);
    }
    r.sub_activity_causal += vr.sub_activity_causal;
    r.sub_activity_final += vr.sub_activity_final;
    r.affordance_causal += vr.affordance_causal;
    r.affordance_final += vr.affordance_final;
    r.videos.push_back(std::move(vr));
  }
  return r;
}

void write_report(std::ostream& out, const StreamReport& r) {
  char line[1024];
  // The task goes last: its reason is a sentence of any length.
  std::snprintf(line, sizeof line, "%-10s %4s %4s  %-19s %-19s %-3s  %-13s  %-13s  %s\n", "video", "subj",
                "segs", "true activity", "estimated", "ok", "sub-act c/f %", "afford c/f %",
                "task: acts or waits, why");
  out << line;
  for (const auto& v : r.videos) {
    std::string task = v.has_plan ? v.plan.description + (v.plan.act ? ": ACTS" : ": waits") +
                                        (v.plan.reason.empty() ? "" : " (" + v.plan.reason + ")")
                                  : "(no plan)";
    if (v.has_plan && !v.plan.is_final) task += " [not final]";
    const std::string est = activity_name(v.estimated_activity) + (v.estimate_final ? "" : "*");
    const std::string sub = percent(v.sub_activity_causal) + " / " + percent(v.sub_activity_final);
    const std::string aff = percent(v.affordance_causal) + " / " + percent(v.affordance_final);
    std::snprintf(line, sizeof line, "%-10s %4d %4d  %-19s %-19s %-3s  %-13s  %-13s  %s\n", v.video_id.c_str(),
                  v.subject, v.segments_truth, activity_name(v.true_activity).c_str(), est.c_str(),
                  v.true_activity < 0 ? "?" : v.true_activity == v.estimated_activity ? "yes" : "no",
                  sub.c_str(), aff.c_str(), task.c_str());
    out << line;
  }
  out << "\nvideos: " << r.videos.size() << (r.stream_ended ? " (stream ended)" : " (stream_end not received)")
      << "\nactivity: " << r.activity.correct << " / " << r.activity.total << " correct ("
      << percent(r.activity) << " %)"
      << "\nsub-activity accuracy: causal " << percent(r.sub_activity_causal) << " %, final "
      << percent(r.sub_activity_final) << " % (" << r.sub_activity_final.total << " segments)"
      << "\naffordance accuracy:   causal " << percent(r.affordance_causal) << " %, final "
      << percent(r.affordance_final) << " % (" << r.affordance_final.total << " object-segments)"
      << "\ntasks that act: " << r.acted << " of " << r.videos.size() << " videos"
      << "\n(causal: each segment's first label, when it was the newest; final: after the video's last segment)\n";
  if (!r.incomplete.empty()) {
    out << "incomplete (" << r.incomplete.size() << "):\n";
    for (const auto& s : r.incomplete) out << "  " << s << "\n";
  }
  if (!r.rejected.empty()) {
    out << "rejected inputs (" << r.rejected.size() << "):\n";
    for (const auto& s : r.rejected) out << "  " << s << "\n";
  }
  out << "(* = estimate before the video's last segment)\n";
}

}  // namespace afford::assist
