#include "afford_raw/png_reader.hpp"

#include <libdeflate.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "afford_raw/parse_error.hpp"

namespace afford::raw {

namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// The PNG predictor of filter type 4 (PNG specification, 9.4), written so that it compiles to
// selects rather than branches.
inline int paeth(int a, int b, int c) {
  const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
  const int ab = pb < pa ? b : a;   // a unless b is nearer
  return pc < (pb < pa ? pb : pa) ? c : ab;
}

}  // namespace

struct PngReader::Impl {
  libdeflate_decompressor* inflater = nullptr;
  std::vector<unsigned char> file, idat, rows;

  Impl() : inflater(libdeflate_alloc_decompressor()) {
    if (!inflater) throw std::bad_alloc();
  }
  ~Impl() { libdeflate_free_decompressor(inflater); }

  void read_file(const std::filesystem::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw ParseError(path, 0, "", "cannot open PNG");
    std::fseek(f, 0, SEEK_END);
    const long size = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    file.resize(size > 0 ? static_cast<std::size_t>(size) : 0);
    const std::size_t got = file.empty() ? 0 : std::fread(file.data(), 1, file.size(), f);
    std::fclose(f);
    if (size < 0 || got != file.size()) throw ParseError(path, 0, "", "cannot read PNG");
  }

  // Undoes the row filters in place: `rows` holds height rows of (1 filter byte + row bytes).
  void unfilter(const std::filesystem::path& path, std::size_t row_bytes, int height, int bpp) {
    if (bpp == 3) unfilter_rows<3>(path, row_bytes, height);
    else unfilter_rows<2>(path, row_bytes, height);
  }

  // The byte distance to the same channel of the pixel on the left is a constant, so that the
  // compiler unrolls and keeps the channels apart; the first pixel and the first row (whose
  // left / upper neighbours are zero) are done on their own, so the inner loops have no branch.
  template <int Bpp>
  void unfilter_rows(const std::filesystem::path& path, std::size_t row_bytes, int height) {
    const std::size_t stride = row_bytes + 1;
    std::vector<unsigned char>& zeros = zero_row;
    zeros.assign(row_bytes, 0);
    for (int y = 0; y < height; ++y) {
      unsigned char* row = rows.data() + static_cast<std::size_t>(y) * stride;
      const unsigned char filter = row[0];
      unsigned char* cur = row + 1;
      const unsigned char* prev = y > 0 ? cur - stride : zeros.data();
      switch (filter) {
        case 0: break;
        case 1:
          for (std::size_t i = Bpp; i < row_bytes; ++i) cur[i] = static_cast<unsigned char>(cur[i] + cur[i - Bpp]);
          break;
        case 2:
          for (std::size_t i = 0; i < row_bytes; ++i) cur[i] = static_cast<unsigned char>(cur[i] + prev[i]);
          break;
        case 3:
          for (std::size_t i = 0; i < Bpp; ++i) cur[i] = static_cast<unsigned char>(cur[i] + (prev[i] >> 1));
          for (std::size_t i = Bpp; i < row_bytes; ++i)
            cur[i] = static_cast<unsigned char>(cur[i] + ((cur[i - Bpp] + prev[i]) >> 1));
          break;
        case 4:
          for (std::size_t i = 0; i < Bpp; ++i) cur[i] = static_cast<unsigned char>(cur[i] + prev[i]);   // Paeth(0, b, 0) = b
          for (std::size_t i = Bpp; i < row_bytes; ++i)
            cur[i] = static_cast<unsigned char>(cur[i] + paeth(cur[i - Bpp], prev[i], prev[i - Bpp]));
          break;
        default:
          throw ParseError(path, 0, "", "corrupt PNG: row " + std::to_string(y) + " has filter type " +
                                            std::to_string(filter) + " (0-4)");
      }
    }
  }
  std::vector<unsigned char> zero_row;
};

PngReader::PngReader() : impl_(std::make_unique<Impl>()) {}
PngReader::~PngReader() = default;
PngReader::PngReader(PngReader&&) noexcept = default;
PngReader& PngReader::operator=(PngReader&&) noexcept = default;

