#include "afford_raw/rgbd.hpp"

#include <algorithm>
#include <charconv>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/png_reader.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

void RgbdFrame::resize(int w, int h) {
  width = w;
  height = h;
  rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  depth.assign(static_cast<std::size_t>(w) * h, 0);
}

RgbdTextReader::RgbdTextReader(const std::filesystem::path& file, int width, int height)
    : file_(file), in_(file, std::ios::binary), width_(width), height_(height) {
  if (!in_) throw ParseError(file, 0, "", "cannot open RGB-D file");
}

bool RgbdTextReader::next(RgbdFrame& fr) {
  do {
    if (!std::getline(in_, buf_)) return false;
    ++line_;
  } while (trim(buf_).empty());
  const char* p = buf_.data();
  const char* end = buf_.data() + buf_.size();
  while (end > p && (end[-1] == '\r' || end[-1] == ' ' || end[-1] == ',')) --end;
  // One number, then a comma (except after the last). `slot` is -1 for the frame number, else
  // pixel*4 + channel; the field name is only built for a message.
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  auto name = [&](long slot) {
    if (slot < 0) return std::string("frame");
    const long i = slot / 4;
    static const char* ch[] = {"R", "G", "B", "D"};
    return std::string(ch[slot % 4]) + " of pixel (x=" + std::to_string(i % width_) + ", y=" +
           std::to_string(i / width_) + ")";
  };
  auto next_int = [&](long slot) {
    while (p < end && *p == ' ') ++p;
    int v = 0;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc()) {
      if (p >= end)
        throw ParseError(file_, line_, name(slot), "truncated frame: expected " + std::to_string(1 + 4 * pixels) + " values");
      throw ParseError(file_, line_, name(slot), "expected an integer near '" + std::string(p, std::min<std::ptrdiff_t>(12, end - p)) + "'");
    }
    p = r.ptr;
    while (p < end && *p == ' ') ++p;
    if (p < end) {
      if (*p != ',') throw ParseError(file_, line_, name(slot), "expected ',' after the value");
      ++p;
    }
    return v;
  };
  fr.frame = next_int(-1);
  fr.resize(width_, height_);
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c) {
      const int v = next_int(static_cast<long>(i * 4 + c));
      if (v < 0 || v > 255) throw ParseError(file_, line_, name(static_cast<long>(i * 4 + c)), "value " + std::to_string(v) + " outside 0..255");
      fr.rgb[i * 3 + c] = static_cast<std::uint8_t>(v);
    }
    const int d = next_int(static_cast<long>(i * 4 + 3));
    if (d < 0 || d > 65535) throw ParseError(file_, line_, name(static_cast<long>(i * 4 + 3)), "depth " + std::to_string(d) + " outside 0..65535");
    fr.depth[i] = static_cast<std::uint16_t>(d);
  }
  if (p < end) throw ParseError(file_, line_, "", "extra values after " + std::to_string(1 + 4 * pixels) + " values");
  return true;
}

RgbdTextWriter::RgbdTextWriter(const std::filesystem::path& file)
    : file_(file), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw ParseError(file, 0, "", "cannot open RGB-D file for writing");
}

void RgbdTextWriter::write(const RgbdFrame& fr) {
  buf_.clear();
  buf_.reserve(static_cast<std::size_t>(fr.width) * fr.height * 16);
  char tmp[16];
  auto put = [&](int v) {
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
  };
  put(fr.frame);
  const std::size_t pixels = static_cast<std::size_t>(fr.width) * fr.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c) { buf_ += ','; put(fr.rgb[i * 3 + c]); }
    buf_ += ',';
    put(fr.depth[i]);
  }
  buf_ += '\n';
  out_ << buf_;
  if (!out_) throw ParseError(file_, 0, "", "write failed");
}

std::filesystem::path rgbd_text_path(const std::filesystem::path& dir, const std::string& id) {
  return dir / (id + "_rgbd.txt");
}

