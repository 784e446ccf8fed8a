// The Perceiver: tabletop objects (segment_tabletop, the person removed along the skeleton) start the tracks, one particle filter per graph node carries
// them forward, detection frames add nodes (merged, isolated: tracked back over the buffered
// frames too) and carry nodes, and every object's output follows the best path from its
// initial node. Online, a frame's boxes are read off the best path once the frame is
// delay_frames() old, and the path chosen so far is kept (the next choice starts from it).
#include "afford_perception/perceiver.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "afford_perception/object_cloud.hpp"
#include "afford_raw/camera.hpp"
#include "afford_raw/object_centroids.hpp"
#include "afford_perception/tabletop.hpp"

namespace afford::perception {

namespace {

bool has_depth(const raw::RgbdFrame& f) {
  return std::any_of(f.depth.begin(), f.depth.end(), [](std::uint16_t d) { return d != 0; });
}

// An empty frame (no pixels) is read as a frame without any depth reading; other sizes must match.
void check(raw::RgbdFrame& f) {
  if (f.depth.empty() && f.rgb.empty()) {
    f.resize(raw::kImageWidth, raw::kImageHeight);
    return;
  }
  const std::size_t n = static_cast<std::size_t>(f.width) * f.height;
  if (f.width <= 0 || f.height <= 0 || f.depth.size() != n || f.rgb.size() != 3 * n)
    throw std::invalid_argument("perceiver: frame " + std::to_string(f.frame) + " is " + std::to_string(f.width) + "x" +
                                std::to_string(f.height) + " with " + std::to_string(f.depth.size()) + " depth and " +
                                std::to_string(f.rgb.size()) + " colour values");
}

// A tabletop cluster no track explains, waiting to be seen again before it becomes an object.
struct Pending {
  Detection detection;      // the latest sighting (its points, for the tracker)
  ColourHistogram colour;
  int seen = 1;             // detection frames in a row
};

struct Live {  // a node whose track runs forward
  int node;
  ObjectTracker tracker;
  bool anchored;  // on a chain from an initial node (always carried on)
  int carries = 0;
  ColourHistogram last_colour;  // of the latest tracked step
};

}  // namespace

struct Perceiver::State {
  PerceiverOptions o;
  std::shared_ptr<const DetectorModel> detector;
  Eigen::Matrix4d t;
  int newest = 0, next_emit = -1, first_frame = -1, last_detection_frame = -1;
  std::vector<int> frames;                     // pushed, in order
  std::map<int, LostReason> frame_reason;      // frames without depth or table
  TablePlane table;
  // The graph and its running tracks.
  TrackGraph graph;
  std::vector<Live> live;
  std::vector<int> committed;                  // per object: the last node its output has passed
  std::vector<ColourHistogram> models;         // per object: its initial appearance
  std::vector<int> birth;                      // per object: its first node (later objects: not on the first frame)
  std::vector<int> parent;                     // per object: the object whose box it has before its backward track (-1: none)
  std::vector<Pending> pending;                // clusters no track explained on the last detection frame
  std::deque<std::shared_ptr<const raw::RgbdFrame>> history;  // the frames before the newest, for new objects' backward tracks
  std::deque<raw::RgbdFrame> buffer;           // frames since the last detection frame
  std::array<std::optional<Eigen::Vector3d>, 2> last_hands;  // the last frame's tracked hands, world mm
  // Tabletop-only: the last output per object.
  std::vector<TrackedObject> last;
  std::size_t emitted = 0;

  State(PerceiverOptions options, std::shared_ptr<const DetectorModel> d, const Eigen::Matrix4d& m)
      : o(std::move(options)), detector(std::move(d)), t(m) {
    if (o.detection_interval < 1) throw std::invalid_argument("perceiver: detection_interval must be >= 1");
    if (o.max_delay_frames < 0) throw std::invalid_argument("perceiver: max_delay_frames must be >= 0");
  }

  int delay() const {
    return o.use_tracking && o.use_detection ? std::max(o.max_delay_frames, o.detection_interval) : 0;
  }
  bool initialised() const { return first_frame >= 0; }

