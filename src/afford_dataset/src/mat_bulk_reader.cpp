// MATLAB v5 element format (MathWorks "MAT-File Format", ch. 1): a 128-byte header, then tagged
// elements. A tag is (type u32, size u32), or the "small element" form (size << 16 | type, 4 data
// bytes). miCOMPRESSED (15) holds one zlib-compressed miMATRIX (14); an miMATRIX holds array
// flags, dimensions, name and, for a cell array, one miMATRIX per cell.
#include "mat_bulk_reader.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <limits>

#include <zlib.h>

#include "afford_dataset/error.hpp"

namespace afford::dataset::detail {
namespace {

enum : std::uint32_t {
  miINT8 = 1, miUINT8 = 2, miINT16 = 3, miUINT16 = 4, miINT32 = 5, miUINT32 = 6, miSINGLE = 7,
  miDOUBLE = 9, miINT64 = 12, miUINT64 = 13, miMATRIX = 14, miCOMPRESSED = 15, miUTF8 = 16
};
enum : std::uint8_t { mxCELL = 1, mxSTRUCT = 2, mxCHAR = 4, mxSPARSE = 5, mxDOUBLE = 6, mxUINT64 = 15 };

std::uint32_t load_u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// A bounds-checked cursor over one decoded miMATRIX. Every overrun is a structural problem.
struct Cursor {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos = 0;

  struct Tag {
    std::uint32_t type = 0;
    std::size_t size = 0;
    std::size_t data = 0;  // offset of the payload
    std::size_t next = 0;  // offset of the element after this one (payload padded to 8)
  };

  // check_payload = false: only the tag must lie inside the data (streaming reads the payload
  // later, window by window).
  bool tag(Tag& t, std::string& problem, bool check_payload = true) {
    if (pos + 8 > size) { problem = "element tag runs past the end of the data"; return false; }
    const std::uint32_t w = load_u32(data + pos);
    if (w >> 16) {  // small element: payload in the tag's second word
      t.type = w & 0xffff;
      t.size = w >> 16;
      if (t.size > 4) { problem = "small element larger than 4 bytes"; return false; }
      t.data = pos + 4;
      t.next = pos + 8;
    } else {
      t.type = w;
      t.size = load_u32(data + pos + 4);
      t.data = pos + 8;
      const std::size_t padded = t.type == miCOMPRESSED ? t.size : (t.size + 7) / 8 * 8;
      if (check_payload && t.data + t.size > size) { problem = "element runs past the end of the data"; return false; }
      t.next = check_payload ? std::min(size, t.data + padded) : t.data;
    }
    pos = t.next;
    return true;
  }
};

int type_width(std::uint32_t type) {
  switch (type) {
    case miINT8: case miUINT8: case miUTF8: return 1;
    case miINT16: case miUINT16: return 2;
    case miINT32: case miUINT32: case miSINGLE: return 4;
    case miDOUBLE: case miINT64: case miUINT64: return 8;
    default: return 0;
  }
}

template <class T>
void collect_ones(const std::uint8_t* p, std::size_t n, std::size_t base, BinaryCell& cell) {
  for (std::size_t i = 0; i < n; ++i) {
    // Skip runs of zero bytes fast: the data is ~97% zeros.
    if (sizeof(T) == 1 && i + 8 <= n) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      if (w == 0) { i += 7; continue; }
    }
    T v;
    std::memcpy(&v, p + i * sizeof(T), sizeof(T));
    if (v == T(0)) continue;
    if (v == T(1)) {
      cell.ones.push_back(static_cast<std::uint32_t>(base + i));
    } else if (cell.problem.empty()) {
      cell.problem = "value " + std::to_string(static_cast<double>(v)) + " at index " +
                     std::to_string(base + i + 1) + " is not 0 or 1";
    }
  }
}

void collect_typed(std::uint32_t type, const std::uint8_t* p, std::size_t n, std::size_t base,
                   BinaryCell& cell) {
  switch (type) {
    case miINT8: collect_ones<std::int8_t>(p, n, base, cell); break;
    case miUINT8: collect_ones<std::uint8_t>(p, n, base, cell); break;
    case miINT16: collect_ones<std::int16_t>(p, n, base, cell); break;
    case miUINT16: collect_ones<std::uint16_t>(p, n, base, cell); break;
    case miINT32: collect_ones<std::int32_t>(p, n, base, cell); break;
    case miUINT32: collect_ones<std::uint32_t>(p, n, base, cell); break;
    case miSINGLE: collect_ones<float>(p, n, base, cell); break;
    case miDOUBLE: collect_ones<double>(p, n, base, cell); break;
    case miINT64: collect_ones<std::int64_t>(p, n, base, cell); break;
    case miUINT64: collect_ones<std::uint64_t>(p, n, base, cell); break;
    default: cell.problem = "data of MAT type " + std::to_string(type) + " is not numeric";
  }
}

// Header part of an miMATRIX: flags, dims, name. Returns false with `problem` set.
struct MatrixHeader {
  std::uint8_t cls = 0;
  bool complex = false;
  std::vector<std::size_t> dims;
  std::string name;
};

bool matrix_header(Cursor& c, MatrixHeader& h, std::string& problem) {
  Cursor::Tag t;
  if (!c.tag(t, problem)) return false;
  if (t.type != miUINT32 || t.size != 8) { problem = "array flags missing"; return false; }
  h.cls = c.data[t.data];
  h.complex = (c.data[t.data + 1] & 0x08) != 0;
  if (!c.tag(t, problem)) return false;
  if (t.type != miINT32 || t.size % 4 || t.size < 8) { problem = "dimensions missing"; return false; }
  for (std::size_t k = 0; k < t.size; k += 4) {
    std::int32_t d;
    std::memcpy(&d, c.data + t.data + k, 4);
    if (d < 0) { problem = "negative dimension"; return false; }
    h.dims.push_back(static_cast<std::size_t>(d));
  }
  if (!c.tag(t, problem)) return false;
  if (t.type != miINT8) { problem = "array name missing"; return false; }
  h.name.assign(reinterpret_cast<const char*>(c.data + t.data), t.size);
  return true;
}

std::size_t numel_of(const std::vector<std::size_t>& dims) {
  std::size_t n = 1;
  for (auto d : dims) n *= d;
  return n;
}

// Sequential access to one element's decoded bytes through a fixed window, so the bulk
// variables are never held whole in memory (that costs more in page faults than inflating).
class ElementStream {
 public:
  static constexpr std::size_t kWindow = 1 << 20;

