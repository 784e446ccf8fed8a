#include "afford_streaming/recording_player.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_streaming/ordered_prefetch.hpp"

namespace afford::streaming {

namespace fs = std::filesystem;

namespace {

// One video's RGB-D frames, whichever form the recording has them in (or none).
class RgbdFrames {
 public:
  RgbdFrames(const fs::path& folder, const std::string& id) : png_dir_(folder / id) {
    const auto text = raw::rgbd_text_path(folder, id);
    if (fs::exists(text)) text_.emplace(text);
    has_png_ = !text_ && fs::is_directory(png_dir_);
  }

  // Frame `frame`'s images, if the recording has them; throws raw::ParseError on a bad file.
  std::optional<raw::RgbdFrame> at(int frame) {
    if (text_) {
      // The text file holds frames in order, maybe only the first few: read up to `frame`.
      while (!pending_ || pending_->frame < frame) {
        raw::RgbdFrame f;
        bool more = false;
        try {
          more = text_->next(f);
        } catch (...) {
          text_.reset();   // a malformed line: no safe way to the next frame's line
          throw;
        }
        if (!more) {
          text_.reset();
          return std::nullopt;
        }
        pending_ = std::move(f);
      }
      if (pending_->frame != frame) return std::nullopt;
      auto out = std::move(*pending_);
      pending_.reset();
      return out;
    }
    if (!has_png_ || !fs::exists(png_dir_ / ("RGB_" + std::to_string(frame) + ".png"))) return std::nullopt;
    std::optional<raw::RgbdFrame> out(std::in_place);
    raw::read_png_pair(png_dir_, frame, *out, png_);
    return out;
  }

 private:
  fs::path png_dir_;
  bool has_png_ = false;
  std::optional<raw::RgbdTextReader> text_;
  std::optional<raw::RgbdFrame> pending_;
  raw::PngReader png_;   // its buffers serve frame after frame
};

struct Video {
  raw::RecordingEntry entry;
  features::Recording recording;
  double start_seconds = 0;
};

// Where the frames come from, for whichever thread decodes them (one at a time, in order).
struct RgbdDecoder {
  const std::vector<Video>* videos;
  std::size_t video = SIZE_MAX;
  std::optional<RgbdFrames> frames;

  std::optional<raw::RgbdFrame> at(std::size_t v, int frame) {
    if (v != video) {
      frames.reset();   // a text reader of a video left is closed before the next one opens
      frames.emplace((*videos)[v].entry.folder, (*videos)[v].recording.id);
      video = v;
    }
    return frames->at(frame);
  }
};

}  // namespace

struct RecordingPlayer::Impl {
  std::vector<Video> videos;
  std::vector<features::Recording> recordings;   // the same, for recordings()
  // Stream position -> (video, frame index), for the decoding thread.
  std::vector<std::pair<std::size_t, std::size_t>> order;
  std::size_t video = 0, frame = 0;
  std::size_t position = 0;   // of the next frame in the whole stream
  std::optional<RgbdDecoder> rgbd;   // decoding in next()
  std::size_t decode_ahead = 0;
  std::unique_ptr<OrderedPrefetch<std::optional<raw::RgbdFrame>>> ahead;   // or on its own thread

  std::vector<std::string> notes;

  void start_decoding_ahead() {
    ahead.reset();   // joins a worker of an earlier position first
    if (decode_ahead == 0 || position >= order.size()) return;
    auto decoder = std::make_shared<RgbdDecoder>(RgbdDecoder{&videos, SIZE_MAX, std::nullopt});
    const std::size_t from = position;
    ahead = std::make_unique<OrderedPrefetch<std::optional<raw::RgbdFrame>>>(
        order.size() - from, decode_ahead, [this, decoder, from](std::size_t i) {
          const auto [v, f] = order[from + i];
          return decoder->at(v, videos[v].recording.skeleton.frames[f].frame);
        });
  }

  std::optional<raw::RgbdFrame> rgbd_of(std::size_t v, int frame) {
    if (ahead) return ahead->take();
    if (!rgbd) rgbd.emplace(RgbdDecoder{&videos, SIZE_MAX, std::nullopt});
    return rgbd->at(v, frame);
  }

