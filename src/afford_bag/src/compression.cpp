#include "compression.hpp"

#include <stdexcept>

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

namespace afford::bag::detail {

bool known_compression(const std::string& algorithm) {
  return algorithm.empty() || algorithm == "lz4" || algorithm == "zstd";
}

namespace {

// The most output a compressed chunk can hold, so a damaged uncompressed_size is refused before
// anything is allocated (found by fuzz_bag_mcap: a size of petabytes aborted the reader). LZ4
// cannot do better than 255:1 (a match length grows 255 bytes per byte); zstd's best is a
// 3-byte RLE block header plus its byte for a 128 KiB block, about 32768:1. Slack for headers.
void check_plausible(const char* algorithm, std::size_t size, std::uint64_t expected, std::uint64_t ratio) {
  const std::uint64_t most = static_cast<std::uint64_t>(size) * ratio + 4096;
  if (expected > most)
    throw std::runtime_error(std::string(algorithm) + ": the chunk says " + std::to_string(expected) +
                             " bytes uncompressed, more than its " + std::to_string(size) +
                             " compressed bytes can hold");
}

std::vector<std::uint8_t> lz4_decompress(const std::uint8_t* data, std::size_t size, std::uint64_t expected) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)))
    throw std::runtime_error("lz4: cannot create a decompression context");
  try {
    check_plausible("lz4", size, expected, 256);
  } catch (...) {
    LZ4F_freeDecompressionContext(ctx);
    throw;
  }
  std::vector<std::uint8_t> out(expected);
  std::size_t in_pos = 0, out_pos = 0;
  std::size_t result = 1;
  while (in_pos < size && result != 0) {
    std::size_t in_len = size - in_pos, out_len = out.size() - out_pos;
    result = LZ4F_decompress(ctx, out.data() + out_pos, &out_len, data + in_pos, &in_len, nullptr);
    if (LZ4F_isError(result)) {
      const std::string what = LZ4F_getErrorName(result);
      LZ4F_freeDecompressionContext(ctx);
      throw std::runtime_error("lz4: " + what);
    }
    in_pos += in_len;
    out_pos += out_len;
    if (in_len == 0 && out_len == 0) break;  // no progress: output full or input exhausted
  }
  LZ4F_freeDecompressionContext(ctx);
  if (result != 0) throw std::runtime_error("lz4: the frame is incomplete");
  if (out_pos != expected)
    throw std::runtime_error("lz4: " + std::to_string(out_pos) + " bytes, the chunk says " + std::to_string(expected));
  return out;
}

std::vector<std::uint8_t> zstd_decompress(const std::uint8_t* data, std::size_t size, std::uint64_t expected) {
  check_plausible("zstd", size, expected, 32768);
  std::vector<std::uint8_t> out(expected);
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != expected)
    throw std::runtime_error("zstd: " + std::to_string(n) + " bytes, the chunk says " + std::to_string(expected));
  return out;
}

}  // namespace

std::vector<std::uint8_t> decompress(const std::string& algorithm, const std::uint8_t* data, std::size_t size,
                                     std::uint64_t uncompressed_size) {
  if (algorithm.empty()) {
    if (size != uncompressed_size)
      throw std::runtime_error("uncompressed chunk of " + std::to_string(size) + " bytes, the chunk says " +
                               std::to_string(uncompressed_size));
    return {data, data + size};
  }
  if (algorithm == "lz4") return lz4_decompress(data, size, uncompressed_size);
  if (algorithm == "zstd") return zstd_decompress(data, size, uncompressed_size);
  throw std::runtime_error("unknown compression \"" + algorithm + "\" (MCAP knows \"\", \"lz4\", \"zstd\")");
}

std::vector<std::uint8_t> compress(const std::string& algorithm, const std::vector<std::uint8_t>& data, int level) {
  if (algorithm.empty()) return data;
  if (algorithm == "zstd") {
    std::vector<std::uint8_t> out(ZSTD_compressBound(data.size()));
    const std::size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
  }
  if (algorithm == "lz4") {
    LZ4F_preferences_t prefs{};
    prefs.compressionLevel = level;
    prefs.frameInfo.contentSize = data.size();
    std::vector<std::uint8_t> out(LZ4F_compressFrameBound(data.size(), &prefs));
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), data.data(), data.size(), &prefs);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
    out.resize(n);
    return out;
  }
  throw std::runtime_error("unknown compression \"" + algorithm + "\" (MCAP knows \"\", \"lz4\", \"zstd\")");
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t previous) {
  uLong crc = previous;
  while (size > 0) {  // zlib takes uInt lengths
    const uInt n = size > (1u << 30) ? (1u << 30) : static_cast<uInt>(size);
    crc = ::crc32(crc, data, n);
    data += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace afford::bag::detail