  ElementStream(const std::uint8_t* data, std::size_t size, bool compressed, std::string file,
                std::string var)
      : compressed_(compressed), file_(std::move(file)), var_(std::move(var)) {
    if (!compressed_) {
      cur_ = data;
      end_ = data + size;
      return;
    }
    if (inflateInit(&z_) != Z_OK) throw Error(file_, "", "zlib initialisation failed");
    z_.next_in = const_cast<Bytef*>(data);
    z_.avail_in = static_cast<uInt>(size);
    buf_.resize(kWindow * 2);
    cur_ = end_ = buf_.data();
  }
  ~ElementStream() {
    if (compressed_) inflateEnd(&z_);
  }
  ElementStream(const ElementStream&) = delete;
  ElementStream& operator=(const ElementStream&) = delete;

  // Makes min(n, kWindow) bytes available at ptr() if the element holds that many; returns
  // whether it did. Throws Error for corrupt compressed data.
  bool ensure(std::size_t n) {
    n = std::min(n, kWindow);
    if (avail() >= n || !compressed_ || done_) return avail() >= n;
    const std::size_t keep = avail();
    std::memmove(buf_.data(), cur_, keep);
    cur_ = buf_.data();
    end_ = cur_ + keep;
    while (avail() < n && !done_) {
      z_.next_out = const_cast<std::uint8_t*>(end_);
      z_.avail_out = static_cast<uInt>(buf_.data() + buf_.size() - end_);
      const int rc = inflate(&z_, Z_NO_FLUSH);
      end_ = z_.next_out;
      if (rc == Z_STREAM_END) done_ = true;
      else if (rc != Z_OK && rc != Z_BUF_ERROR) fail(z_.msg ? z_.msg : "inflate failed");
      else if (z_.avail_in == 0 && z_.avail_out != 0) fail("data ends early");
    }
    return avail() >= n;
  }
  const std::uint8_t* ptr() const { return cur_; }
  std::size_t avail() const { return static_cast<std::size_t>(end_ - cur_); }
  void consume(std::size_t n) { cur_ += n; consumed_ += n; }
  std::size_t consumed() const { return consumed_; }
  void skip(std::size_t n) {
    while (n) {
      if (!ensure(std::min(n, kWindow)) && avail() == 0) fail("data ends early");
      const std::size_t take = std::min(n, avail());
      consume(take);
      n -= take;
    }
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(file_, "", "corrupt or truncated compressed variable " + var_ + " (zlib: " + why + ")");
  }

