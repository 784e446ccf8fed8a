// A direct MATLAB v5 reader for the two bulk variables of CAD120.mat (X and Xt: cell arrays of
// 0/1 column vectors, ~97% of the file). libmatio decodes them ~15x slower than zlib can inflate
// them (it re-inflates per cell and converts every value to double); the evaluator loads a file
// many times, so these two are inflated once and scanned for their 1s here. Everything else of
// the file is read with libmatio (mat_read.cpp). Internal to the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace afford::dataset::detail {

// One cell of a cell array of numeric arrays.
struct BinaryCell {
  std::vector<std::size_t> dims;
  std::size_t numel = 0;
  std::vector<std::uint32_t> ones;  // column-major linear indices of the values equal to 1
  std::string problem;              // non-empty: why this cell is not a 0/1 numeric array
};

// A growable byte buffer without zero-filling (inflate overwrites it anyway).
class Bytes {
 public:
  void grow(std::size_t n);  // capacity >= n, contents kept
  std::uint8_t* data() { return data_.get(); }
  const std::uint8_t* data() const { return data_.get(); }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return cap_; }
  void set_size(std::size_t n) { size_ = n; }

 private:
  struct Free { void operator()(std::uint8_t* p) const { std::free(p); } };
  std::unique_ptr<std::uint8_t, Free> data_;
  std::size_t size_ = 0, cap_ = 0;
};

class MatBulkFile {
 public:
  // Reads the whole file and lists its top-level variables; throws Error for a file that is not a
  // little-endian MATLAB v5 file or whose elements run past its end (truncated).
  explicit MatBulkFile(const std::filesystem::path& file);

  const std::vector<std::string>& names() const { return names_; }  // file order
  bool has(const std::string& name) const;

  // The cells of cell-array variable `name`; throws Error when it is missing, not a cell array,
  // or its compressed data is corrupt. Cell-level problems land in BinaryCell::problem.
  std::vector<BinaryCell> binary_cells(const std::string& name) const;

  // Inflates every compressed variable except `skip` and throws Error for corrupt data, so that
  // libmatio (which reports zlib errors only as log lines) is never handed a broken stream.
  void verify_compressed(const std::vector<std::string>& skip) const;

  // The file's bytes without the variables `skip`: still a valid MAT file (elements are
  // self-contained), which libmatio reads without stepping through the bulk variables.
  std::string without(const std::vector<std::string>& skip) const;

 private:
  struct Element {
    std::string name;
    std::size_t offset = 0;  // of the data after the 8-byte tag
    std::size_t size = 0;
    bool compressed = false;
    std::size_t begin = 0, end = 0;  // the whole element, tag included, in the file
  };
  Bytes inflate_element(const Element& e, std::size_t limit) const;

  std::filesystem::path file_;
  std::vector<std::uint8_t> bytes_;
  std::vector<Element> elements_;
  std::vector<std::string> names_;
};

}  // namespace afford::dataset::detail
