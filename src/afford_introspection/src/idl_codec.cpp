#include "idl_codec.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include <functional>

namespace afford::introspection::idl {

namespace {

// --- the IDL subset ----------------------------------------------------------------------

bool file_exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// Comments, preprocessor lines and annotations carry nothing the wire needs.
std::string strip(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 2;
    } else if (text[i] == '#' && (i == 0 || text[i - 1] == '\n')) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text[i] == '@') {  // @default (value=0.0), @key, ...
      ++i;
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
      size_t j = i;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j < text.size() && text[j] == '(') {
        int depth = 0;
        for (i = j; i < text.size(); ++i) {
          if (text[i] == '(') ++depth;
          if (text[i] == ')' && --depth == 0) {
            ++i;
            break;
          }
        }
      }
    } else {
      out += text[i++];
    }
  }
  return out;
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> toks;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) {
      ++i;
    } else if (std::isalnum(c) || c == '_' || c == ':') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' || text[j] == ':')) ++j;
      toks.push_back(text.substr(i, j - i));
      i = j;
    } else if (c == '"' || c == '\'') {
      size_t j = text.find(static_cast<char>(c), i + 1);
      if (j == std::string::npos) j = text.size() - 1;
      toks.push_back(text.substr(i, j - i + 1));
      i = j + 1;
    } else {
      toks.push_back(std::string(1, static_cast<char>(c)));
      ++i;
    }
  }
  return toks;
}

const std::map<std::string, Kind>& primitives() {
  static const std::map<std::string, Kind> m{
      {"boolean", Kind::Bool}, {"octet", Kind::Octet}, {"char", Kind::Char}, {"int8", Kind::Int8},
      {"uint8", Kind::UInt8}, {"int16", Kind::Int16}, {"uint16", Kind::UInt16}, {"short", Kind::Int16},
      {"int32", Kind::Int32}, {"uint32", Kind::UInt32}, {"long", Kind::Int32}, {"int64", Kind::Int64},
      {"uint64", Kind::UInt64}, {"float", Kind::Float}, {"double", Kind::Double}, {"string", Kind::String}};
  return m;
}

class Parser {
 public:
  Parser(std::vector<std::string> toks, std::string file) : t_(std::move(toks)), file_(std::move(file)) {}

  std::vector<Struct> parse() {
    std::vector<Struct> out;
    std::vector<std::string> scope;
    while (i_ < t_.size()) {
      const std::string& tok = next();
      if (tok == "module") {
        scope.push_back(next());
        expect("{");
      } else if (tok == "}") {
        if (scope.empty()) fail("unbalanced '}'");
        scope.pop_back();
        if (peek() == ";") ++i_;
      } else if (tok == "struct") {
        Struct s;
        std::string name = next();
        if (name.size() > 1 && name[0] == '_') name = name.substr(1);  // _String: see field()
        s.name = join(scope) + "::" + name;
        expect("{");
        while (peek() != "}") s.fields.push_back(field(scope));
        expect("}");
        expect(";");
        out.push_back(std::move(s));
      } else if (tok == "const" || tok == "typedef" || tok == "enum") {
        if (tok != "const") fail("'" + tok + "' is not supported by the CLI's IDL reader");
        while (next() != ";") {}
      } else if (tok == ";") {
      } else {
        fail("unexpected '" + tok + "'");
      }
    }
    return out;
  }

 private:
  static std::string join(const std::vector<std::string>& scope) {
    std::string s;
    for (const auto& p : scope) s += (s.empty() ? "" : "::") + p;
    return s;
  }
  const std::string& peek() const {
    static const std::string end;
    return i_ < t_.size() ? t_[i_] : end;
  }
  const std::string& next() {
    if (i_ >= t_.size()) fail("unexpected end of file");
    return t_[i_++];
  }
  void expect(const std::string& what) {
    const std::string got = next();
    if (got != what) fail("expected '" + what + "', found '" + got + "'");
  }
  uint32_t number() {
    const std::string tok = next();
    char* end = nullptr;
    const unsigned long v = std::strtoul(tok.c_str(), &end, 10);
    if (tok.empty() || *end) fail("expected a number, found '" + tok + "'");
    return static_cast<uint32_t>(v);
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(file_ + ": " + why);
  }

