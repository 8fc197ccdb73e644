#include "etalon/runtime/scenario/echoed_text.hpp"

#include <cstdint>
#include <cstdio>

namespace etalon {

namespace {

// The length of the well-formed UTF-8 sequence at s[i] (1-4), its code point in *cp; 0 if the
// bytes there are not well-formed UTF-8 (overlong forms, surrogates and > U+10FFFF are not).
std::size_t utf8_sequence(std::string_view s, std::size_t i, std::uint32_t* cp) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  std::size_t n = 0;
  std::uint32_t lo = 0;
  if (c < 0x80) return *cp = c, 1;
  if (c >= 0xC2 && c <= 0xDF) n = 2, *cp = c & 0x1F, lo = 0x80;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, *cp = c & 0x0F, lo = 0x800;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, *cp = c & 0x07, lo = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
    *cp = (*cp << 6) | (b(k) & 0x3F);
  }
  if (*cp < lo || *cp > 0x10FFFF || (*cp >= 0xD800 && *cp <= 0xDFFF)) return 0;
  return n;
}

bool invisible_control(std::uint32_t cp) {
  return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x200E || cp == 0x200F ||
         (cp >= 0x2028 && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

std::string hex(const char* format, unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

// Appends the escaped form of text[i...] to out, one character at a time, until out holds
// `limit` characters (counted in `chars`); returns the index reached.
std::size_t escape_into(std::string_view text, std::size_t limit, std::string& out, std::size_t& chars) {
  std::size_t i = 0;
  while (i < text.size() && chars < limit) {
    std::uint32_t cp = 0;
    const std::size_t n = utf8_sequence(text, i, &cp);
    std::string piece;
    if (n == 0) piece = hex("\\x%02X", static_cast<unsigned char>(text[i]));
    else if (cp == '\n') piece = "\\n";
    else if (cp == '\t') piece = "\\t";
    else if (cp == '\r') piece = "\\r";
    else if (cp == '\\') piece = "\\\\";
    else if (invisible_control(cp)) piece = cp < 0x80 ? hex("\\x%02X", cp) : hex("\\u%04X", cp);
    else piece.assign(text.substr(i, n));
    out += piece;
    chars += piece.size() == n ? 1 : piece.size();   // an escape counts its characters
    i += n == 0 ? 1 : n;
  }
  return i;
}

class Echo {
 public:
  explicit Echo(std::size_t max_chars) : limit_(max_chars) {}

  void value(const nlohmann::json& v, int depth) {
    if (full()) return;
    if (v.is_string()) return string(v.get_ref<const std::string&>());
    if (v.is_array() || v.is_object()) {
      const bool array = v.is_array();
      if (depth >= kEchoDepth && !v.empty()) return put(array ? "[...]" : "{...}");
      put(array ? "[" : "{");
      bool first = true;
      for (auto it = v.begin(); it != v.end() && !full(); ++it) {
        if (!first) put(", ");
        first = false;
        if (!array) string(it.key()), put(": ");
        value(*it, depth + 1);
      }
      return put(array ? "]" : "}");
    }
    put(v.dump());   // a number, boolean or null: no recursion, ASCII
  }

  std::string result() && {
    if (cut_) out_ += "...";
    return std::move(out_);
  }

 private:
  bool full() const { return cut_; }
  void put(const std::string& s) {
    if (cut_) return;
    if (chars_ + s.size() > limit_) {
      out_.append(s, 0, limit_ - chars_);
      cut_ = true;
      return;
    }
    out_ += s, chars_ += s.size();
  }
  void string(const std::string& s) {
    put("\"");
    if (cut_) return;
    const std::size_t used = escape_into(s, limit_, out_, chars_);
    if (used < s.size()) cut_ = true;
    put("\"");
  }

  std::size_t limit_;
  std::size_t chars_ = 0;
  bool cut_ = false;
  std::string out_;
};

}  // namespace

std::string terminal_text(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  const std::size_t used = escape_into(text, max_chars, out, chars);
  if (used < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string echo_json(const nlohmann::json& value, std::size_t max_chars) {
  Echo e(max_chars);
  e.value(value, 0);
  return std::move(e).result();
}

}  // namespace etalon