 private:
  bool compressed_;
  std::string file_, var_;
  z_stream z_{};
  std::vector<std::uint8_t> buf_;
  const std::uint8_t* cur_ = nullptr;
  const std::uint8_t* end_ = nullptr;
  std::size_t consumed_ = 0;
  bool done_ = false;
};

// One cell (an miMATRIX of `size` bytes whose tag was consumed): header, then the data in
// windows. Leaves the stream at the cell's end.
BinaryCell stream_cell(ElementStream& st, std::size_t size) {
  BinaryCell cell;
  if (size == 0) return cell;  // an empty cell: [] (0x0)
  const std::size_t end = st.consumed() + size;
  const auto finish = [&] {
    if (st.consumed() < end) st.skip(end - st.consumed());
    return cell;
  };
  st.ensure(std::min<std::size_t>(size, 4096));
  Cursor c{st.ptr(), std::min(st.avail(), size)};
  MatrixHeader h;
  if (!matrix_header(c, h, cell.problem)) return finish();
  cell.dims = h.dims;
  cell.numel = numel_of(h.dims);
  if (h.cls == mxSPARSE || h.cls < mxDOUBLE || h.cls > mxUINT64) {
    cell.problem = "cell is of MATLAB class " + std::to_string(h.cls) + ", not a numeric array";
    return finish();
  }
  if (h.complex) { cell.problem = "cell holds complex numbers"; return finish(); }
  Cursor::Tag t;
  if (!c.tag(t, cell.problem, false)) return finish();
  const int w = type_width(t.type);
  if (w == 0 || t.type == miUTF8) { cell.problem = "cell data is not numeric"; return finish(); }
  if (t.size != cell.numel * static_cast<std::size_t>(w) || t.data + t.size > size) {
    cell.problem = "cell data holds " + std::to_string(t.size / w) + " values for " +
                   std::to_string(cell.numel) + " elements";
    return finish();
  }
  st.consume(t.data);
  cell.ones.reserve(cell.numel / 24);
  std::size_t remaining = t.size, base = 0;
  while (remaining) {
    st.ensure(std::min(remaining, ElementStream::kWindow));
    std::size_t take = std::min(remaining, st.avail());
    take -= take % static_cast<std::size_t>(w);
    if (take == 0) st.fail("data ends early");
    collect_typed(t.type, st.ptr(), take / w, base, cell);
    base += take / w;
    st.consume(take);
    remaining -= take;
  }
  return finish();
}

}  // namespace

void Bytes::grow(std::size_t n) {
  if (n <= cap_) return;
  void* p = std::realloc(data_.get(), n);
  if (!p) throw std::bad_alloc();
  data_.release();
  data_.reset(static_cast<std::uint8_t*>(p));
  cap_ = n;
}

MatBulkFile::MatBulkFile(const std::filesystem::path& file) : file_(file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string(), "", "cannot open the file");
  in.seekg(0, std::ios::end);
  const auto n = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  bytes_.resize(n);
  if (n && !in.read(reinterpret_cast<char*>(bytes_.data()), static_cast<std::streamsize>(n)))
    throw Error(file.string(), "", "cannot read the file");
  if (n < 128) throw Error(file.string(), "", "not a MATLAB v5 file (shorter than its 128-byte header)");
  if (bytes_[126] != 'I' || bytes_[127] != 'M')
    throw Error(file.string(), "", bytes_[126] == 'M' && bytes_[127] == 'I'
                                       ? "big-endian MAT files are not supported"
                                       : "not a MATLAB v5 file (no endian mark in the header)");
  Cursor c{bytes_.data(), bytes_.size(), 128};
  while (c.pos < c.size) {
    const std::size_t at = c.pos;
    Cursor::Tag t;
    std::string problem;
    if (!c.tag(t, problem))
      throw Error(file.string(), "", "truncated or corrupt: the variable at byte " +
                                         std::to_string(at) + " runs past the end of the file (" +
                                         std::to_string(bytes_.size()) + " bytes)");
    if (t.type != miMATRIX && t.type != miCOMPRESSED) continue;  // padding or unknown: skip
    Element e{"", t.data, t.size, t.type == miCOMPRESSED, at, c.pos};
    // The name sits in the first few dozen bytes of the (decoded) matrix.
    const auto head = inflate_element(e, 256);
    MatrixHeader h;
    if (head.size() < 8 || load_u32(head.data()) != miMATRIX) {
      throw Error(file.string(), "", "corrupt: the element at byte " + std::to_string(at) +
                                         " is not a MATLAB array");
    }
    // Only the first 256 bytes are decoded: enough for flags, dims and any sane name.
    Cursor inner{head.data(), head.size(), 8};
    if (!matrix_header(inner, h, problem))
      throw Error(file.string(), "", "corrupt: the array at byte " + std::to_string(at) + ": " +
                                         problem);
    e.name = h.name;
    elements_.push_back(e);
    names_.push_back(h.name);
  }
}