  // <type> into f (kind, struct name, string bound)
  void element(Field& f, const std::vector<std::string>& scope) {
    std::string name = next();
    if (name == "unsigned") name = "u" + next();  // "unsigned long" is not rosidl's, but cheap
    if (name == "ulong") name = "uint32";
    auto it = primitives().find(name);
    if (it != primitives().end()) {
      f.kind = it->second;
      if (f.kind == Kind::String && peek() == "<") {
        ++i_;
        f.string_bound = number();
        expect(">");
      }
      return;
    }
    f.kind = Kind::Struct;
    // rosidl writes scoped names; a bare name is relative to the enclosing module.
    f.struct_name = name.find("::") == std::string::npos ? join(scope) + "::" + name
                                                          : (name.rfind("::", 0) == 0 ? name.substr(2) : name);
  }

  Field field(const std::vector<std::string>& scope) {
    Field f;
    if (peek() == "sequence") {
      ++i_;
      expect("<");
      element(f, scope);
      f.shape = Field::Shape::Sequence;
      if (peek() == ",") {
        ++i_;
        f.length = number();
      }
      expect(">");
    } else {
      element(f, scope);
    }
    f.name = next();
    // IDL escapes a member that clashes with a type name case-insensitively with '_'; the
    // generator (and ROS 2) drop the escape.
    if (f.name.size() > 1 && f.name[0] == '_') f.name = f.name.substr(1);
    // T name[N][M] (afford_msgs' 3x3 matrices): on the wire N*M elements in row-major order,
    // shown and read as one flat list.
    while (peek() == "[") {
      ++i_;
      if (f.shape == Field::Shape::Sequence) fail("arrays of sequences are not supported");
      f.length = (f.shape == Field::Shape::Array ? f.length : 1) * number();
      f.shape = Field::Shape::Array;
      expect("]");
    }
    expect(";");
    return f;
  }

  std::vector<std::string> t_;
  std::string file_;
  size_t i_ = 0;
};

// "pkg/msg/T", "pkg::msg::T", "pkg::msg::dds_::T_" -> {"pkg", "msg", "T"}
std::vector<std::string> split_type(const std::string& type) {
  std::string s = type;
  for (size_t p; (p = s.find("::")) != std::string::npos;) s.replace(p, 2, "/");
  std::vector<std::string> parts;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, '/');) {
    if (part != "dds_") parts.push_back(part);
  }
  if (parts.size() != 3 || parts[0].empty() || parts[2].empty()) {
    throw std::runtime_error("'" + type + "' is not a ROS 2 type name (package/msg/Name or package/srv/Name)");
  }
  if (type.find("dds_") != std::string::npos && parts[2].back() == '_') parts[2].pop_back();
  if (parts[2].size() > 1 && parts[2][0] == '_') parts[2].erase(0, 1);  // IDL's escape, as above
  return parts;
}