  Sighting sighting_of(const raw::RgbdFrame& f, const Detection& d, double score) const {
    return {d.image_box, colour_histogram(f, d.indices), score};
  }
  double detection_score(const ColourHistogram& c) const {  // the best match to an object's appearance
    double best = 0;
    for (const auto& m : models) best = std::max(best, similarity(c, m));
    return best;
  }
  void strip(Detection& d) const { if (!o.keep_indices) { d.indices.clear(); d.indices.shrink_to_fit(); } }

  TrackStep step(ObjectTracker& tr, const raw::RgbdFrame& f, ColourHistogram* colour) {
    ObjectTracker::Result r = tr.track(f, table);
    if (r.lost != LostReason::None && frame_reason.count(f.frame)) r.lost = frame_reason.at(f.frame);
    if (colour) *colour = colour_histogram(f, r.detection.indices);
    strip(r.detection);
    return {std::move(r.detection), r.lost};
  }

  // The tabletop objects of a frame whose table was searched (initial frame, detection frames,
  // every frame in tabletop-only). The skeleton removes the person: without it the arms and the
  // torso over the table are clusters too, and every one of them would become an object.
  TabletopResult segment(const raw::RgbdFrame& f, const raw::SkeletonFrame* skeleton) const {
    return segment_tabletop(f, t, skeleton, o.detection.tabletop);
  }

  void initialise(const raw::RgbdFrame& f, TabletopResult& seg) {
    std::vector<Detection> objects = std::move(seg.objects);
    if (objects.empty()) return;
    first_frame = last_detection_frame = f.frame;
    for (Detection& d : objects) {
      GraphNode n;
      n.frame = f.frame;
      n.sighting = sighting_of(f, d, 1);
      models.push_back(n.sighting.colour);
      ObjectTracker tr(o.tracker, t);
      tr.reset(f, d);
      strip(d);
      n.detection = d;
      const int id = graph.add_node(std::move(n));
      committed.push_back(id);
      birth.push_back(id);
      parent.push_back(-1);
      live.push_back({id, std::move(tr), true, 0, models.back()});
      TrackedObject out;
      out.track_id = static_cast<int>(last.size()) + 1;
      out.detection = graph.node(id).detection;
      last.push_back(out);
    }
  }

  // The detections of a detection frame, in the volume around the hands: the trained detectors'
  // (their score, SVM probability + kNN score in [0, 2], halved) when a model is given, else the
  // tabletop clusters there, scored later by their colour likeness to the objects.
  std::vector<Detection> detections_near_hands(const raw::RgbdFrame& f, const raw::SkeletonFrame* skeleton,
                                               TabletopResult& seg) const {
    std::vector<Detection> out;
    if (!skeleton) return out;  // the volume around the hands is unknown: no detection this frame
    if (detector) {
      DetectorOptions d = o.detection;
      d.near_hands_only = true;
      DetectionResult r = detect(*detector, f, t, skeleton, seg, d);
      if (r.whole_table) return out;  // neither hand tracked: no volume to search
      for (Detection& x : r.detections) {
        x.score /= 2;
        out.push_back(std::move(x));
      }
      return out;
    }
    const Eigen::Vector3d hands[2] = {raw::joint_to_world(t, skeleton->joints[raw::kLeftHand].position),
                                      raw::joint_to_world(t, skeleton->joints[raw::kRightHand].position)};
    const double r = o.detection.hand_radius_mm;
    for (Detection& d : seg.objects) {
      const Eigen::Vector3d c = d.world_box.min.cwiseMax(hands[0].cwiseMin(d.world_box.max));
      const Eigen::Vector3d c2 = d.world_box.min.cwiseMax(hands[1].cwiseMin(d.world_box.max));
      if ((c - hands[0]).norm() < r || (c2 - hands[1]).norm() < r) out.push_back(std::move(d));
    }
    return out;
  }

