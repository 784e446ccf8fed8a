// afford_fuzz_seeds OUT [CAD120_DIR]: writes the seeds tools/fuzz.sh cannot copy as they are,
// one folder per harness under OUT, made with the libraries' own writers so that each seed is a
// valid input the fuzzer mutates from: small CAD120.mat and text-format videos cut from the real
// features (synthetic ones too, and alone when the data is absent), a model file and a model
// folder's manifest, raw recording text files, small bags of every storage and compression, and
// one default sample of every CDR type, and small PNGs of the RGB-D pairs' two forms (every row
// filter type, one and two IDAT chunks). Real files used as they are (label files, bags, YAML)
// are copied by tools/fuzz.sh.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <libdeflate.h>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "afford_bag/bag_writer.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/text_format.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_raw/label_files.hpp"
#include "afford_raw/object_centroids.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/segmentation_files.hpp"
#include "afford_raw/skeleton.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "cdr_headers.inc"
#include "fuzz_support.hpp"
#include "model_seed.hpp"

namespace fs = std::filesystem;
namespace ad = afford::dataset;

namespace {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

// The synthetic videos (afford_test_support's reduced layout, object lists cut to each video's
// objects) in the released features' layout: every bit keeps its index inside its block, which
// grows to its CAD-120 size, so write_mat's read-back (it accepts only that layout) takes them.
ad::Dataset in_cad120_layout(ad::Dataset ds) {
  ds.layout = ad::FeatureLayout{};
  for (auto& v : ds.videos) v = afford::learning::synthetic::trimmed(std::move(v));
  return ds;
}

// CAD120.mat seeds: the first `videos` videos of `ds` (small files the fuzzer can mutate fast).
void mat_seeds(const ad::Dataset& ds, const std::string& tag, const fs::path& out) {
  for (int n : {1, 2}) {
    ad::Dataset part = ds;
    part.videos.resize(std::min<std::size_t>(ds.videos.size(), n));
    for (auto& v : part.videos) {
      if (v.segments.size() > 3) {
        v.segments.resize(3);
        v.temporal.resize(2);
      }
    }
    ad::write_mat(part, out / "fuzz_cad120_mat" / (tag + "_" + std::to_string(n) + ".mat"));
  }
}

// Text-format seeds: segment 1, segment 2, temporal 1_2 of the first video, joined as
// fuzz_text_format splits them.
void text_seeds(const ad::Dataset& ds, const std::string& tag, const fs::path& out, const fs::path& tmp) {
  ad::Dataset one = ds;
  one.videos.resize(1);
  const fs::path dir = tmp / ("text_" + tag);
  ad::write_text_format(one, dir);
  const std::string id = one.videos[0].id;
  const std::string sep(afford::fuzz::kPartSeparator);
  const auto seg = [&](const std::string& name) { return slurp(dir / "data" / (id + "_" + name + ".txt")); };
  spit(out / "fuzz_text_format" / (tag + "_1.txt"), seg("1"));
  spit(out / "fuzz_text_format" / (tag + "_2.txt"), seg("1") + sep + seg("2") + sep + seg("1_2"));
}

void model_seeds(const fs::path& out, const fs::path& tmp) {
  const auto model = afford::fuzz::seed_model();
  afford::learning::save_model(model, out / "fuzz_model_file" / "model.txt");
  afford::learning::TrainingRecord record;
  record.training_folds = {1, 2};
  record.training_subjects = {3, 4};
  const fs::path folder = tmp / "model_folder";
  afford::learning::save_model_folder(folder, model, record);
  fs::create_directories(out / "fuzz_model_folder");
  fs::copy_file(folder / afford::learning::kManifestFile, out / "fuzz_model_folder" / "manifest.txt");
}

// The raw recording files, each behind fuzz_raw_text's selector byte.
void raw_seeds(const fs::path& out, const fs::path& tmp) {
  namespace raw = afford::raw;
  const auto put = [&](int selector, const std::string& name, const fs::path& written) {
    spit(out / "fuzz_raw_text" / name, std::string(1, static_cast<char>(selector)) + slurp(written));
  };
  raw::Skeleton skeleton;
  for (int f = 1; f <= 2; ++f) {
    raw::SkeletonFrame frame;
    frame.frame = f;
    for (auto& j : frame.joints) {
      j.position = Eigen::Vector3d(f * 10.5, -20.25, 2000);
      j.position_confidence = 1;
      j.orientation_confidence = 1;
    }
    skeleton.frames.push_back(frame);
  }
  raw::write_skeleton(skeleton, tmp / "skeleton.txt");
  put(0, "skeleton.txt", tmp / "skeleton.txt");
  raw::ObjectTrack track;
  for (int f = 1; f <= 2; ++f) track.frames.push_back({f, 1, {10, 20, 30, 40}, {1, 2, 3, 4, 5, 6}});
  raw::write_object_track(track, tmp / "track.txt");
  put(1, "object_track.txt", tmp / "track.txt");
  raw::write_activity_labels({{"0510175411", "cereal", 1, {"bowl", "box"}}}, tmp / "activity.txt");
  put(2, "activityLabel.txt", tmp / "activity.txt");
  raw::write_labeling({{"0510175411", 1, 40, "reaching", {"reachable", "stationary"}},
                       {"0510175411", 41, 90, "moving", {"movable", "stationary"}}},
                      tmp / "labeling.txt");
  put(3, "labeling.txt", tmp / "labeling.txt");
  raw::write_segmentation({{"0510175411", {{1, 2, 3}, {4, 5}}}}, tmp / "segmentation.txt");
  put(4, "segmentation.txt", tmp / "segmentation.txt");
  raw::SegmentLabel label;
  label.id = "0510175411";
  label.sub_activity = "reaching";
  label.affordances = {"reachable"};
  raw::write_segment_labels({label}, tmp / "segment_labels.txt");
  put(5, "segment_labels.txt", tmp / "segment_labels.txt");
  raw::write_global_transform(Eigen::Matrix4d::Identity(), tmp / "global.txt");
  put(6, "global_transform.txt", tmp / "global.txt");
  raw::CentroidTrack centroids;
  centroids.push_back({1, Eigen::Vector3d(1, 2, 3), 40});
  centroids.push_back({2, Eigen::Vector3d(1, 2, 3), 3});
  raw::write_centroids(centroids, tmp / "centroids.txt");
  put(7, "centroids.txt", tmp / "centroids.txt");
}

// Small bags: two topics, a few messages, each storage and MCAP compression.
void bag_seeds(const fs::path& out, const fs::path& tmp) {
  namespace bag = afford::bag;
  int n = 0;
  for (const auto& [storage, compression] : std::vector<std::pair<std::string, std::string>>{
           {"mcap", ""}, {"mcap", "lz4"}, {"mcap", "zstd"}, {"sqlite3", ""}}) {
    bag::StorageOptions options;
    options.storage_id = storage;
    options.compression = compression;
    options.chunk_size = 64;  // several chunks
    const fs::path uri = tmp / ("bag" + std::to_string(n++));
    {
      bag::BagWriter writer(uri, options);
      writer.create_topic({"/chatter", "std_msgs/msg/String", "cdr", "", ""},
                          {"std_msgs/msg/String", "ros2msg", "string data\n"});
      writer.create_topic({"/flag", "std_msgs/msg/Bool", "cdr", "", ""});
      for (int i = 0; i < 4; ++i) {
        writer.write({"/chatter", 1000 + i, 1000 + i, {0, 1, 0, 0, 3, 0, 0, 0, 'h', 'i', 0, 0}});
        writer.write({"/flag", 1500 + i, 1500 + i, {0, 1, 0, 0, static_cast<std::uint8_t>(i % 2)}});
      }
    }
    const std::string harness = storage == "mcap" ? "fuzz_bag_mcap" : "fuzz_bag_sqlite";
    for (const auto& f : fs::directory_iterator(uri)) {
      const auto name = f.path().filename().string();
      if (name == "metadata.yaml") {
        fs::create_directories(out / "fuzz_bag_metadata");
        fs::copy_file(f.path(), out / "fuzz_bag_metadata" / (uri.filename().string() + ".yaml"));
      } else if (f.path().extension() == ".mcap" || f.path().extension() == ".db3") {
        fs::create_directories(out / harness);
        fs::copy_file(f.path(), out / harness / (uri.filename().string() + "_" + compression + name));
      }
    }
  }
}

// One default-constructed sample of every CDR type, behind its two selector bytes.
void cdr_seeds(const fs::path& out) {
  namespace dds = eprosima::fastdds::dds;
  std::vector<std::unique_ptr<dds::TopicDataType>> types;
#define AFFORD_FUZZ_TYPE(pkg, sub, T) types.emplace_back(new pkg::sub::T##PubSubType());
#include "cdr_types.inc"
#undef AFFORD_FUZZ_TYPE
  fs::create_directories(out / "fuzz_cdr_types");
  for (std::size_t i = 0; i < types.size(); ++i) {
    void* sample = types[i]->createData();
    eprosima::fastrtps::rtps::SerializedPayload_t payload(types[i]->getSerializedSizeProvider(sample)());
    types[i]->serialize(sample, &payload);
    std::string bytes{static_cast<char>(i & 0xff), static_cast<char>(i >> 8)};
    bytes.append(reinterpret_cast<const char*>(payload.data), payload.length);
    spit(out / "fuzz_cdr_types" / ("type" + std::to_string(i)), bytes);
    types[i]->deleteData(sample);
  }
}

// A PNG of `w` x `h` pixels (8-bit RGB, or 16-bit grey when !rgb), row y with filter type y % 5,
// the image data split into `idats` chunks: the reader's every path from valid input.
std::string png_seed(int w, int h, bool rgb, int idats) {
  const auto put32 = [](std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xff);
  };
  const auto chunk = [&](std::string& out, const std::string& type, const std::string& data) {
    put32(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = type + data;
    out += body;
    put32(out, libdeflate_crc32(0, body.data(), body.size()));
  };
  const int bpp = rgb ? 3 : 2;
  std::string rows;
  for (int y = 0; y < h; ++y) {
    rows += static_cast<char>(y % 5);
    for (int i = 0; i < w * bpp; ++i) rows += static_cast<char>((i * 7 + y * 13) & 0xff);  // filtered bytes: any are valid
  }
  libdeflate_compressor* c = libdeflate_alloc_compressor(6);
  std::string packed(libdeflate_zlib_compress_bound(c, rows.size()), '\0');
  packed.resize(libdeflate_zlib_compress(c, rows.data(), rows.size(), packed.data(), packed.size()));
  libdeflate_free_compressor(c);
  std::string out = "\x89PNG\r\n\x1a\n", ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += std::string{static_cast<char>(rgb ? 8 : 16), static_cast<char>(rgb ? 2 : 0), 0, 0, 0};
  chunk(out, "IHDR", ihdr);
  const std::size_t part = (packed.size() + idats - 1) / idats;
  for (std::size_t at = 0; at < packed.size(); at += part) chunk(out, "IDAT", packed.substr(at, part));
  chunk(out, "IEND", "");
  return out;
}

void png_seeds(const fs::path& out) {
  spit(out / "fuzz_png" / "rgb_6x5.png", png_seed(6, 5, true, 1));
  spit(out / "fuzz_png" / "depth_6x5.png", png_seed(6, 5, false, 1));
  spit(out / "fuzz_png" / "rgb_16x10_two_idat.png", png_seed(16, 10, true, 2));
  spit(out / "fuzz_png" / "depth_1x1.png", png_seed(1, 1, false, 1));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: afford_fuzz_seeds OUT [CAD120_DIR]\n");
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path tmp = out / ".tmp";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (const char* h : {"fuzz_cad120_mat", "fuzz_text_format", "fuzz_model_file", "fuzz_model_folder",
                        "fuzz_raw_text", "fuzz_bag_mcap", "fuzz_bag_sqlite", "fuzz_bag_metadata",
                        "fuzz_cdr_types", "fuzz_png"}) {
    fs::create_directories(out / h);
  }
  try {
    auto synthetic = afford::learning::synthetic::make_dataset(2, 5);
    for (auto& v : synthetic.videos) v.subject = 1;  // make_dataset's 2 is not a CAD-120 subject
    mat_seeds(in_cad120_layout(synthetic), "synthetic", out);
    text_seeds(synthetic, "synthetic", out, tmp);
    if (argc > 2 && fs::exists(fs::path(argv[2]) / "features/groundtruth/CAD120.mat")) {
      const auto real = ad::read_mat(fs::path(argv[2]) / "features/groundtruth/CAD120.mat");
      mat_seeds(real, "groundtruth", out);
      text_seeds(real, "groundtruth", out, tmp);
    }
    model_seeds(out, tmp);
    raw_seeds(out, tmp);
    bag_seeds(out, tmp);
    cdr_seeds(out);
    png_seeds(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "afford_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  fs::remove_all(tmp);
  return 0;
}
