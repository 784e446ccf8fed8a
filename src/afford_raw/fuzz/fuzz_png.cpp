// The RGB-D pairs' PNG reader (afford_raw's own, png_reader.cpp): the bytes as a file, decoded
// as both forms it handles (8-bit RGB, 16-bit grey) by one reader, as the recording player uses
// it frame after frame. A damaged file may only be a ParseError naming the file; a file of
// another form returns false.
#include <cstdint>
#include <string_view>
#include <vector>

#include "afford_raw/png_reader.hpp"
#include "fuzz_support.hpp"

namespace raw = afford::raw;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static raw::PngReader reader;
  const auto file = afford::fuzz::write_file("fuzz-input.png", std::string_view(reinterpret_cast<const char*>(data), size));
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> grey;
  for (const auto form : {raw::PngReader::Form::Rgb8, raw::PngReader::Form::Grey16}) {
    int w = 0, h = 0;
    try {
      if (reader.decode(file, form, w, h, &rgb, &grey)) {
        const std::size_t pixels = static_cast<std::size_t>(w) * h;
        if (form == raw::PngReader::Form::Rgb8 ? rgb.size() != 3 * pixels : grey.size() != pixels) __builtin_trap();
      }
    } catch (const std::exception& e) {
      afford::fuzz::require_named(e, file.string());
    }
  }
  return 0;
}