void write_png_pair(const RgbdFrame& fr, const std::filesystem::path& dir) {
  cv::Mat rgb(fr.height, fr.width, CV_8UC3), depth(fr.height, fr.width, CV_16UC1);
  for (int v = 0; v < fr.height; ++v)
    for (int u = 0; u < fr.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * fr.width + u;
      // OpenCV stores BGR.
      rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(fr.rgb[i * 3 + 2], fr.rgb[i * 3 + 1], fr.rgb[i * 3]);
      depth.at<std::uint16_t>(v, u) = fr.depth[i];
    }
  const auto rgb_file = dir / ("RGB_" + std::to_string(fr.frame) + ".png");
  const auto depth_file = dir / ("Depth_" + std::to_string(fr.frame) + ".png");
  if (!cv::imwrite(rgb_file.string(), rgb)) throw ParseError(rgb_file, 0, "", "cannot write PNG");
  if (!cv::imwrite(depth_file.string(), depth)) throw ParseError(depth_file, 0, "", "cannot write PNG");
}

namespace {

// The general decoder (OpenCV) for PNGs of other forms than PngReader's: palette, alpha, other
// depths (BGR in OpenCV, so the channels are swapped back).
void read_rgb_with_opencv(const std::filesystem::path& file, RgbdFrame& fr) {
  const cv::Mat rgb = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (rgb.empty()) throw ParseError(file, 0, "", "not a readable image");
  fr.width = rgb.cols;
  fr.height = rgb.rows;
  fr.rgb.resize(static_cast<std::size_t>(rgb.cols) * rgb.rows * 3);
  for (int v = 0; v < rgb.rows; ++v)
    for (int u = 0; u < rgb.cols; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * fr.width + u;
      const auto bgr = rgb.at<cv::Vec3b>(v, u);
      fr.rgb[i * 3] = bgr[2];
      fr.rgb[i * 3 + 1] = bgr[1];
      fr.rgb[i * 3 + 2] = bgr[0];
    }
}

void read_depth_with_opencv(const std::filesystem::path& file, std::vector<std::uint16_t>& out, int& w, int& h) {
  const cv::Mat depth = cv::imread(file.string(), cv::IMREAD_ANYDEPTH);
  if (depth.empty()) throw ParseError(file, 0, "", "not a readable image");
  if (depth.type() != CV_16UC1) throw ParseError(file, 0, "", "depth PNG must be 16-bit single channel (mm)");
  w = depth.cols;
  h = depth.rows;
  out.resize(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) out[static_cast<std::size_t>(v) * w + u] = depth.at<std::uint16_t>(v, u);
}

}  // namespace

void read_png_pair(const std::filesystem::path& dir, int frame, RgbdFrame& fr, PngReader& reader) {
  const auto rgb_file = dir / ("RGB_" + std::to_string(frame) + ".png");
  const auto depth_file = dir / ("Depth_" + std::to_string(frame) + ".png");
  for (const auto& f : {rgb_file, depth_file})
    if (!std::filesystem::exists(f)) throw ParseError(f, 0, "", "missing PNG of frame " + std::to_string(frame));
  fr.frame = frame;
  if (!reader.decode(rgb_file, PngReader::Form::Rgb8, fr.width, fr.height, &fr.rgb, nullptr))
    read_rgb_with_opencv(rgb_file, fr);
  int w = 0, h = 0;
  if (!reader.decode(depth_file, PngReader::Form::Grey16, w, h, nullptr, &fr.depth))
    read_depth_with_opencv(depth_file, fr.depth, w, h);
  if (w != fr.width || h != fr.height)
    throw ParseError(depth_file, 0, "", "size differs from " + rgb_file.filename().string());
}

RgbdFrame read_png_pair(const std::filesystem::path& dir, int frame) {
  PngReader reader;
  RgbdFrame fr;
  read_png_pair(dir, frame, fr, reader);
  return fr;
}

}  // namespace afford::raw
