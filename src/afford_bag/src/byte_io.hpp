// Little-endian reading and writing of MCAP's primitive types (the MCAP specification,
// "Serialization"): fixed-width integers, uint32-prefixed strings and byte arrays, maps.
// The reader is bounds-checked: running past the end throws std::out_of_range, which the record
// parsers turn into a BagError naming the file and the byte offset.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace afford::bag::detail {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  explicit ByteReader(const std::vector<std::uint8_t>& v) : ByteReader(v.data(), v.size()) {}

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  bool at_end() const { return pos_ == size_; }

  template <typename T>
  T read() {
    need(sizeof(T));
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(static_cast<T>(data_[pos_ + i]) << (8 * i));
    pos_ += sizeof(T);
    return v;
  }
  std::string string() {
    const auto n = read<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  std::vector<std::uint8_t> bytes(std::size_t n) {
    need(n);
    std::vector<std::uint8_t> v(data_ + pos_, data_ + pos_ + n);
    pos_ += n;
    return v;
  }
  const std::uint8_t* view(std::size_t n) {
    need(n);
    const auto* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  std::map<std::string, std::string> string_map() {
    ByteReader inner = sub();
    std::map<std::string, std::string> m;
    while (!inner.at_end()) {
      auto k = inner.string();
      m[k] = inner.string();
    }
    return m;
  }
  // A uint32 byte length, then that many bytes read by the returned reader (MCAP Array and Map).
  ByteReader sub() {
    const auto n = read<std::uint32_t>();
    return ByteReader(view(n), n);
  }
  template <typename K, typename V>
  std::map<K, V> int_map() {
    ByteReader inner = sub();
    std::map<K, V> m;
    while (!inner.at_end()) {
      const K k = inner.read<K>();
      m[k] = inner.read<V>();
    }
    return m;
  }

 private:
  void need(std::size_t n) {
    if (n > size_ - pos_)
      throw std::out_of_range("needs " + std::to_string(n) + " bytes at offset " + std::to_string(pos_) +
                              ", " + std::to_string(size_ - pos_) + " left");
  }
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

class ByteWriter {
 public:
  std::vector<std::uint8_t>& buffer() { return buf_; }
  const std::vector<std::uint8_t>& buffer() const { return buf_; }
  std::size_t size() const { return buf_.size(); }

  template <typename T>
  ByteWriter& put(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) buf_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    return *this;
  }
  ByteWriter& string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    buf_.insert(buf_.end(), s.begin(), s.end());
    return *this;
  }
  ByteWriter& raw(const std::uint8_t* p, std::size_t n) {
    buf_.insert(buf_.end(), p, p + n);
    return *this;
  }
  ByteWriter& raw(const std::vector<std::uint8_t>& v) { return raw(v.data(), v.size()); }
  ByteWriter& string_map(const std::map<std::string, std::string>& m) {
    ByteWriter inner;
    for (const auto& [k, v] : m) inner.string(k).string(v);
    put<std::uint32_t>(static_cast<std::uint32_t>(inner.size()));
    return raw(inner.buf_);
  }
  template <typename K, typename V>
  ByteWriter& int_map(const std::map<K, V>& m) {
    ByteWriter inner;
    for (const auto& [k, v] : m) inner.put<K>(k).template put<V>(v);
    put<std::uint32_t>(static_cast<std::uint32_t>(inner.size()));
    return raw(inner.buf_);
  }

 private:
  std::vector<std::uint8_t> buf_;
};

}  // namespace afford::bag::detail