  double due(std::size_t v, std::size_t f) const {
    const auto& frames = videos[v].recording.skeleton.frames;
    return videos[v].start_seconds + (frames[f].frame - frames.front().frame) / kRecordingFrameRate;
  }
};

RecordingPlayer::RecordingPlayer(const fs::path& root, const std::vector<std::string>& ids)
    : impl_(std::make_unique<Impl>()) {
  if (!fs::exists(root)) throw raw::ParseError(root, 0, "", "no such recordings folder");
  auto entries = raw::find_recordings(root);
  std::vector<raw::RecordingEntry> chosen;
  if (ids.empty()) {
    chosen = entries;
  } else {
    for (const auto& id : ids) {
      const auto it = std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.label.id == id; });
      if (it == entries.end()) throw raw::ParseError(root, 0, "videos", "no recording of video " + id + " under it");
      chosen.push_back(*it);
    }
  }
  double start = 0;
  for (auto& e : chosen) {
    Video v;
    // The dataset's own recordings have no centroid files (perception's output): their tracks go
    // out with the fallback centroid, and a note says so.
    bool centroids = true;
    for (std::size_t k = 0; k < e.label.object_types.size(); ++k)
      centroids = centroids && fs::exists(raw::centroids_path(e.folder, e.label.id, static_cast<int>(k) + 1));
    if (!centroids)
      impl_->notes.push_back("video " + e.label.id + ": no object centroids (objects/<id>_obj<k>_centroids.txt): "
                             "its tracks carry centroid (0,0,0), 0 points, occluded");
    try {
      v.recording = features::load_recording(e, false);
    } catch (const std::exception& ex) {
      impl_->notes.push_back("video " + e.label.id + " skipped: " + ex.what());
      ++counters_.videos_skipped;
      continue;
    }
    if (v.recording.skeleton.frames.empty()) {
      impl_->notes.push_back("video " + e.label.id + " skipped: its skeleton file has no frames");
      ++counters_.videos_skipped;
      continue;
    }
    v.entry = std::move(e);
    v.start_seconds = start;
    const auto& frames = v.recording.skeleton.frames;
    start += (frames.back().frame - frames.front().frame + 1) / kRecordingFrameRate;
    impl_->recordings.push_back(v.recording);
    impl_->videos.push_back(std::move(v));
  }
  if (impl_->videos.empty())
    throw raw::ParseError(root, 0, "", "no playable recording (" + std::to_string(counters_.videos_skipped) + " skipped)");
  for (std::size_t v = 0; v < impl_->videos.size(); ++v)
    for (std::size_t f = 0; f < impl_->videos[v].recording.skeleton.frames.size(); ++f) impl_->order.emplace_back(v, f);
}

void RecordingPlayer::set_decode_ahead(std::size_t frames) {
  impl_->decode_ahead = frames;
  impl_->rgbd.reset();
  impl_->start_decoding_ahead();
}

RecordingPlayer::~RecordingPlayer() = default;
RecordingPlayer::RecordingPlayer(RecordingPlayer&&) noexcept = default;
RecordingPlayer& RecordingPlayer::operator=(RecordingPlayer&&) noexcept = default;

bool RecordingPlayer::finished() const { return impl_->video >= impl_->videos.size(); }

double RecordingPlayer::next_due_seconds() const {
  if (finished()) {
    const auto v = impl_->videos.size() - 1;
    return impl_->due(v, impl_->videos[v].recording.skeleton.frames.size() - 1);
  }
  return impl_->due(impl_->video, impl_->frame);
}

void RecordingPlayer::rewind() {
  impl_->video = impl_->frame = impl_->position = 0;
  impl_->rgbd.reset();
  impl_->start_decoding_ahead();
  counters_.frames = counters_.images = counters_.image_errors = 0;
}

const std::vector<features::Recording>& RecordingPlayer::recordings() const { return impl_->recordings; }

std::vector<std::string> RecordingPlayer::take_notes() { return std::exchange(impl_->notes, {}); }

bool RecordingPlayer::next(RecordedFrame& out) {
  if (finished()) return false;
  auto& im = *impl_;
  const auto& v = im.videos[im.video];
  const auto& rec = v.recording;
  const auto& sk = rec.skeleton.frames[im.frame];

  out = RecordedFrame{};
  out.video_id = rec.id;
  out.subject = v.entry.label.subject;
  out.frame = sk.frame;
  out.position = static_cast<int>(im.frame) + 1;
  out.due_seconds = im.due(im.video, im.frame);
  out.first_in_video = im.frame == 0;
  out.last_in_video = im.frame + 1 == rec.skeleton.frames.size();
  out.skeleton = &sk;
  for (std::size_t k = 0; k < rec.objects.size(); ++k) {
    RecordedObject o;
    o.slot = static_cast<int>(k) + 1;
    if (k < v.entry.label.object_types.size()) o.type = v.entry.label.object_types[k];
    o.box = rec.objects[k].frames[rec.objects[k].index_of(sk.frame)];   // load_recording checked it
    const auto& c = rec.centroids[k];
    const auto it = std::find_if(c.begin(), c.end(), [&](const raw::ObjectCentroid& x) { return x.frame == sk.frame; });
    if (it != c.end()) o.centroid = *it;
    else o.centroid.frame = sk.frame;   // no line: the fallback (0,0,0), no points, occluded
    out.objects.push_back(std::move(o));
  }
  try {
    ++im.position;   // taken, whether or not its images can be read
    out.rgbd = im.rgbd_of(im.video, sk.frame);
    if (out.rgbd) ++counters_.images;
  } catch (const std::exception& e) {
    im.notes.push_back("video " + rec.id + " frame " + std::to_string(sk.frame) + ": RGB-D frame dropped: " + e.what());
    ++counters_.image_errors;
  }
  ++counters_.frames;
  if (++im.frame == rec.skeleton.frames.size()) {
    im.frame = 0;
    ++im.video;
  }
  return true;
}

}  // namespace afford::streaming
