#include "etalon/runtime/scenario/json_document.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/scenario/input_files.hpp"

#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace etalon {

namespace {

using json = nlohmann::json;

// A pointer into the text that publishes how far nlohmann's lexer has read: the lexer reads one
// byte at a time and never ahead of a key's closing quote or a bracket, so at each SAX event
// `*reached` is just past the token that raised it.
struct TrackedIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* at = nullptr;
  const char** reached = nullptr;

  reference operator*() const { return *at; }
  TrackedIterator& operator++() {
    ++at;
    *reached = at;
    return *this;
  }
  TrackedIterator operator++(int) {
    TrackedIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackedIterator& o) const { return at == o.at; }
  bool operator!=(const TrackedIterator& o) const { return at != o.at; }
};

// "line L, column C" of byte `offset` (1-based; the column in bytes).
std::string position(std::string_view text, std::size_t offset) {
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line, line_start = i + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}

// Builds the document like nlohmann's own DOM parser, with every object's keys and their places.
class DocumentBuilder {
 public:
  DocumentBuilder(std::string_view text, const char* const* reached, int max_depth)
      : text_(text), reached_(reached), max_depth_(max_depth) {}

  json take() && { return std::move(root_); }

  bool null() { return value(nullptr); }
  bool boolean(bool b) { return value(b); }
  bool number_integer(json::number_integer_t v) { return value(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return value(v); }
  bool string(json::string_t& s) { return value(std::move(s)); }
  bool binary(json::binary_t& b) { return value(json::binary_t(std::move(b))); }

  bool start_object(std::size_t) { return open(json::value_t::object); }
  bool start_array(std::size_t) { return open(json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    const std::size_t at = key_start();
    const auto [seen, fresh] = f.keys.emplace(k, at);
    if (!fresh)
      throw std::invalid_argument("duplicate key \"" + terminal_text(path_with(k)) + "\" at " + position(text_, at) +
                                  " (first at " + position(text_, seen->second) + ")");
    f.key = k;
    slot_ = &(*f.value)[k];
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const json::exception& e) {
    throw std::invalid_argument("is not valid JSON: " + terminal_text(e.what(), 400));
  }

 private:
  struct Frame {
    json* value;
    bool array;
    std::size_t index = 0;   // an array's elements so far
    std::string key;         // an object's current key
    std::map<std::string, std::size_t> keys;   // each key, the offset of its opening quote
  };

  std::size_t offset() const { return static_cast<std::size_t>(*reached_ - text_.data()); }

  // The offset of the opening quote of the key whose closing quote was just read: the nearest
  // quote before it that no odd run of backslashes escapes.
  std::size_t key_start() const {
    const std::size_t close = offset() - 1;
    for (std::size_t i = close; i-- > 0;) {
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return 0;
  }

  // The full key of `k` in the current object: "gyro.noise_rad_s", "laws[1].gains.p0".
  std::string path_with(const std::string& k) const {
    std::string p;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else p += (p.empty() ? "" : ".") + f.key;
    }
    return p + (p.empty() ? "" : ".") + k;
  }

  // Where the next value goes: the root, an array's next element, or the key just read.
  json* place(json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (!f.array) {
      *slot_ = std::move(v);
      return slot_;
    }
    auto& elements = f.value->get_ref<json::array_t&>();
    elements.push_back(std::move(v));
    return &elements.back();
  }

  // An element of an array is counted once complete (the index of an open one is the count).
  void completed() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  template <class V>
  bool value(V&& v) {
    place(json(std::forward<V>(v)));
    completed();
    return true;
  }

  bool open(json::value_t kind) {
    if (static_cast<int>(frames_.size()) >= max_depth_)
      throw std::invalid_argument("nests arrays and objects deeper than " + std::to_string(max_depth_) + " levels (at " +
                                  position(text_, offset() - 1) + ")");
    json* v = place(json(kind));
    frames_.push_back(Frame{v, kind == json::value_t::array, 0, {}, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    completed();
    return true;
  }

  std::string_view text_;
  const char* const* reached_;
  int max_depth_;
  json root_;
  std::vector<Frame> frames_;
  json* slot_ = nullptr;   // the current object's value for the key just read
};

}  // namespace

json parse_json_document(std::string_view text, int max_depth) {
  const char* reached = text.data();
  DocumentBuilder builder(text, &reached, max_depth);
  const TrackedIterator first{text.data(), &reached}, last{text.data() + text.size(), &reached};
  json::sax_parse(first, last, &builder);
  return std::move(builder).take();
}

json read_json_document(const std::string& path, std::uintmax_t max_bytes) {
  const std::string name = "'" + terminal_text(path, kEchoPathChars) + "': ";
  if (const std::string p = input_file_problem(path, max_bytes); !p.empty()) throw std::invalid_argument(name + p);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(name + "cannot be read");
  const std::string s{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::invalid_argument(name + "cannot be read");
  try {
    return parse_json_document(s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + e.what());
  }
}

}  // namespace etalon