bool MatBulkFile::has(const std::string& name) const {
  for (const auto& n : names_) if (n == name) return true;
  return false;
}

Bytes MatBulkFile::inflate_element(const Element& e, std::size_t limit) const {
  Bytes out;
  if (!e.compressed) {
    // Re-create the miMATRIX tag in front so callers see one layout.
    out.grow(8 + std::min(e.size, limit));
    const std::uint32_t tag[2] = {miMATRIX, static_cast<std::uint32_t>(e.size)};
    std::memcpy(out.data(), tag, 8);
    std::memcpy(out.data() + 8, bytes_.data() + e.offset, out.capacity() - 8);
    out.set_size(out.capacity());
    return out;
  }
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw Error(file_.string(), "", "zlib initialisation failed");
  z.next_in = const_cast<Bytef*>(bytes_.data() + e.offset);
  z.avail_in = static_cast<uInt>(e.size);
  // The bulk variables inflate ~25x; start near that so the buffer rarely moves. Growth uses
  // realloc (no zero-filling, and large blocks are remapped rather than copied).
  std::size_t cap = std::min<std::size_t>(limit, std::max<std::size_t>(4096, e.size * 32));
  int rc = Z_OK;
  for (;;) {
    out.grow(cap);
    z.next_out = out.data() + z.total_out;
    z.avail_out = static_cast<uInt>(std::min<std::size_t>(cap - z.total_out, 1u << 30));
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc == Z_STREAM_END || z.total_out >= limit) break;
    if (rc != Z_OK && rc != Z_BUF_ERROR) break;
    if (z.avail_out != 0) { rc = Z_DATA_ERROR; break; }  // input ended early: truncated
    if (z.total_out >= cap) cap = std::min(limit, cap * 2);
  }
  const std::size_t got = z.total_out;
  const char* msg = z.msg;
  inflateEnd(&z);
  if (rc != Z_STREAM_END && got < limit) {
    throw Error(file_.string(), "", std::string("corrupt or truncated compressed variable ") +
                                        (e.name.empty() ? "" : e.name + " ") + "(zlib: " +
                                        (msg ? msg : "data ends early") + ")");
  }
  out.set_size(std::min(got, limit));
  return out;
}

void MatBulkFile::verify_compressed(const std::vector<std::string>& skip) const {
  for (const auto& e : elements_) {
    if (!e.compressed || std::find(skip.begin(), skip.end(), e.name) != skip.end()) continue;
    inflate_element(e, std::numeric_limits<std::size_t>::max());
  }
}

std::string MatBulkFile::without(const std::vector<std::string>& skip) const {
  std::string out(reinterpret_cast<const char*>(bytes_.data()), 128);
  for (const auto& e : elements_)
    if (std::find(skip.begin(), skip.end(), e.name) == skip.end())
      out.append(reinterpret_cast<const char*>(bytes_.data() + e.begin), e.end - e.begin);
  return out;
}

std::vector<BinaryCell> MatBulkFile::binary_cells(const std::string& name) const {
  const Element* e = nullptr;
  for (const auto& el : elements_) if (el.name == name) e = &el;
  if (!e) throw Error(file_.string(), "", "variable " + name + " is missing");
  ElementStream st(bytes_.data() + e->offset, e->size, e->compressed, file_.string(), name);
  std::string problem;
  const auto bad = [&](const std::string& why) {
    throw Error(file_.string(), "", "variable " + name + ": " + why);
  };
  if (e->compressed) {  // the stream holds the miMATRIX with its tag
    if (!st.ensure(8) || load_u32(st.ptr()) != miMATRIX) bad("not a MATLAB array");
    st.consume(8);
  }
  st.ensure(4096);
  Cursor c{st.ptr(), st.avail()};
  MatrixHeader h;
  if (!matrix_header(c, h, problem)) bad(problem);
  if (h.cls != mxCELL) bad("not a cell array");
  st.consume(c.pos);
  const std::size_t n = numel_of(h.dims);
  std::vector<BinaryCell> cells;
  cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!st.ensure(8) || load_u32(st.ptr()) != miMATRIX)
      bad("cell " + std::to_string(i + 1) + " of " + std::to_string(n) + " is corrupt or missing");
    const std::size_t size = load_u32(st.ptr() + 4);
    st.consume(8);
    cells.push_back(stream_cell(st, size));
  }
  return cells;
}

}  // namespace afford::dataset::detail
