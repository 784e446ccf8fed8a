// RGB-D frames in the two CAD-120 forms:
//  * the raw text grid `<id>_rgbd.txt`, the only form the authors' code reads (readData.cpp): one line per frame, the frame
//    number, then R,G,B,D for y = 0..479 (outer) and x = 0..639 (inner), D in mm;
//  * the image release's PNG pairs `RGB_<frame>.png` (8-bit colour) and `Depth_<frame>.png`
//    (16-bit depth in mm) in one folder.
// Frames are large (a text line is ~5 MB), so the text form is read and written one frame at a time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "afford_raw/camera.hpp"
#include "afford_raw/png_reader.hpp"

namespace afford::raw {

struct RgbdFrame {
  int frame = 0;
  int width = kImageWidth, height = kImageHeight;
  std::vector<std::uint8_t> rgb;     // 3 per pixel, row-major, R G B
  std::vector<std::uint16_t> depth;  // 1 per pixel, mm, 0 = no reading

  void resize(int w, int h);
  std::uint16_t depth_at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
};

class RgbdTextReader {
 public:
  explicit RgbdTextReader(const std::filesystem::path& file, int width = kImageWidth,
                          int height = kImageHeight);
  // Reads the next frame; false at the end of the file. ParseError on a malformed line.
  bool next(RgbdFrame& frame);

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  int width_, height_, line_ = 0;
  std::string buf_;
};

class RgbdTextWriter {
 public:
  explicit RgbdTextWriter(const std::filesystem::path& file);
  void write(const RgbdFrame& frame);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  std::string buf_;
};

std::filesystem::path rgbd_text_path(const std::filesystem::path& dir, const std::string& id);

void write_png_pair(const RgbdFrame& frame, const std::filesystem::path& dir);
// Reads RGB_<frame>.png and Depth_<frame>.png from dir; ParseError naming the file when either is
// missing, unreadable, of the wrong type, or the two sizes differ.
RgbdFrame read_png_pair(const std::filesystem::path& dir, int frame);
// The same into `into`, reusing its buffers and the reader's (a player reading frame after frame):
// 8-bit RGB and 16-bit grey PNGs are decoded by PngReader, other forms by OpenCV.
void read_png_pair(const std::filesystem::path& dir, int frame, RgbdFrame& into, PngReader& reader);

}  // namespace afford::raw
