// PngReader against OpenCV's decoder (libpng) as the oracle: on files OpenCV writes (the
// simulator's), on files written here with each of the five row filters, and on damaged files.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <zlib.h>

#include <cstring>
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

// A PNG written here, row filter by row filter (OpenCV's encoder picks one filter for all rows):
// filter type y % 5 for row y (PNG specification, 9.2), or `bad_filter` for row 1.
void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out += static_cast<char>((v >> s) & 0xff);
}

void put_chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

int paeth_predictor(int a, int b, int c) {   // the specification's own form
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// `pixels`: row-major bytes as the PNG stores them (RGB, or big-endian 16-bit grey).
std::string png_with_every_filter(int w, int h, bool rgb, const std::vector<unsigned char>& pixels, int bad_filter = -1) {
  const int bpp = rgb ? 3 : 2;
  const std::size_t row_bytes = static_cast<std::size_t>(w) * bpp;
  std::string filtered;
  for (int y = 0; y < h; ++y) {
    const int filter = y == 1 && bad_filter >= 0 ? bad_filter : y % 5;
    filtered += static_cast<char>(filter);
    for (std::size_t i = 0; i < row_bytes; ++i) {
      const int x = pixels[y * row_bytes + i];
      const int a = i >= static_cast<std::size_t>(bpp) ? pixels[y * row_bytes + i - bpp] : 0;
      const int b = y > 0 ? pixels[(y - 1) * row_bytes + i] : 0;
      const int c = y > 0 && i >= static_cast<std::size_t>(bpp) ? pixels[(y - 1) * row_bytes + i - bpp] : 0;
      const int predicted = filter == 1 ? a : filter == 2 ? b : filter == 3 ? (a + b) / 2 : filter == 4 ? paeth_predictor(a, b, c) : 0;
      filtered += static_cast<char>((x - predicted) & 0xff);
    }
  }
  std::vector<Bytef> packed(compressBound(static_cast<uLong>(filtered.size())));
  uLongf packed_size = static_cast<uLongf>(packed.size());
  compress(packed.data(), &packed_size, reinterpret_cast<const Bytef*>(filtered.data()), static_cast<uLong>(filtered.size()));
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += std::string{static_cast<char>(rgb ? 8 : 16), static_cast<char>(rgb ? 2 : 0), 0, 0, 0};
  put_chunk(out, "IHDR", ihdr);
  const std::string data(reinterpret_cast<const char*>(packed.data()), packed_size);
  put_chunk(out, "IDAT", data.substr(0, data.size() / 2));   // two IDAT chunks: they are one stream
  put_chunk(out, "IDAT", data.substr(data.size() / 2));
  put_chunk(out, "IEND", "");
  return out;
}

}  // namespace

TEST(PngReader, UndoesEveryRowFilterAsLibpngDoes) {
  TempDir d;
  std::mt19937 rng(11);
  for (const bool rgb : {true, false}) {
    const int w = 23, h = 17, bpp = rgb ? 3 : 2;
    std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h * bpp);
    for (std::size_t i = 0; i < pixels.size(); ++i)   // smooth with noise: every predictor matters
      pixels[i] = static_cast<unsigned char>((i % 7) * 30 + (i / (w * bpp)) * 9 + rng() % 40);
    const auto file = d.path / (rgb ? "filters_rgb.png" : "filters_grey.png");
    d.write(file.filename().string(), png_with_every_filter(w, h, rgb, pixels));
    PngReader r;
    int dw = 0, dh = 0;
    std::vector<std::uint8_t> colour;
    std::vector<std::uint16_t> grey;
    ASSERT_TRUE(r.decode(file, rgb ? PngReader::Form::Rgb8 : PngReader::Form::Grey16, dw, dh, &colour, &grey));
    ASSERT_EQ(dw, w);
    ASSERT_EQ(dh, h);
    const cv::Mat oracle = cv::imread(file.string(), rgb ? cv::IMREAD_COLOR : cv::IMREAD_ANYDEPTH);
    ASSERT_FALSE(oracle.empty());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        if (rgb) {
          const auto bgr = oracle.at<cv::Vec3b>(y, x);
          ASSERT_EQ(colour[3 * i], bgr[2]) << "row " << y << " (filter " << y % 5 << ") column " << x;
          ASSERT_EQ(colour[3 * i + 1], bgr[1]);
          ASSERT_EQ(colour[3 * i + 2], bgr[0]);
          ASSERT_EQ(colour[3 * i], pixels[3 * i]);
        } else {
          ASSERT_EQ(grey[i], oracle.at<std::uint16_t>(y, x)) << "row " << y << " (filter " << y % 5 << ") column " << x;
          ASSERT_EQ(grey[i], pixels[2 * i] << 8 | pixels[2 * i + 1]);
        }
      }
  }
  // A filter type the specification does not have.
  d.write("filter5.png", png_with_every_filter(4, 3, true, std::vector<unsigned char>(36, 9), 5));
  PngReader r;
  const std::string e = error_of(r, d.path / "filter5.png", PngReader::Form::Rgb8);
  EXPECT_NE(e.find("filter5.png"), std::string::npos) << e;
  EXPECT_NE(e.find("row 1 has filter type 5"), std::string::npos) << e;
}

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
  // A header claiming 30000 x 30000 over a few bytes of data: refused before a 2.7 GB buffer.
  {
    const std::string small = png_with_every_filter(4, 3, true, std::vector<unsigned char>(36, 7));
    std::string huge = small;
    std::string ihdr;
    put32(ihdr, 30000);
    put32(ihdr, 30000);
    ihdr += std::string{8, 2, 0, 0, 0};
    std::string chunk;
    put_chunk(chunk, "IHDR", ihdr);
    huge.replace(8, chunk.size(), chunk);   // IHDR is the first chunk, 25 bytes
    check("huge.png", std::vector<char>(huge.begin(), huge.end()), "cannot hold 30000x30000");
  }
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
