// Small exact-format text checks for option and file values ("1600x900", "grid:10x20", "0.5%"),
// written out rather than with std::regex: the same rules, and std::regex costs 10-20 s of
// compile time in every file that uses it (docs/decisions.md, "Build time").
#pragma once
#include <string_view>

namespace ro {

// 1 to max_digits decimal digits and nothing else; their value in `out`.
inline bool parse_digits(std::string_view s, std::size_t max_digits, long long& out) {
  if (s.empty() || s.size() > max_digits) return false;
  long long v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  out = v;
  return true;
}

// "AxB" with A and B of 1 to max_digits digits each.
inline bool parse_digits_pair(std::string_view s, char separator, std::size_t max_digits, long long& a, long long& b) {
  const std::size_t at = s.find(separator);
  return at != std::string_view::npos && parse_digits(s.substr(0, at), max_digits, a) &&
         parse_digits(s.substr(at + 1), max_digits, b);
}

// Every character is one of `allowed` or an ASCII letter or digit; not empty.
inline bool letters_digits_or(std::string_view s, std::string_view allowed) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || allowed.find(c) != std::string_view::npos))
      return false;
  return true;
}

}  // namespace ro