// --- CDR -----------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& b) : b_(b) {
    if (b_.size() < 4) throw std::runtime_error("sample shorter than the 4-byte encapsulation header");
    if (b_[1] != 0x01) throw std::runtime_error("not little-endian plain CDR (encapsulation " + std::to_string(b_[1]) + ")");
    pos_ = 4;
  }
  void align(size_t n) {
    const size_t off = pos_ - 4;
    pos_ += (n - off % n) % n;
  }
  template <class T>
  T get() {
    align(sizeof(T));
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str() {
    const uint32_t n = get<uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    if (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  uint32_t count() {
    const uint32_t n = get<uint32_t>();
    if (n > b_.size() - pos_) {  // every element takes at least one byte (a string: four)
      throw std::runtime_error("sequence length " + std::to_string(n) + " exceeds the " +
                               std::to_string(b_.size() - pos_) + " bytes left");
    }
    return n;
  }

 private:
  void need(size_t n) const {
    if (pos_ > b_.size() || b_.size() - pos_ < n) throw std::runtime_error("truncated sample (ran out of bytes)");
  }
  const std::vector<uint8_t>& b_;
  size_t pos_ = 0;
};

class Writer {
 public:
  Writer() : b_{0x00, 0x01, 0x00, 0x00} {}  // CDR_LE
  void align(size_t n) {
    const size_t off = b_.size() - 4;
    b_.resize(b_.size() + (n - off % n) % n, 0);
  }
  template <class T>
  void put(T v) {
    align(sizeof(T));
    const size_t at = b_.size();
    b_.resize(at + sizeof(T));
    std::memcpy(b_.data() + at, &v, sizeof(T));
  }
  void str(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    b_.insert(b_.end(), s.begin(), s.end());
    b_.push_back(0);
  }
  std::vector<uint8_t> take() { return std::move(b_); }  // no trailing padding, as Fast CDR

 private:
  std::vector<uint8_t> b_;
};

// As `ros2 topic echo` prints a number (PyYAML's float: Python's repr, the shortest text that
// reads back the same, fixed point for decimal exponents -4..15, else d.ddde+XX; ".0" added where
// there is no point): 20.0, 0.1, 1.0e-05, 1.0e+16. A float field gets the shortest text that reads
// back the same float (ROS 2 widens it to a double first and prints 0.10000000149011612).
std::string number_text(double v, int max_digits) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  for (int p = 1; p <= max_digits; ++p) {  // d.ddde[+-]XX with p significant digits
    std::snprintf(buf, sizeof buf, "%.*e", p - 1, v);
    if (max_digits > 9 ? std::strtod(buf, nullptr) == v
                       : static_cast<float>(std::strtod(buf, nullptr)) == static_cast<float>(v)) break;
  }
  const std::string sci = buf;
  const size_t e = sci.find('e');
  const int exponent = std::atoi(sci.c_str() + e + 1);
  std::string digits;
  for (size_t i = 0; i < e; ++i)
    if (std::isdigit(static_cast<unsigned char>(sci[i]))) digits += sci[i];
  const std::string sign = std::signbit(v) ? "-" : "";
  if (exponent < -4 || exponent >= 16) {
    std::string mantissa = digits.substr(0, 1) + "." + (digits.size() > 1 ? digits.substr(1) : "0");
    char exp_text[16];
    std::snprintf(exp_text, sizeof exp_text, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return sign + mantissa + exp_text;
  }
  if (exponent < 0) return sign + "0." + std::string(static_cast<size_t>(-exponent - 1), '0') + digits;
  const size_t point = static_cast<size_t>(exponent) + 1;
  if (digits.size() <= point) return sign + digits + std::string(point - digits.size(), '0') + ".0";
  return sign + digits.substr(0, point) + "." + digits.substr(point);
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

class YamlPrinter {
 public:
  YamlPrinter(Registry& reg, Reader& in, size_t truncate) : reg_(reg), in_(in), truncate_(truncate) {}

  void print_struct(const Struct& s, int indent, std::ostream& os) {
    for (const auto& f : s.fields) {
      os << std::string(indent, ' ') << f.name << ":";
      if (f.shape == Field::Shape::Single) {
        if (f.kind == Kind::Struct) {
          os << "\n";
          print_struct(reg_.get(f.struct_name), indent + 2, os);
        } else {
          os << " " << scalar(f.kind) << "\n";
        }
        continue;
      }
      const uint32_t n = f.shape == Field::Shape::Array ? f.length : in_.count();
      if (n == 0) {
        os << " []\n";
        continue;
      }
      os << "\n";
      for (uint32_t i = 0; i < n; ++i) {
        const bool shown = i < truncate_;
        if (f.kind == Kind::Struct) {
          const Struct& es = reg_.get(f.struct_name);
          std::ostringstream item;
          print_struct(es, indent + 2, item);
          if (shown) {
            std::string text = item.str();  // "- " replaces the first item line's indent
            if (text.size() >= static_cast<size_t>(indent) + 2) text.replace(indent, 2, "- ");
            os << text;
          }
        } else {
          const std::string v = scalar(f.kind);
          if (shown) os << std::string(indent, ' ') << "- " << v << "\n";
        }
        if (i == truncate_ && n > truncate_) os << std::string(indent, ' ') << "- '...'\n";
      }
    }
  }

 private:
  std::string scalar(Kind k) {
    switch (k) {
      case Kind::Bool: return in_.get<uint8_t>() ? "true" : "false";
      case Kind::Octet: case Kind::UInt8: case Kind::Char: return std::to_string(in_.get<uint8_t>());
      case Kind::Int8: return std::to_string(in_.get<int8_t>());
      case Kind::Int16: return std::to_string(in_.get<int16_t>());
      case Kind::UInt16: return std::to_string(in_.get<uint16_t>());
      case Kind::Int32: return std::to_string(in_.get<int32_t>());
      case Kind::UInt32: return std::to_string(in_.get<uint32_t>());
      case Kind::Int64: return std::to_string(in_.get<int64_t>());
      case Kind::UInt64: return std::to_string(in_.get<uint64_t>());
      case Kind::Float: return number_text(in_.get<float>(), 9);
      case Kind::Double: return number_text(in_.get<double>(), 17);
      case Kind::String: {
        std::string s = in_.str();
        if (s.size() > truncate_) s = s.substr(0, truncate_) + "...";
        return quote(s);
      }
      case Kind::Struct: break;
    }
    return "";
  }

  Registry& reg_;
  Reader& in_;
  size_t truncate_;
};

class YamlEncoder {
 public:
  YamlEncoder(Registry& reg, Writer& out) : reg_(reg), out_(out) {}

  void encode_struct(const Struct& s, const YAML::Node& v, const std::string& path) {
    if (v && !v.IsNull() && !v.IsMap()) fail(path, "must be a map of fields like {name: value}");
    if (v && v.IsMap()) {
      for (const auto& kv : v) {
        const std::string key = kv.first.as<std::string>();
        bool known = false;
        for (const auto& f : s.fields) known = known || f.name == key;
        if (!known) {
          std::string names;
          for (const auto& f : s.fields) names += (names.empty() ? "" : ", ") + f.name;
          fail(join(path, key), "is not a field of " + s.name + " (fields: " + names + ")");
        }
      }
    }
    for (const auto& f : s.fields) {
      const YAML::Node fv = v && v.IsMap() ? v[f.name] : YAML::Node();
      encode_field(f, fv, join(path, f.name));
    }
  }

 private:
  static std::string join(const std::string& path, const std::string& name) {
    return path.empty() ? name : path + "." + name;
  }
  [[noreturn]] static void fail(const std::string& path, const std::string& why) {
    throw std::runtime_error("field '" + path + "' " + why);
  }

  void encode_field(const Field& f, const YAML::Node& v, const std::string& path) {
    if (f.shape == Field::Shape::Single) {
      element(f, v, path);
      return;
    }
    const bool given = v && !v.IsNull();
    if (given && !v.IsSequence()) fail(path, "must be a list like [a, b]");
    const size_t n = given ? v.size() : 0;
    if (f.shape == Field::Shape::Array) {
      if (given && n != f.length) {
        fail(path, "has " + std::to_string(n) + " elements; the array needs exactly " + std::to_string(f.length));
      }
      for (uint32_t i = 0; i < f.length; ++i) element(f, given ? v[i] : YAML::Node(), path + "[" + std::to_string(i) + "]");
      return;
    }
    if (f.length && n > f.length) {
      fail(path, "has " + std::to_string(n) + " elements; the sequence allows at most " + std::to_string(f.length));
    }
    out_.put<uint32_t>(static_cast<uint32_t>(n));
    for (size_t i = 0; i < n; ++i) element(f, v[i], path + "[" + std::to_string(i) + "]");
  }

  template <class T>
  T integer(const YAML::Node& v, const std::string& path) {
    if (!v || v.IsNull()) return 0;
    if (!v.IsScalar()) fail(path, "must be an integer");
    const std::string s = v.Scalar();
    errno = 0;
    char* end = nullptr;
    if (std::numeric_limits<T>::is_signed) {
      const long long x = std::strtoll(s.c_str(), &end, 0);
      if (s.empty() || *end || errno || x < static_cast<long long>(std::numeric_limits<T>::min()) ||
          x > static_cast<long long>(std::numeric_limits<T>::max())) {
        fail(path, "= '" + s + "' is not an integer in [" + std::to_string(+std::numeric_limits<T>::min()) +
                       ", " + std::to_string(+std::numeric_limits<T>::max()) + "]");
      }
      return static_cast<T>(x);
    }
    const unsigned long long x = std::strtoull(s.c_str(), &end, 0);
    if (s.empty() || s[0] == '-' || *end || errno || x > static_cast<unsigned long long>(std::numeric_limits<T>::max())) {
      fail(path, "= '" + s + "' is not an integer in [0, " + std::to_string(+std::numeric_limits<T>::max()) + "]");
    }
    return static_cast<T>(x);
  }

  double real(const YAML::Node& v, const std::string& path) {
    if (!v || v.IsNull()) return 0;
    try {
      return v.as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "= '" + (v.IsScalar() ? v.Scalar() : std::string("...")) + "' is not a number");
    }
  }

  void element(const Field& f, const YAML::Node& v, const std::string& path) {
    switch (f.kind) {
      case Kind::Bool: {
        bool b = false;
        if (v && !v.IsNull()) {
          try {
            b = v.as<bool>();
          } catch (const YAML::Exception&) {
            fail(path, "= '" + (v.IsScalar() ? v.Scalar() : std::string("...")) + "' is not true or false");
          }
        }
        out_.put<uint8_t>(b ? 1 : 0);
        return;
      }
      case Kind::Octet: case Kind::UInt8: case Kind::Char: out_.put(integer<uint8_t>(v, path)); return;
      case Kind::Int8: out_.put(integer<int8_t>(v, path)); return;
      case Kind::Int16: out_.put(integer<int16_t>(v, path)); return;
      case Kind::UInt16: out_.put(integer<uint16_t>(v, path)); return;
      case Kind::Int32: out_.put(integer<int32_t>(v, path)); return;
      case Kind::UInt32: out_.put(integer<uint32_t>(v, path)); return;
      case Kind::Int64: out_.put(integer<int64_t>(v, path)); return;
      case Kind::UInt64: out_.put(integer<uint64_t>(v, path)); return;
      case Kind::Float: out_.put(static_cast<float>(real(v, path))); return;
      case Kind::Double: out_.put(real(v, path)); return;
      case Kind::String: {
        if (v && !v.IsNull() && !v.IsScalar()) fail(path, "must be a string");
        const std::string s = v && !v.IsNull() ? v.Scalar() : "";
        if (f.string_bound && s.size() > f.string_bound) {
          fail(path, "is " + std::to_string(s.size()) + " characters; the type allows " + std::to_string(f.string_bound));
        }
        out_.str(s);
        return;
      }
      case Kind::Struct: encode_struct(reg_.get(f.struct_name), v, path); return;
    }
  }

  Registry& reg_;
  Writer& out_;
};

}  // namespace

// --- Registry --------------------------------------------------------------------------------

Registry::Registry(std::vector<std::string> roots) : roots_(std::move(roots)) {}

Registry& Registry::from_environment() {
  static Registry reg([] {
    std::vector<std::string> roots;
    auto each = [](const char* var, const std::function<void(const std::string&)>& f) {
      const char* env = std::getenv(var);
      if (!env) return;
      std::stringstream ss(env);
      for (std::string p; std::getline(ss, p, ':');) {
        if (!p.empty()) f(p);
      }
    };
    each("AFFORD_IDL_PATH", [&](const std::string& p) { roots.push_back(p); });
    // colcon's isolated install: <prefix>/<pkg>/share/<pkg>/msg; "*" stands for the package.
    each("COLCON_PREFIX_PATH", [&](const std::string& p) {
      roots.push_back(p + "/*/share");
      roots.push_back(p + "/share");
    });
    each("AMENT_PREFIX_PATH", [&](const std::string& p) { roots.push_back(p + "/share"); });
    each("CMAKE_PREFIX_PATH", [&](const std::string& p) { roots.push_back(p + "/share"); });
    // Without a sourced workspace: the install tree this program runs from (<prefix>/bin/x,
    // beside the other packages' prefixes in an isolated install).
    char exe[4096];
    const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
      std::string prefix(exe, static_cast<size_t>(n));
      for (int up = 0; up < 2 && prefix.find('/') != std::string::npos; ++up) prefix.resize(prefix.rfind('/'));
      roots.push_back(prefix + "/share");
      if (prefix.find('/') != std::string::npos) roots.push_back(prefix.substr(0, prefix.rfind('/')) + "/*/share");
    }
    return roots;
  }());
  return reg;
}