  void detection_frame(const raw::RgbdFrame& f, const raw::SkeletonFrame* skeleton, TabletopResult& seg) {
    const GraphOptions& go = o.graph;
    std::vector<Detection> dets = detections_near_hands(f, skeleton, seg);
    std::vector<Sighting> det_s, track_s;
    for (const Detection& d : dets) {
      Sighting s = sighting_of(f, d, d.score);
      if (!detector) s.score = detection_score(s.colour);
      det_s.push_back(std::move(s));
    }
    for (const Live& l : live) {
      const GraphNode& a = graph.node(l.node);
      const TrackStep& end = a.forward.back();
      Sighting s{end.detection.image_box, l.last_colour, 0};
      if (end.lost != LostReason::None || l.last_colour.count == 0) s.colour = a.sighting.colour;
      track_s.push_back(std::move(s));
    }
    const std::vector<Classified> kinds = classify_detections(det_s, track_s, go);
    std::vector<Live> next;
    std::vector<int> nodes;
    std::vector<bool> merged(live.size(), false);
    auto add_detection_node = [&](std::size_t j) {
      GraphNode n;
      n.frame = f.frame;
      n.sighting = det_s[j];
      n.detection = dets[j];
      strip(n.detection);
      return graph.add_node(std::move(n));
    };
    for (std::size_t j = 0; j < dets.size(); ++j) {
      if (kinds[j].kind != DetectionKind::Merged) continue;
      const std::size_t k = static_cast<std::size_t>(kinds[j].track);
      const int id = add_detection_node(j);
      const GraphNode& a = graph.node(live[k].node);
      graph.add_edge({live[k].node, id, track_score(a.sighting, track_s[k], det_s[j], go.lambda), false});
      merged[k] = true;
      ObjectTracker tr(o.tracker, t);
      if (!tr.reset(f, dets[j])) tr = std::move(live[k].tracker);
      next.push_back({id, std::move(tr), live[k].anchored, 0, det_s[j].colour});
      nodes.push_back(id);
    }
    for (std::size_t j = 0; j < dets.size(); ++j) {
      if (kinds[j].kind != DetectionKind::Isolated) continue;
      const int id = add_detection_node(j);
      bool reached_from_anchor = false;
      // Tracked back over the frames since the last detection frame, onto that frame's nodes.
      ObjectTracker back(o.tracker, t);
      if (back.reset(f, dets[j])) {
        std::vector<TrackStep> steps;
        ColourHistogram colour;
        for (auto it = buffer.rbegin(); it != buffer.rend(); ++it) steps.push_back(step(back, *it, &colour));
        if (!steps.empty() && steps.back().lost == LostReason::None) {
          for (const Live& l : live) {
            const GraphNode& a = graph.node(l.node);
            if (overlap(steps.back().detection.image_box, a.sighting.box) < go.edge_overlap) continue;
            // ts with the tracked box's role taken by b's track back to a's frame.
            const double w = similarity(a.sighting.colour, det_s[j].colour) + similarity(colour, a.sighting.colour) +
                             go.lambda * det_s[j].score;
            graph.add_edge({l.node, id, w, true});
            reached_from_anchor = reached_from_anchor || l.anchored;
          }
        }
        if (!steps.empty()) steps.pop_back();  // the last step is on the last detection frame, the node's own
        graph.node(id).backward = std::move(steps);
      }
      // A track that has lost its object, or follows something of another colour now, may jump
      // to an isolated detection that looks like it: the paper's correction of tracks gone wrong.
      for (std::size_t k = 0; k < live.size(); ++k) {
        const GraphNode& a = graph.node(live[k].node);
        const bool gone_wrong = a.forward.back().lost != LostReason::None ||
                                similarity(live[k].last_colour, a.sighting.colour) < go.merge_similarity;
        if (!gone_wrong || similarity(a.sighting.colour, det_s[j].colour) < go.merge_similarity) continue;
        bool have = false;
        for (int e : graph.out_edges(live[k].node)) have = have || graph.edge(e).to == id;
        if (have) continue;
        graph.add_edge({live[k].node, id, track_score(a.sighting, track_s[k], det_s[j], go.lambda), false});
        reached_from_anchor = reached_from_anchor || live[k].anchored;
      }
      ObjectTracker fwd(o.tracker, t);
      if (!fwd.reset(f, dets[j])) continue;
      next.push_back({id, std::move(fwd), reached_from_anchor, 0, det_s[j].colour});
      nodes.push_back(id);
    }
    // Tracks no detection merged with go on as carry nodes, or join a node they coincide with.
    const std::vector<int> on_paths = path_ends();
    for (std::size_t k = 0; k < live.size(); ++k) {
      if (merged[k]) continue;
      const bool on_path = std::find(on_paths.begin(), on_paths.end(), live[k].node) != on_paths.end();
      if (!live[k].anchored && !on_path && live[k].carries >= go.isolated_carry) continue;
      const GraphNode& a = graph.node(live[k].node);
      const TrackStep end = a.forward.back();
      int joined = -1;
      for (int other : nodes)
        if (joined < 0 && overlap(graph.node(other).sighting.box, end.detection.image_box) >= 0.5 &&
            similarity(graph.node(other).sighting.colour, track_s[k].colour) >= go.merge_similarity)
          joined = other;
      if (joined >= 0) {
        graph.add_edge({live[k].node, joined, track_score(a.sighting, track_s[k], graph.node(joined).sighting, go.lambda), false});
        for (Live& l : next) if (l.node == joined) l.anchored = l.anchored || live[k].anchored;
        continue;
      }
      GraphNode c;
      c.frame = f.frame;
      c.sighting = track_s[k];
      c.detection = end.detection;
      c.lost = end.lost;
      const double w = track_score(a.sighting, track_s[k], track_s[k], go.lambda);
      const int id = graph.add_node(std::move(c));
      graph.add_edge({live[k].node, id, w, false});
      next.push_back({id, std::move(live[k].tracker), live[k].anchored, on_path ? 0 : live[k].carries + 1,
                      live[k].last_colour});
      nodes.push_back(id);
    }
    // At most max_tracks_per_object running tracks an object: the paths' own first, then anchored.
    const std::size_t cap = static_cast<std::size_t>(std::max(1, go.max_tracks_per_object)) * committed.size();
    if (next.size() > cap) {
      const std::vector<int> ends = path_ends();
      std::stable_sort(next.begin(), next.end(), [&](const Live& x, const Live& y) {
        const bool px = std::find(ends.begin(), ends.end(), x.node) != ends.end();
        const bool py = std::find(ends.begin(), ends.end(), y.node) != ends.end();
        return px != py ? px : x.anchored > y.anchored;
      });
      next.erase(next.begin() + static_cast<std::ptrdiff_t>(cap), next.end());
    }
    live = std::move(next);
    last_detection_frame = f.frame;
  }

