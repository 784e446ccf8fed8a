// PngReader: the two PNG forms of the RGB-D pairs (`RGB_<frame>.png`: 8-bit RGB; `Depth_<frame>.png`:
// 16-bit grey, mm) decoded straight into the caller's buffers, without OpenCV's BGR round trip:
// the file's chunks are checked (signature, CRC of every chunk, IHDR fields, IDAT, IEND), the
// image data inflated with libdeflate (zlib's Adler-32 checked) and its row filters undone.
// The reader keeps its file, inflate and decompressor buffers from one image to the next, so a
// player decoding frame after frame allocates nothing once the first frame is read.
// Any other PNG (palette, alpha, grey colour, interlaced, other depths) is not handled here:
// decode() returns false and the caller falls back to a general decoder. A file that claims one
// of the two forms and is damaged is a ParseError naming the file and the problem.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace afford::raw {

class PngReader {
 public:
  enum class Form { Rgb8, Grey16 };
  PngReader();
  ~PngReader();
  PngReader(PngReader&&) noexcept;
  PngReader& operator=(PngReader&&) noexcept;

  // Reads `file`; when it is of `form`, writes its pixels (row-major; Rgb8: R G B bytes into
  // `rgb`; Grey16: host-order values into `grey`) resized to width x height and returns true.
  // False (nothing written) when the file is a PNG of another form. ParseError when it cannot be
  // read, is not a PNG, or is damaged.
  bool decode(const std::filesystem::path& file, Form form, int& width, int& height, std::vector<std::uint8_t>* rgb,
              std::vector<std::uint16_t>* grey);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afford::raw