void Registry::load(const std::string& pkg, const std::string& sub, const std::string& file,
                    const std::string& wanted) {
  std::string package_dir;  // the first <root>/<pkg>/<sub> that exists: named in the error
  size_t searched = 0;
  for (std::string root : roots_) {
    if (const size_t star = root.find('*'); star != std::string::npos) root.replace(star, 1, pkg);
    const std::string dir = root + "/" + pkg + "/" + sub;
    const std::string path = dir + "/" + file + ".idl";
    if (!file_exists(path)) {
      struct stat st {};
      if (package_dir.empty() && ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) package_dir = dir;
      ++searched;
      continue;
    }
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    for (auto& s : Parser(tokenize(strip(text.str())), path).parse()) {
      const std::string name = s.name;
      structs_.emplace(name, std::make_unique<Struct>(std::move(s)));
    }
    if (!structs_.count(wanted)) throw std::runtime_error(path + " does not define " + wanted);
    return;
  }
  const std::string what = "no IDL for " + pkg + "/" + sub + "/" + file;
  if (!package_dir.empty()) throw std::runtime_error(what + ": " + package_dir + " has no " + file + ".idl");
  throw std::runtime_error(what + (searched == 0 ? ": no folders to look in; source install/setup.bash or set AFFORD_IDL_PATH"
                                                 : ": package " + pkg + " not found in " + std::to_string(searched) +
                                                       " folders (AFFORD_IDL_PATH, the colcon/ament/cmake prefixes)"));
}