  // Where a running track stands now (its latest step, or its node on the node's own frame).
  const Detection& current(const Live& l) const {
    const GraphNode& n = graph.node(l.node);
    return n.forward.empty() ? n.detection : n.forward.back().detection;
  }

  bool explained(const Detection& d, const std::vector<int>& ends) const {
    const ImageBox& c = d.image_box;
    for (const Live& l : live) {
      // Only where the objects' paths stand: a hypothesis off them (an isolated detection's track,
      // anchored or not) is what may become a new object, not what rules one out.
      if (std::find(ends.begin(), ends.end(), l.node) == ends.end()) continue;
      const ImageBox& b = current(l).image_box;
      const ImageBox inter{std::max(b.x1, c.x1), std::max(b.y1, c.y1), std::min(b.x2, c.x2), std::min(b.y2, c.y2)};
      if (overlap(b, c) >= o.new_object_overlap || (inter.x2 >= inter.x1 && inter.y2 >= inter.y1 && inter.area() >= 0.5 * c.area()))
        return true;
    }
    return false;
  }

  // The detection frame's clusters no running track explains, matched to those of the detection
  // frame before; those seen new_object_frames times in a row are returned (and no longer wait).
  std::vector<Detection> new_objects(const raw::RgbdFrame& f, const std::vector<Detection>& clusters) {
    std::vector<Detection> out;
    if (!o.track_new_objects) return out;
    const std::vector<int> ends = path_ends();
    std::vector<Pending> next;
    std::vector<bool> taken(pending.size(), false);
    for (const Detection& d : clusters) {
      if (d.num_points < o.new_object_min_points || explained(d, ends)) continue;
      Pending p{d, colour_histogram(f, d.indices), 1};
      int best = -1;
      double best_s = o.graph.merge_similarity;
      for (std::size_t j = 0; j < pending.size(); ++j) {
        if (taken[j]) continue;
        const Pending& q = pending[j];
        const bool near = overlap(q.detection.image_box, d.image_box) >= 0.3 ||
                          (q.detection.centroid - d.centroid).norm() <= o.new_object_step_mm;
        const double s = similarity(q.colour, p.colour);
        if (near && s >= best_s) { best_s = s; best = static_cast<int>(j); }
      }
      if (best >= 0) {
        taken[static_cast<std::size_t>(best)] = true;
        p.seen = pending[static_cast<std::size_t>(best)].seen + 1;
      }
      if (p.seen >= o.new_object_frames) out.push_back(std::move(p.detection));
      else next.push_back(std::move(p));
    }
    pending = std::move(next);
    return out;
  }