bool PngReader::decode(const std::filesystem::path& path, Form form, int& width, int& height,
                       std::vector<std::uint8_t>* rgb, std::vector<std::uint16_t>* grey) {
  auto& im = *impl_;
  im.read_file(path);
  const auto& buf = im.file;
  const auto corrupt = [&](const std::string& what) { return ParseError(path, 0, "", "corrupt PNG: " + what); };
  if (buf.size() < 8 || std::memcmp(buf.data(), kSignature, 8) != 0) throw ParseError(path, 0, "", "not a PNG file");
  std::size_t at = 8;
  std::uint32_t w = 0, h = 0;
  bool header = false, end = false;
  im.idat.clear();
  while (!end) {
    if (buf.size() - at < 12) throw corrupt("truncated (no IEND chunk)");
    const std::uint32_t length = be32(&buf[at]);
    if (length > buf.size() - at - 12) throw corrupt("truncated chunk at byte " + std::to_string(at));
    const unsigned char* type = &buf[at + 4];
    const unsigned char* data = type + 4;
    const std::string name(reinterpret_cast<const char*>(type), 4);
    if (be32(data + length) != static_cast<std::uint32_t>(libdeflate_crc32(0, type, length + 4)))
      throw corrupt("CRC mismatch in chunk " + name + " at byte " + std::to_string(at));
    if (name == "IHDR") {
      if (length != 13) throw corrupt("IHDR of " + std::to_string(length) + " bytes");
      w = be32(data);
      h = be32(data + 4);
      const int depth = data[8], colour = data[9];
      if (w == 0 || h == 0 || w > 1u << 15 || h > 1u << 15)
        throw corrupt("size " + std::to_string(w) + "x" + std::to_string(h));
      if (data[10] != 0 || data[11] != 0) throw corrupt("unknown compression or filter method");
      const bool ours = data[12] == 0 && (form == Form::Rgb8 ? depth == 8 && colour == 2 : depth == 16 && colour == 0);
      if (!ours) return false;   // another form: the caller's general decoder
      header = true;
    } else if (!header) {
      throw corrupt("chunk " + name + " before IHDR");
    } else if (name == "IDAT") {
      im.idat.insert(im.idat.end(), data, data + length);
    } else if (name == "IEND") {
      end = true;
    } else if (!(type[0] & 0x20)) {   // an unknown critical chunk (PLTE has no place in these forms)
      throw corrupt("unexpected critical chunk " + name);
    }
    at += 12 + length;
  }
  if (!header) throw corrupt("no IHDR chunk");
  if (im.idat.empty()) throw corrupt("no image data (IDAT)");
  const int bpp = form == Form::Rgb8 ? 3 : 2;
  const std::size_t row_bytes = static_cast<std::size_t>(w) * bpp;
  // Deflate expands at most 1032:1 (a 258-byte match per 2 bits, RFC 1951): a header that claims
  // more than its data can hold is refused before the buffer is made, so that a file of a few
  // bytes cannot have a 3 GB buffer (32768 x 32768 x 3) allocated and zeroed.
  if ((row_bytes + 1) * h / 1032 > im.idat.size())
    throw corrupt("image data of " + std::to_string(im.idat.size()) + " bytes cannot hold " + std::to_string(w) + "x" +
                  std::to_string(h));
  im.rows.resize((row_bytes + 1) * h);
  const auto r = libdeflate_zlib_decompress(im.inflater, im.idat.data(), im.idat.size(), im.rows.data(), im.rows.size(), nullptr);
  if (r == LIBDEFLATE_SHORT_OUTPUT) throw corrupt("image data shorter than " + std::to_string(w) + "x" + std::to_string(h));
  if (r == LIBDEFLATE_INSUFFICIENT_SPACE) throw corrupt("image data longer than " + std::to_string(w) + "x" + std::to_string(h));
  if (r != LIBDEFLATE_SUCCESS) throw corrupt("image data does not inflate (bad deflate stream or Adler-32)");
  im.unfilter(path, row_bytes, static_cast<int>(h), bpp);
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  if (form == Form::Rgb8) {
    rgb->resize(pixels * 3);
    for (std::uint32_t y = 0; y < h; ++y) std::memcpy(rgb->data() + y * row_bytes, &im.rows[y * (row_bytes + 1) + 1], row_bytes);
  } else {
    grey->resize(pixels);
    for (std::uint32_t y = 0; y < h; ++y) {
      const unsigned char* src = &im.rows[y * (row_bytes + 1) + 1];
      std::uint16_t* out = grey->data() + static_cast<std::size_t>(y) * w;
      for (std::uint32_t x = 0; x < w; ++x) out[x] = static_cast<std::uint16_t>(src[2 * x] << 8 | src[2 * x + 1]);   // PNG is big-endian
    }
  }
  return true;
}

}  // namespace afford::raw
