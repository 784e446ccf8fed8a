#include "matio_util.hpp"

#include <cstdint>
#include <cstring>
#include <mutex>

namespace afford::dataset::detail {
namespace {

std::mutex g_mutex;
std::string g_last;

void log_to_buffer(int /*level*/, char* message) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_last = message ? message : "";
}

template <class T>
void append(const void* data, std::size_t n, std::vector<double>& out) {
  const auto* p = static_cast<const T*>(data);
  for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<double>(p[i]));
}

}  // namespace

void quiet_matio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("afford_dataset", log_to_buffer); });
}

std::string last_matio_message() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_last;
}

std::size_t numel(const matvar_t* v) {
  if (!v || v->rank <= 0 || !v->dims) return 0;
  std::size_t n = 1;
  for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
  return n;
}

bool is_numeric(const matvar_t* v) {
  return v && v->class_type >= MAT_C_DOUBLE && v->class_type <= MAT_C_UINT64 && !v->isComplex;
}

bool numbers(const matvar_t* v, std::vector<double>& out) {
  out.clear();
  if (!is_numeric(v)) return false;
  const std::size_t n = numel(v);
  if (n == 0) return true;
  if (!v->data) return false;
  out.reserve(n);
  switch (v->class_type) {
    case MAT_C_DOUBLE: append<double>(v->data, n, out); break;
    case MAT_C_SINGLE: append<float>(v->data, n, out); break;
    case MAT_C_INT8: append<std::int8_t>(v->data, n, out); break;
    case MAT_C_UINT8: append<std::uint8_t>(v->data, n, out); break;
    case MAT_C_INT16: append<std::int16_t>(v->data, n, out); break;
    case MAT_C_UINT16: append<std::uint16_t>(v->data, n, out); break;
    case MAT_C_INT32: append<std::int32_t>(v->data, n, out); break;
    case MAT_C_UINT32: append<std::uint32_t>(v->data, n, out); break;
    case MAT_C_INT64: append<std::int64_t>(v->data, n, out); break;
    case MAT_C_UINT64: append<std::uint64_t>(v->data, n, out); break;
    default: return false;
  }
  return true;
}

bool text(const matvar_t* v, std::string& out) {
  out.clear();
  if (!v || v->class_type != MAT_C_CHAR) return false;
  const std::size_t n = numel(v);
  if (n == 0) return true;
  if (!v->data) return false;
  const std::size_t width = v->nbytes / n;
  const auto* p = static_cast<const unsigned char*>(v->data);
  for (std::size_t i = 0; i < n; ++i) {
    if (width == 2) {
      std::uint16_t c;
      std::memcpy(&c, p + 2 * i, 2);
      out.push_back(c < 128 ? static_cast<char>(c) : '?');
    } else {
      out.push_back(static_cast<char>(p[i * (width ? width : 1)]));
    }
  }
  return true;
}

}  // namespace afford::dataset::detail