  // A new object from cluster `d` of frame f: a node tracked forward, and back over the kept frames.
  void start_object(const raw::RgbdFrame& f, Detection d) {
    if (o.max_objects > 0 && static_cast<int>(committed.size()) >= o.max_objects) return;
    ObjectTracker fwd(o.tracker, t), back(o.tracker, t);
    if (!fwd.reset(f, d) || !back.reset(f, d)) return;
    GraphNode n;
    n.frame = f.frame;
    n.sighting = sighting_of(f, d, 1);
    for (auto it = history.rbegin(); it != history.rend(); ++it) n.backward.push_back(step(back, **it, nullptr));
    // The object it came from: the one whose path's box overlaps the backward track's oldest box
    // most (a plate taken off a stack was, before that, part of the stack's box).
    int from = -1;
    if (!n.backward.empty()) {
      const int oldest = f.frame - static_cast<int>(n.backward.size());
      const ImageBox& b = n.backward.back().detection.image_box;
      double best = 0;
      for (std::size_t k = 0; k < committed.size(); ++k) {
        TrackStep s;
        if (graph.node(committed[k]).frame > oldest ||
            !graph.box_at(graph.best_path(committed[k]), committed[k], oldest, s))
          continue;
        const ImageBox& a = s.detection.image_box;
        const ImageBox inter{std::max(a.x1, b.x1), std::max(a.y1, b.y1), std::min(a.x2, b.x2), std::min(a.y2, b.y2)};
        const double inside = inter.x2 >= inter.x1 && inter.y2 >= inter.y1 && b.area() > 0 ? inter.area() / b.area() : 0;
        if (inside >= 0.5 && inside > best) { best = inside; from = static_cast<int>(k); }
      }
    }
    strip(d);
    n.detection = d;
    models.push_back(n.sighting.colour);
    const int id = graph.add_node(std::move(n));
    committed.push_back(id);
    birth.push_back(id);
    parent.push_back(from);
    live.push_back({id, std::move(fwd), true, 0, models.back()});
    TrackedObject out;
    out.track_id = static_cast<int>(last.size()) + 1;
    out.detection = graph.node(id).detection;
    last.push_back(out);
  }

  // What a later object says about frame g before its first node: its backward track, else the
  // box of the object it came from (already in `fo`: parents are older objects), else nothing.
  void before_birth(std::size_t k, int g, const FrameObjects& fo, TrackedObject& out) const {
    const GraphNode& n = graph.node(birth[k]);
    const std::size_t i = static_cast<std::size_t>(n.frame - g - 1);
    if (i < n.backward.size() && n.backward[i].lost == LostReason::None) {
      out.detection = n.backward[i].detection;
      out.lost = LostReason::None;
    } else if (parent[k] >= 0) {
      out.detection = fo.objects[static_cast<std::size_t>(parent[k])].detection;
      out.lost = fo.objects[static_cast<std::size_t>(parent[k])].lost;
    } else {  // not seen yet: no box (0,0,0,0 in <id>_obj<k>.txt), not the box it will have
      out.detection = Detection{};
      out.lost = LostReason::Occluded;
    }
  }

  // The nodes where the objects' best paths end now.
  std::vector<int> path_ends() const {
    std::vector<int> ends;
    for (int c : committed) {
      const std::vector<int> path = graph.best_path(c);
      ends.push_back(path.empty() ? c : graph.edge(path.back()).to);
    }
    return ends;
  }

  std::array<std::optional<Eigen::Vector3d>, 2> hands_of(const raw::SkeletonFrame* s) const {
    std::array<std::optional<Eigen::Vector3d>, 2> h;
    if (!s) return h;
    const int joints[2] = {raw::kLeftHand, raw::kRightHand};
    for (int i = 0; i < 2; ++i)
      if (s->joints[joints[i]].position_confidence > 0) h[i] = raw::joint_to_world(t, s->joints[joints[i]].position);
    return h;
  }

