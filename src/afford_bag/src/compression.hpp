// Chunk compression of MCAP (the specification's "well-known compression formats"): "" (none),
// "lz4" (an LZ4 frame) and "zstd" (a Zstandard frame); CRC32 as zlib computes it (MCAP's CRCs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace afford::bag::detail {

// Throws std::runtime_error("<algorithm>: <what the library said>") on corrupt input, an unknown
// algorithm, or a result whose size is not `uncompressed_size`.
std::vector<std::uint8_t> decompress(const std::string& algorithm, const std::uint8_t* data, std::size_t size,
                                     std::uint64_t uncompressed_size);
// `level`: zstd 1..19 (MCAP's "Fastest" .. "Slowest"); lz4 0 (fast) .. 12 (high compression).
std::vector<std::uint8_t> compress(const std::string& algorithm, const std::vector<std::uint8_t>& data, int level);
bool known_compression(const std::string& algorithm);

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t previous = 0);

}  // namespace afford::bag::detail
