// Reading LAMMPS text dumps line by line, shared by the project's tools (mps_dump_compare,
// mps_coating): plain C++17, no LAMMPS dependency.
#ifndef MPS_TOOLS_DUMP_TEXT_H
#define MPS_TOOLS_DUMP_TEXT_H

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mps_dump {

// Usage and input problems: reported by main() and turned into exit status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline std::vector<std::string_view> split(std::string_view s, char sep = 0)
{
  std::vector<std::string_view> out;
  auto is_sep = [sep](char c) { return sep ? c == sep : c == ' ' || c == '\t'; };
  size_t i = 0;
  while (i < s.size()) {
    if (!sep)
      while (i < s.size() && is_sep(s[i])) ++i;
    if (i == s.size()) break;
    size_t j = i;
    while (j < s.size() && !is_sep(s[j])) ++j;
    out.push_back(s.substr(i, j - i));
    i = j + (sep ? 1 : 0);
  }
  return out;
}

inline bool starts_with(std::string_view s, std::string_view prefix)
{
  return s.substr(0, prefix.size()) == prefix;
}

// The field must be the whole token. Overflow gives inf, which the comparison rejects; the
// buffer is reused because dumps have millions of fields.
inline bool to_double(std::string_view field, double &value)
{
  static std::string text;
  text.assign(field);
  char *end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

inline bool to_int(std::string_view field, long long &value)
{
  static std::string text;
  text.assign(field);
  char *end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end == text.c_str() + text.size() && errno != ERANGE;
}

class LineReader {
 public:
  explicit LineReader(const std::string &path) : path_(path), in_(path)
  {
    if (!in_) throw InputError(path + ": cannot open");
  }

  bool next(std::string &line)
  {
    if (!std::getline(in_, line)) return false;
    ++lineno_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  // Frames cannot end early: end of file here means a truncated dump.
  std::string require(const char *what)
  {
    std::string line;
    if (!next(line)) fail(std::string("unexpected end of file, expected ") + what);
    return line;
  }

  [[noreturn]] void fail(const std::string &message) const
  {
    throw InputError(path_ + ":" + std::to_string(lineno_) + ": " + message);
  }

 private:
  std::string path_;
  std::ifstream in_;
  int lineno_ = 0;
};

} // namespace mps_dump

#endif