  // The step since the last frame of a hand within hand_grip_mm of the object's last 3-D box
  // (the nearer hand when both are); zero when none is, or the hand was not tracked in both frames.
  Eigen::Vector3d hand_step(const Detection& last, const std::array<std::optional<Eigen::Vector3d>, 2>& now) const {
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    if (!o.use_hand_motion || last.world_box.max.x() < last.world_box.min.x()) return best;
    double nearest = o.hand_grip_mm;
    for (int i = 0; i < 2; ++i) {
      if (!last_hands[i] || !now[i]) continue;
      const Eigen::Vector3d c = last.world_box.min.cwiseMax(last_hands[i]->cwiseMin(last.world_box.max));
      const double d = (c - *last_hands[i]).norm();
      if (d <= nearest) { nearest = d; best = *now[i] - *last_hands[i]; }
    }
    return best;
  }

  void advance(const raw::RgbdFrame& f, const raw::SkeletonFrame* skeleton) {
    const auto now = hands_of(skeleton);
    for (Live& l : live) {
      GraphNode& n = graph.node(l.node);
      const Eigen::Vector3d hint = hand_step(n.forward.empty() ? n.detection : n.forward.back().detection, now);
      ObjectTracker::Result r = l.tracker.track(f, table, hint);
      if (r.lost != LostReason::None && frame_reason.count(f.frame)) r.lost = frame_reason.at(f.frame);
      l.last_colour = colour_histogram(f, r.detection.indices);
      strip(r.detection);
      n.forward.push_back({std::move(r.detection), r.lost});
    }
  }

  // Tabletop-only: every frame's clusters, each object taking its most similar one.
  void tabletop_frame(const raw::RgbdFrame& f, TabletopResult& seg) {
    std::vector<Detection> dets = std::move(seg.objects);
    std::vector<ColourHistogram> colours;
    for (const Detection& d : dets) colours.push_back(colour_histogram(f, d.indices));
    std::vector<bool> used(dets.size(), false);
    for (std::size_t k = 0; k < last.size(); ++k) {
      int best = -1;
      double best_v = -1;
      for (std::size_t j = 0; j < dets.size(); ++j) {
        const double s = similarity(colours[j], models[k]);
        if (used[j] || s < o.graph.merge_similarity) continue;
        const double v = s + overlap(dets[j].image_box, last[k].detection.image_box);
        if (v > best_v) { best_v = v; best = static_cast<int>(j); }
      }
      TrackedObject& out = last[k];
      out.frames_tracked = f.frame - first_frame + 1;
      out.detection.frame = f.frame;
      if (best < 0) {
        out.lost = frame_reason.count(f.frame) ? frame_reason.at(f.frame) : LostReason::Occluded;
        out.detection.num_points = 0;
        out.detection.indices.clear();
        continue;
      }
      used[best] = true;
      out.lost = LostReason::None;
      out.detection = dets[best];
      out.detection.score = 1;
      strip(out.detection);
    }
  }

  FrameObjects output(int g) {
    FrameObjects fo;
    fo.frame = g;
    if (!initialised() || g < first_frame) return fo;
    for (std::size_t k = 0; k < committed.size(); ++k) {
      std::vector<int> path = graph.best_path(committed[k]);
      std::size_t used = 0;
      for (; used < path.size() && graph.node(graph.edge(path[used]).to).frame <= g; ++used)
        committed[k] = graph.edge(path[used]).to;
      path.erase(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(used));
      TrackStep s;
      TrackedObject& out = last[k];
      if (g < graph.node(birth[k]).frame) {
        before_birth(k, g, fo, out);
      } else if (graph.box_at(path, committed[k], g, s)) {
        out.detection = std::move(s.detection);
        out.lost = s.lost;
      } else {  // the path's track has ended: the last box stays, the object is not seen
        out.detection.num_points = 0;
        out.detection.indices.clear();
        out.lost = LostReason::Occluded;
      }
      out.detection.frame = g;
      out.frames_tracked = g - first_frame + 1;
      fo.objects.push_back(out);
    }
    return fo;
  }

  std::vector<FrameObjects> emit(int up_to) {
    std::vector<FrameObjects> out;
    while (emitted < frames.size() && frames[emitted] <= up_to) out.push_back(output(frames[emitted++]));
    return out;
  }

