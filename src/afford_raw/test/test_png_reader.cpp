// PngReader against OpenCV's decoder (libpng) as the oracle, on images whose rows make libpng's
// adaptive filter choice differ (flat, gradients, noise), and on damaged files.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <iterator>
#include <random>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/png_reader.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_test_support/temp_dir.hpp"

using afford::testing::TempDir;
using namespace afford::raw;

namespace {

// Rows of four kinds, so that the encoder picks several of the five filter types.
RgbdFrame varied_frame(int frame, int w, int h) {
  RgbdFrame f;
  f.frame = frame;
  f.resize(w, h);
  std::mt19937 rng(frame);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const int kind = (v / 3) % 4;
      for (int c = 0; c < 3; ++c) {
        const int value = kind == 0 ? 90 : kind == 1 ? u * 3 + c * 40 : kind == 2 ? v * 5 + u + c : int(rng() % 256);
        f.rgb[3 * i + c] = static_cast<std::uint8_t>(value);
      }
      f.depth[i] = static_cast<std::uint16_t>(kind == 3 ? rng() % 8000 : kind == 0 ? 0 : 700 + 13 * u + 29 * v);
    }
  return f;
}

std::vector<char> bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::filesystem::path& p, const std::vector<char>& b) {
  std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

std::string error_of(PngReader& r, const std::filesystem::path& p, PngReader::Form form) {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> grey;
  try {
    r.decode(p, form, w, h, &rgb, &grey);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PngReader, DecodesAsOpenCvDoesAndReusesOneReader) {
  TempDir d;
  PngReader reader;
  RgbdFrame into;   // reused from frame to frame, as the player does
  for (int frame : {1, 2, 3}) {
    const RgbdFrame f = varied_frame(frame, 97 + frame, 61);
    write_png_pair(f, d.path);
    read_png_pair(d.path, frame, into, reader);
    EXPECT_EQ(into.frame, frame);
    EXPECT_EQ(into.width, f.width);
    EXPECT_EQ(into.height, f.height);
    EXPECT_EQ(into.rgb, f.rgb) << "frame " << frame;
    EXPECT_EQ(into.depth, f.depth) << "frame " << frame;
    // The oracle: libpng through OpenCV, on the same files.
    const cv::Mat bgr = cv::imread((d.path / ("RGB_" + std::to_string(frame) + ".png")).string(), cv::IMREAD_COLOR);
    ASSERT_EQ(bgr.cols, f.width);
    EXPECT_EQ(bgr.at<cv::Vec3b>(40, 50)[0], into.rgb[3 * (40 * f.width + 50) + 2]);
  }
}

TEST(PngReader, OtherFormsAreLeftToTheGeneralDecoder) {
  TempDir d;
  cv::Mat grey8(4, 5, CV_8UC1, cv::Scalar(7)), bgra(4, 5, CV_8UC4, cv::Scalar(1, 2, 3, 4));
  ASSERT_TRUE(cv::imwrite((d.path / "grey8.png").string(), grey8));
  ASSERT_TRUE(cv::imwrite((d.path / "bgra.png").string(), bgra));
  PngReader r;
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> grey;
  EXPECT_FALSE(r.decode(d.path / "grey8.png", PngReader::Form::Grey16, w, h, &rgb, &grey));
  EXPECT_FALSE(r.decode(d.path / "bgra.png", PngReader::Form::Rgb8, w, h, &rgb, &grey));
  EXPECT_TRUE(rgb.empty() && grey.empty());
  // read_png_pair still reads an RGBA colour image (through OpenCV), alpha dropped.
  ASSERT_TRUE(cv::imwrite((d.path / "RGB_4.png").string(), bgra));
  cv::Mat depth(4, 5, CV_16UC1, cv::Scalar(1234));
  ASSERT_TRUE(cv::imwrite((d.path / "Depth_4.png").string(), depth));
  const RgbdFrame f = read_png_pair(d.path, 4);
  EXPECT_EQ(f.rgb[0], 3);
  EXPECT_EQ(f.rgb[2], 1);
  EXPECT_EQ(f.depth[19], 1234);
}

TEST(PngReader, DamagedFilesAreErrorsNamingTheFileAndTheProblem) {
  TempDir d;
  write_png_pair(varied_frame(5, 40, 30), d.path);
  const auto good = bytes_of(d.path / "RGB_5.png");
  PngReader r;
  const auto check = [&](const std::string& name, const std::vector<char>& b, const std::string& problem) {
    write_bytes(d.path / name, b);
    const std::string e = error_of(r, d.path / name, PngReader::Form::Rgb8);
    EXPECT_NE(e.find(name), std::string::npos) << e;
    EXPECT_NE(e.find(problem), std::string::npos) << "expected '" << problem << "' in: " << e;
  };
  auto flipped = good;
  flipped[good.size() / 2] ^= 0x10;   // inside IDAT: its CRC no longer matches
  check("flipped.png", flipped, "CRC mismatch in chunk IDAT");
  check("truncated.png", std::vector<char>(good.begin(), good.begin() + static_cast<long>(good.size() / 2)), "truncated");
  check("text.png", std::vector<char>{'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'}, "not a PNG file");
  check("empty.png", {}, "not a PNG file");
  EXPECT_NE(error_of(r, d.path / "missing.png", PngReader::Form::Rgb8).find("cannot open"), std::string::npos);
  // The reader is still good for the next file after each error.
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  EXPECT_TRUE(r.decode(d.path / "RGB_5.png", PngReader::Form::Rgb8, w, h, &rgb, nullptr));
  EXPECT_EQ(rgb, varied_frame(5, 40, 30).rgb);
  // A damaged frame through read_png_pair: the error names the file.
  write_bytes(d.path / "Depth_5.png", flipped);
  try {
    RgbdFrame f;
    read_png_pair(d.path, 5, f, r);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("Depth_5.png"), std::string::npos) << e.what();
  }
}