const Struct& Registry::get(const std::string& type) {
  const auto parts = split_type(type);
  const std::string scoped = parts[0] + "::" + parts[1] + "::" + parts[2];
  auto it = structs_.find(scoped);
  if (it != structs_.end()) return *it->second;
  // A service's Name_Request / Name_Response live in srv/Name.idl.
  std::string file = parts[2];
  if (parts[1] == "srv") {
    for (const char* suffix : {"_Request", "_Response"}) {
      const std::string sfx = suffix;
      if (file.size() > sfx.size() && file.compare(file.size() - sfx.size(), sfx.size(), sfx) == 0) {
        file.resize(file.size() - sfx.size());
      }
    }
  }
  load(parts[0], parts[1], file, scoped);
  return *structs_.at(scoped);
}

std::string to_yaml(Registry& reg, const Struct& type, const std::vector<uint8_t>& cdr, size_t truncate) {
  Reader in(cdr);
  std::ostringstream os;
  YamlPrinter(reg, in, truncate).print_struct(type, 0, os);
  return os.str();
}

std::vector<uint8_t> from_yaml(Registry& reg, const Struct& type, const YAML::Node& value) {
  Writer out;
  YamlEncoder(reg, out).encode_struct(type, value, "");
  return out.take();
}

}  // namespace afford::introspection::idl
