// Private: one reader per format, all over an in-memory file image.
#pragma once
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "cadseg/error.h"
#include "cadseg/io.h"

namespace cadseg::io {

ReadResult readStl(std::string_view data, const std::string& name, const ReadOptions& opt);
ReadResult readObj(std::string_view data, const std::string& name, const ReadOptions& opt);
ReadResult readPly(std::string_view data, const std::string& name, const ReadOptions& opt);
ReadResult readOff(std::string_view data, const std::string& name, const ReadOptions& opt);

// Line-oriented tokenizer over text that tracks line numbers (CRLF safe).
class TextCursor {
 public:
  explicit TextCursor(std::string_view s) : s_(s) {}
  // Next whitespace-separated token ("" at end of input). Newlines bump line().
  std::string_view next() {
    skipSpace();
    const size_t b = pos_;
    while (pos_ < s_.size() && !isSpace(s_[pos_])) ++pos_;
    return s_.substr(b, pos_ - b);
  }
  std::string_view peek() {
    const size_t p = pos_, l = line_;
    std::string_view t = next();
    pos_ = p;
    line_ = l;
    return t;
  }
  // Rest of the current line (without the newline), advancing past it.
  std::string_view restOfLine() {
    const size_t b = pos_;
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
    std::string_view r = s_.substr(b, pos_ - b);
    if (pos_ < s_.size()) { ++pos_; ++line_; }
    if (!r.empty() && r.back() == '\r') r.remove_suffix(1);
    return r;
  }
  bool atEnd() {
    skipSpace();
    return pos_ >= s_.size();
  }
  size_t line() const { return line_; }
  size_t offset() const { return pos_; }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skipSpace() {
    while (pos_ < s_.size() && isSpace(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view s_;
  size_t pos_ = 0;
  size_t line_ = 1;
};

inline bool parseDouble(std::string_view t, double& v) {
  if (t.empty()) return false;
  if (t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

template <class I>
inline bool parseInt(std::string_view t, I& v) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline void checkTriangleLimit(uint64_t n, const std::string& name, const ReadOptions& opt) {
  if (n > opt.max_triangles)
    throw Error(name + ": " + std::to_string(n) + " triangles exceed the limit of " +
                std::to_string(opt.max_triangles) + "; raise --max-triangles if this file is genuine");
}

inline void checkFinite(const Vec3& p, const std::string& where) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw Error(where + ": non-finite vertex coordinate (NaN or Inf); repair or re-export the mesh");
}

// Fan-triangulates a polygon of n >= 3 vertex ids into out (keeping order).
void appendFan(const uint32_t* ids, size_t n, uint32_t source, ReadResult& out);

}  // namespace cadseg::io