  // The frames a new object's backward track may cover: those not emitted yet (online), at most
  // max_backtrack_frames of them.
  void keep_for_backtracking(const raw::RgbdFrame& f) {
    const int keep = std::min(delay(), o.max_backtrack_frames);
    if (!o.track_new_objects || keep <= 0) return;
    history.push_back(std::make_shared<const raw::RgbdFrame>(f));
    while (static_cast<int>(history.size()) > keep) history.pop_front();
  }

  std::vector<FrameObjects> push(raw::RgbdFrame in, const raw::SkeletonFrame* skeleton) {
    std::vector<FrameObjects> out = push_frame(std::move(in), skeleton);
    last_hands = hands_of(skeleton);
    return out;
  }

  // `f` is ours: kept in the buffer without a copy.
  std::vector<FrameObjects> push_frame(raw::RgbdFrame f, const raw::SkeletonFrame* skeleton) {
    if (!frames.empty() && f.frame <= newest)
      throw std::invalid_argument("perceiver: frame " + std::to_string(f.frame) + " after frame " + std::to_string(newest));
    check(f);
    newest = f.frame;
    frames.push_back(f.frame);
    const bool depth = has_depth(f);
    if (!depth) frame_reason[f.frame] = LostReason::NoDepth;
    const bool detection = initialised() && o.use_detection && o.use_tracking &&
                           (f.frame - first_frame) % o.detection_interval == 0;
    TabletopResult seg;
    if (depth && (!initialised() || !o.use_tracking || detection)) {
      seg = segment(f, skeleton);
      if (seg.table.found) table = seg.table;
      else frame_reason[f.frame] = LostReason::NoTable;
    }
    if (!initialised()) {
      if (depth && !frame_reason.count(f.frame)) initialise(f, seg);
      if (initialised()) {
        if (o.use_detection && o.use_tracking) {
          keep_for_backtracking(f);
          buffer.clear();
          buffer.push_back(std::move(f));   // f is not used after
        }
        return emit(newest - delay());
      }
      return emit(newest);
    }
    if (!o.use_tracking) {
      if (frame_reason.count(f.frame)) {
        for (TrackedObject& obj : last) { obj.lost = frame_reason.at(f.frame); obj.detection.num_points = 0; obj.detection.frame = f.frame; }
      } else {
        tabletop_frame(f, seg);
      }
      std::vector<FrameObjects> out;
      FrameObjects fo{f.frame, last};
      for (auto& obj : fo.objects) obj.frames_tracked = f.frame - first_frame + 1;
      ++emitted;
      out.push_back(std::move(fo));
      return out;
    }
    advance(f, skeleton);
    if (detection && depth) {
      // Before the detections take seg's clusters; only with the person removed (without a
      // skeleton, the arms and torso over the table are clusters no track explains).
      const std::vector<Detection> fresh = skeleton ? new_objects(f, seg.objects) : std::vector<Detection>{};
      detection_frame(f, skeleton, seg);
      for (const Detection& d : fresh) start_object(f, d);
      buffer.clear();
    }
    keep_for_backtracking(f);
    if (o.use_detection) buffer.push_back(std::move(f));   // f is not used after
    return emit(newest - delay());
  }
};

Perceiver::Perceiver(PerceiverOptions options, std::shared_ptr<const DetectorModel> detector,
                     const Eigen::Matrix4d& camera_to_world)
    : state_(std::make_unique<State>(std::move(options), std::move(detector), camera_to_world)) {}
Perceiver::~Perceiver() = default;
Perceiver::Perceiver(Perceiver&&) noexcept = default;
Perceiver& Perceiver::operator=(Perceiver&&) noexcept = default;

std::vector<FrameObjects> Perceiver::push(const raw::RgbdFrame& frame, const raw::SkeletonFrame* skeleton) {
  return state_->push(frame, skeleton);
}
std::vector<FrameObjects> Perceiver::push(raw::RgbdFrame&& frame, const raw::SkeletonFrame* skeleton) {
  return state_->push(std::move(frame), skeleton);
}
std::vector<FrameObjects> Perceiver::finish() { return state_->emit(state_->newest); }
int Perceiver::delay_frames() const { return state_->delay(); }

}  // namespace afford::perception
