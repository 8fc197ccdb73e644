#include "report/page_text.hpp"

#include <cstdio>

namespace etalon::report {

std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(const char* format, double x) {
  char b[64];
  std::snprintf(b, sizeof b, format, x);
  return b;
}

std::string printable(const std::string& s, bool keep_lines) {
  std::string out;
  auto escaped = [&](unsigned char u) {
    if (u == '\n') return std::string("\\n");
    if (u == '\t') return std::string("\\t");
    if (u == '\r') return std::string("\\r");
    char b[8];
    std::snprintf(b, sizeof b, "\\x%02X", u);
    return std::string(b);
  };
  for (std::size_t k = 0; k < s.size();) {
    const auto u = static_cast<unsigned char>(s[k]);
    if (u < 0x80) {
      const bool control = u < 0x20 || u == 0x7f;
      out += control && !(keep_lines && (u == '\n' || u == '\t')) ? escaped(u) : std::string(1, s[k]);
      ++k;
      continue;
    }
    // A UTF-8 sequence: its length from the lead byte, continuation bytes 10xxxxxx, no overlong
    // form, no surrogate, at most U+10FFFF.
    const std::size_t n = u >= 0xc2 && u <= 0xdf ? 2 : u >= 0xe0 && u <= 0xef ? 3 : u >= 0xf0 && u <= 0xf4 ? 4 : 0;
    bool ok = n > 0 && k + n <= s.size();
    for (std::size_t j = 1; ok && j < n; ++j) ok = (static_cast<unsigned char>(s[k + j]) & 0xc0) == 0x80;
    if (ok && n >= 3) {
      const auto u1 = static_cast<unsigned char>(s[k + 1]);
      ok = !(u == 0xe0 && u1 < 0xa0) && !(u == 0xed && u1 >= 0xa0) && !(u == 0xf0 && u1 < 0x90) &&
           !(u == 0xf4 && u1 >= 0x90);
    }
    if (ok) {
      out.append(s, k, n);
      k += n;
    } else {
      out += escaped(u);
      ++k;
    }
  }
  return out;
}

std::string safe_id(const std::string& prefix, const std::string& name) {
  std::string out = prefix;
  std::size_t kept = 0;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    const bool safe = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || c == '-' || c == '_';
    if (kept == 48) break;
    if (!safe && !out.empty() && out.back() == '_') continue;
    out += safe ? c : '_';
    ++kept;
  }
  return out;
}

std::string url(const std::string& s, bool path) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    const bool unreserved = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') ||
                            c == '-' || c == '.' || c == '_' || c == '~' || (path && c == '/');
    if (unreserved) {
      out += c;
    } else {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", u);
      out += b;
    }
  }
  return out;
}

}  // namespace etalon::report
