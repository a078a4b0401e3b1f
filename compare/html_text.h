// Text in the project's HTML pages (compare's report, the study): everything that comes from
// input goes through escape() in text and href() in links.
#pragma once
#include <string>
#include <string_view>

namespace ro {

inline std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

// A relative file path as a URL: bytes other than unreserved ones and '/' are percent-encoded,
// so a '#', '?', '%' or space in a case name still names the file when the page is opened from disk.
inline std::string href(std::string_view path) {
  static constexpr char HEX[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.' || c == '~' || c == '/';
    if (plain) out += char(c);
    else out += {'%', HEX[c >> 4], HEX[c & 15]};
  }
  return out;
}

}  // namespace ro
