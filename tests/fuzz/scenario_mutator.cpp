// etalon_scenario_mutator --seed S --count N --out DIR [--first K] [--full-every M]
//                         [--primary] SOURCE... [--secondary SOURCE...]
//
// The fuzz corpus: N scenario files mutated from the SOURCE files (examples/*.json,
// tests/scenarios/*.json), written to DIR as NNNNN-<class>-<source stem>.json with one line per
// file in DIR/manifest.tsv (file, class, source, what was changed). File k depends only on
// (S, k), so the first N of a larger corpus are the corpus of N (CI runs a prefix; the whole
// corpus is the same files and more). --first K starts at file K. Two thirds of the files start
// from a --primary source (the examples: valid cases, so mutations reach the runs), one third from
// a --secondary one (tests/scenarios: many are refused already); without --secondary, uniformly.
//
// Before mutating, a relative "program.csv" is made absolute (the file moves to DIR), and for all
// but every M-th file (--full-every, default 25) "duration" is clamped to 3 s and
// "output_interval" to the duration, so most runs are short; the mutation comes after, so extreme
// durations stay. A source that is not valid JSON gets the text classes only.
//
// Mutation classes (one per file; "combined" applies 2-4 of the JSON classes):
//   delete_key       an object member removed, at any depth
//   unknown_key      a member added that the schema does not know (or a misspelling of one)
//   duplicate_key    a member written twice with different values (JSON text; the parser picks one)
//   wrong_type       a value replaced by one of another type (string, bool, null, object, array, number)
//   extreme_number   a number replaced by 1e308, -1e308, 5e-324, 0, -0, 1e20, 2e19, 1e300, 1e150,
//                    1e-100, 1e9, 1e-9, 1e6, -1, huge integers (2^64-1, -2^63)
//   extreme_run_key  the same values for a run key: duration, output_interval, controller.rate_hz,
//                    mu_tolerance, angle_deg, a gain, an inertia entry, program.T
//   scale_number     a number times 10^k (k in [-40, 40]) or negated
//   number_literal   a number written as a literal JSON does not have or that overflows: 1e999,
//                    -1e999, 1e-999, NaN, Infinity, 0x10, +1, .5, 01, 30 digits
//   nan_string       a number replaced by "nan", "inf", "-inf", "NaN", "1e5"
//   huge_string      a string replaced by 100 000 or 1 000 000 bytes
//   control_chars    a string with control characters (NUL, BEL, ESC sequences, CR, newline, U+202E)
//   non_utf8         an invalid UTF-8 sequence inside a string (JSON text)
//   deep_nesting     a value (or the whole file) replaced by 64, 1 000 or 100 000 nested arrays or objects
//   empty_container  an array or object (or the whole file) replaced by [] or {}
//   array_length     an array lengthened by one, shortened by one, or made 100 000 long
//   swap_keys        a top-level member taken from another source file (another program, gains, law)
//   tracking_csv     "program" a tracking stream read from /dev/zero, /dev/urandom, /dev/null, a
//                    directory, a missing file, the scenario file itself
//   top_level        the whole file an empty file, null, [], a number, a string
//   text_truncate    the JSON text cut at a random byte
//   text_bytes       random bytes of the JSON text overwritten
//   hostile_name     the file unchanged, its name holding a newline, quotes, $(...), a backquote, a
//                    space, a non-UTF-8 byte
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// splitmix64: the same stream on every platform (std:: distributions are not specified).
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v.at(below(v.size())); }
};

struct Source {
  fs::path path;
  std::string text;
  bool parsed = false;
  json doc;
  bool primary = true;
};

// A node of a document: its pointer and its value's type.
struct Node {
  json::json_pointer at;
  json::value_t type;
  bool member;   // an object member (deletable by key)
};

void nodes_of(const json& j, const json::json_pointer& at, bool member, std::vector<Node>& out) {
  out.push_back({at, j.type(), member});
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) nodes_of(*it, at / it.key(), true, out);
  else if (j.is_array())
    for (std::size_t k = 0; k < j.size(); ++k) nodes_of(j[k], at / k, false, out);
}

std::vector<Node> nodes(const json& j, const std::function<bool(const Node&)>& keep) {
  std::vector<Node> all, out;
  nodes_of(j, json::json_pointer(), false, all);
  for (const Node& n : all)
    if (keep(n)) out.push_back(n);
  return out;
}

bool is_number(json::value_t t) {
  return t == json::value_t::number_float || t == json::value_t::number_integer ||
         t == json::value_t::number_unsigned;
}

// A raw piece of JSON text put where a placeholder string is (what nlohmann cannot hold).
const std::string kRaw = "\"@@ETALON_FUZZ_RAW@@\"";
std::string with_raw(const json& doc, const std::string& raw) {
  std::string text = doc.dump(2);
  const auto at = text.find(kRaw);
  if (at == std::string::npos) throw std::logic_error("placeholder lost");
  return text.replace(at, kRaw.size(), raw);
}
const std::string kRawValue = kRaw.substr(1, kRaw.size() - 2);

const std::vector<json>& extremes() {
  static const std::vector<json> v = {
      1e308, -1e308, 5e-324, 0, -0.0, 1e20, -1e20, 2e19, 1e300, -1e300, 1e150, 1e-100, 1e9, -1e9,
      1e-9, 1e6, -1, json(std::numeric_limits<std::uint64_t>::max()),
      json(std::numeric_limits<std::int64_t>::min()), json(std::numeric_limits<std::int64_t>::max())};
  return v;
}

struct Mutation {
  std::string text;     // the file's bytes
  std::string detail;   // what changed
};

using JsonClass = std::function<Mutation(json& doc, Rng& rng, const std::vector<Source>& sources)>;

Mutation dumped(const json& doc, const std::string& detail) { return {doc.dump(2), detail}; }

// A node of `doc` chosen by `keep`, or none: the caller falls back to the document itself.
bool choose(const json& doc, Rng& rng, const std::function<bool(const Node&)>& keep, Node& out) {
  const std::vector<Node> v = nodes(doc, keep);
  if (v.empty()) return false;
  out = rng.pick(v);
  return true;
}

std::string where(const Node& n) { return n.at.to_string().empty() ? "/" : n.at.to_string(); }

Mutation delete_key(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return x.member; }, n)) return dumped(json::object(), "no member: {}");
  doc[n.at.parent_pointer()].erase(n.at.back());
  return dumped(doc, "deleted " + where(n));
}

Mutation unknown_key(json& doc, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::string> keys = {"gain", "durations", "Duration", "controler", "rate", "x",
                                                "", "law ", "\u00e9t\u00e9", "type2"};
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return x.type == json::value_t::object; }, n)) return dumped(doc, "no object");
  const std::string k = rng.pick(keys);
  doc[n.at][k] = 1;
  return dumped(doc, "added " + where(n) + " key " + json(k).dump());
}

Mutation duplicate_key(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return x.member; }, n)) return dumped(doc, "no member");
  const std::string key = n.at.back();
  const json alt = is_number(n.type) ? json(1e308) : json("duplicate");
  json& parent = doc[n.at.parent_pointer()];
  const bool first = rng.below(2) == 0;   // the original first, or the alternative first
  const json original = parent[key];
  parent.erase(key);
  // The object rebuilt with the key twice: the placeholder member is rewritten as "key": value.
  parent[kRawValue] = kRawValue;
  std::string raw = json(key).dump() + ": " + (first ? original : alt).dump() + ", " + json(key).dump() + ": " +
                    (first ? alt : original).dump();
  std::string text = doc.dump(2);
  const std::string member = kRaw + ": " + kRaw;
  const auto at = text.find(member);
  if (at == std::string::npos) throw std::logic_error("placeholder member lost");
  text.replace(at, member.size(), raw);
  return {text, "duplicated " + where(n) + (first ? " (original first)" : " (original last)")};
}

Mutation wrong_type(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return !x.at.empty(); }, n)) return dumped(json("a string"), "top: string");
  std::vector<json> others;
  for (const json& v : {json("long"), json(true), json(nullptr), json::object({{"a", 1}}), json::array({1, 2}),
                        json(42), json(0.5), json("")})
    if (v.type() != n.type && !(is_number(v.type()) && is_number(n.type))) others.push_back(v);
  const json v = rng.pick(others);
  doc[n.at] = v;
  return dumped(doc, where(n) + " = " + v.dump());
}

Mutation set_number(json& doc, const Node& n, const json& v) {
  doc[n.at] = v;
  return dumped(doc, where(n) + " = " + v.dump());
}

Mutation extreme_number(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return is_number(x.type); }, n)) return dumped(json(1e308), "top: 1e308");
  return set_number(doc, n, rng.pick(extremes()));
}

Mutation extreme_run_key(json& doc, Rng& rng, const std::vector<Source>&) {
  if (!doc.is_object()) return dumped(json(1e308), "top: 1e308");
  static const std::vector<std::string> keys = {"/duration", "/output_interval", "/controller/rate_hz", "/mu_tolerance",
                                                "/angle_deg", "/gains", "/inertia", "/program/T"};
  const std::string key = rng.pick(keys);
  const json::json_pointer p(key);
  json v = rng.pick(extremes());
  if (key == "/controller/rate_hz") {
    doc["controller"] = {{"rate_hz", v}};
  } else if (key == "/gains" || key == "/inertia") {
    // One number inside, at any depth.
    if (!doc.contains(p) || !doc[p].is_structured()) return set_number(doc, {p, json::value_t::null, true}, v);
    Node n;
    if (!choose(doc[p], rng, [](const Node& x) { return is_number(x.type); }, n)) return dumped(doc, key + " has no number");
    doc[p][n.at] = v;
    return dumped(doc, key + n.at.to_string() + " = " + v.dump());
  } else {
    doc[p] = v;
  }
  return dumped(doc, key + " = " + v.dump());
}

Mutation scale_number(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return is_number(x.type); }, n)) return dumped(json(0), "top: 0");
  const double x = doc[n.at].get<double>();
  if (rng.below(5) == 0) return set_number(doc, n, -x);
  const int k = static_cast<int>(rng.below(81)) - 40;
  return set_number(doc, n, x * std::pow(10.0, k));
}

Mutation number_literal(json& doc, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::string> literals = {"1e999", "-1e999", "1e-999", "NaN", "Infinity", "-Infinity",
                                                    "0x10", "+1", ".5", "01", "1.", "123456789012345678901234567890"};
  Node n;
  const std::string lit = rng.pick(literals);
  if (!choose(doc, rng, [](const Node& x) { return is_number(x.type); }, n)) return {lit, "top: " + lit};
  doc[n.at] = kRawValue;
  return {with_raw(doc, lit), where(n) + " = " + lit};
}

Mutation nan_string(json& doc, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::string> strings = {"nan", "inf", "-inf", "NaN", "1e5"};
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return is_number(x.type); }, n)) return dumped(json("nan"), "top: nan");
  const std::string s = rng.pick(strings);
  doc[n.at] = s;
  return dumped(doc, where(n) + " = \"" + s + "\"");
}

Mutation huge_string(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  const std::size_t size = rng.below(4) == 0 ? 1000000 : 100000;
  std::string s;
  for (std::size_t k = 0; s.size() < size; ++k) s += "etalon-" + std::to_string(k) + " ";
  s.resize(size);
  if (!choose(doc, rng, [](const Node& x) { return x.type == json::value_t::string; }, n)) {
    doc["description"] = s;
    return dumped(doc, "/description = " + std::to_string(size) + " bytes");
  }
  doc[n.at] = s;
  return dumped(doc, where(n) + " = " + std::to_string(size) + " bytes");
}

Mutation control_chars(json& doc, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::string> pieces = {
      std::string("a\0b", 3), "bell\a", "\x1b[2J\x1b[31mred", "cr\roverwrite", "line\nbreak", "tab\there",
      "\x7f" "del", "\xe2\x80\xae" "reversed", "\x1b]0;title\x07", "\x08\x08\x08" "back"};
  Node n;
  const std::string s = rng.pick(pieces) + rng.pick(pieces);
  if (!choose(doc, rng, [](const Node& x) { return x.type == json::value_t::string; }, n)) {
    doc["description"] = s;
    return dumped(doc, "/description with control characters");
  }
  const std::string old = doc[n.at].get<std::string>();
  doc[n.at] = rng.below(2) ? s : old + s;
  return dumped(doc, where(n) + " with control characters");
}

Mutation non_utf8(json& doc, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::string> bytes = {"\xff", "\xc0\x80", "\xed\xa0\x80", "\xf5\x80\x80\x80", "\xe2\x82"};
  Node n;
  const std::string b = rng.pick(bytes);
  if (!choose(doc, rng, [](const Node& x) { return x.type == json::value_t::string; }, n)) {
    doc["description"] = kRawValue;
    return {with_raw(doc, "\"x" + b + "y\""), "/description with an invalid UTF-8 sequence"};
  }
  const std::string old = doc[n.at].get<std::string>();
  doc[n.at] = kRawValue;
  return {with_raw(doc, json(old).dump().insert(1 + old.size() / 2, b)), where(n) + " with an invalid UTF-8 sequence"};
}

Mutation deep_nesting(json& doc, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::size_t> depths = {64, 1000, 100000};
  const std::size_t depth = rng.pick(depths);
  const bool arrays = rng.below(3) != 0;
  std::string raw;
  for (std::size_t k = 0; k < depth; ++k) raw += arrays ? "[" : "{\"a\":";
  raw += "1";
  for (std::size_t k = 0; k < depth; ++k) raw += arrays ? "]" : "}";
  const std::string what = std::to_string(depth) + (arrays ? " nested arrays" : " nested objects");
  Node n;
  if (rng.below(4) == 0 || !choose(doc, rng, [](const Node& x) { return !x.at.empty(); }, n)) return {raw, "top: " + what};
  doc[n.at] = kRawValue;
  return {with_raw(doc, raw), where(n) + " = " + what};
}

Mutation empty_container(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  const bool top = rng.below(6) == 0;
  if (top || !choose(doc, rng, [](const Node& x) { return x.type == json::value_t::array || x.type == json::value_t::object; }, n) ||
      n.at.empty()) {
    const json e = rng.below(2) ? json::object() : json::array();
    return dumped(e, "top: " + e.dump());
  }
  const json e = rng.below(2) ? json::object() : json::array();
  doc[n.at] = e;
  return dumped(doc, where(n) + " = " + e.dump());
}

Mutation array_length(json& doc, Rng& rng, const std::vector<Source>&) {
  Node n;
  if (!choose(doc, rng, [](const Node& x) { return x.type == json::value_t::array; }, n)) return dumped(json::array({1}), "top: [1]");
  json& a = doc[n.at];
  const std::size_t how = rng.below(5);
  if (how < 2 && !a.empty()) {
    a.erase(a.size() - 1);
    return dumped(doc, where(n) + " shortened to " + std::to_string(a.size()));
  }
  if (how < 4) {
    a.push_back(a.empty() ? json(1) : a.back());
    return dumped(doc, where(n) + " lengthened to " + std::to_string(a.size()));
  }
  const json fill = a.empty() ? json(1) : a.back();
  for (std::size_t k = a.size(); k < 100000; ++k) a.push_back(fill);
  return dumped(doc, where(n) + " made 100000 long");
}

Mutation swap_keys(json& doc, Rng& rng, const std::vector<Source>& sources) {
  std::vector<const json*> others;
  for (const Source& s : sources)
    if (s.parsed && s.doc.is_object() && !s.doc.empty() && s.doc != doc) others.push_back(&s.doc);
  if (others.empty() || !doc.is_object()) return dumped(doc, "no other file");
  const json& other = *rng.pick(others);
  std::vector<std::string> keys;
  for (auto it = other.begin(); it != other.end(); ++it) keys.push_back(it.key());
  const std::string key = rng.pick(keys);
  doc[key] = other[key];
  return dumped(doc, "/" + key + " from another file");
}

Mutation tracking_csv(json& doc, Rng& rng, const std::vector<Source>& sources) {
  std::vector<std::string> paths = {"/dev/zero", "/dev/urandom", "/dev/null", "/", "/nonexistent/stream.csv", "."};
  for (const Source& s : sources) paths.push_back(fs::absolute(s.path).string());   // a JSON file as the stream
  const std::string csv = rng.pick(paths);
  if (!doc.is_object()) doc = json::object();
  if (doc.contains("program") && doc["program"].is_object() && doc["program"].value("type", "") == "tracking")
    doc["program"]["csv"] = csv;
  else
    doc["program"] = {{"type", "tracking"}, {"csv", csv}};
  return dumped(doc, "/program/csv = " + csv);
}

Mutation top_level(json&, Rng& rng, const std::vector<Source>&) {
  static const std::vector<std::string> texts = {"", "null", "[]", "1e308", "\"scenario\"", "{}", " \n", "true"};
  const std::string t = rng.pick(texts);
  return {t, "top: " + json(t).dump()};
}

// Text classes: on the JSON text (any source, parsed or not).
Mutation text_truncate(const std::string& text, Rng& rng) {
  const std::size_t at = rng.below(text.size() + 1);
  return {text.substr(0, at), "cut at byte " + std::to_string(at) + " of " + std::to_string(text.size())};
}

Mutation text_bytes(const std::string& text, Rng& rng) {
  std::string t = text;
  const std::size_t n = 1 + rng.below(4);
  std::string what = "bytes";
  for (std::size_t k = 0; k < n && !t.empty(); ++k) {
    const std::size_t at = rng.below(t.size());
    t[at] = static_cast<char>(rng.below(256));
    what += " " + std::to_string(at);
  }
  return {t, what + " overwritten"};
}

const std::vector<std::pair<std::string, JsonClass>>& json_classes() {
  static const std::vector<std::pair<std::string, JsonClass>> v = {
      {"delete_key", delete_key},         {"unknown_key", unknown_key},       {"duplicate_key", duplicate_key},
      {"wrong_type", wrong_type},         {"extreme_number", extreme_number}, {"extreme_run_key", extreme_run_key},
      {"scale_number", scale_number},     {"number_literal", number_literal}, {"nan_string", nan_string},
      {"huge_string", huge_string},       {"control_chars", control_chars},   {"non_utf8", non_utf8},
      {"deep_nesting", deep_nesting},     {"empty_container", empty_container}, {"array_length", array_length},
      {"swap_keys", swap_keys},           {"tracking_csv", tracking_csv},     {"top_level", top_level}};
  return v;
}

// The JSON classes whose result "combined" can mutate again (their output is still a document).
bool composable(const std::string& c) {
  return c != "duplicate_key" && c != "number_literal" && c != "non_utf8" && c != "deep_nesting" && c != "top_level";
}

const std::vector<std::string> kHostileNames = {"new\nline", "quote'd\"name", "$(touch INJECTED)", "back`id`tick",
                                                "sp ace", "bad\xff" "byte", "system \"touch INJECTED\"", "back\\slash"};

// Prepares a source's document: an absolute tracking stream, and (unless `full`) a short run.
json prepared(const Source& s, bool full) {
  json doc = s.doc;
  if (!doc.is_object()) return doc;
  if (doc.contains("program") && doc["program"].is_object() && doc["program"].contains("csv") &&
      doc["program"]["csv"].is_string()) {
    fs::path csv = doc["program"]["csv"].get<std::string>();
    if (csv.is_relative()) doc["program"]["csv"] = (fs::absolute(s.path).parent_path() / csv).string();
  }
  if (!full && doc.contains("duration") && doc["duration"].is_number() && doc["duration"].get<double>() > 3) {
    doc["duration"] = 3;
    if (doc.contains("output_interval") && doc["output_interval"].is_number() && doc["output_interval"].get<double>() > 3)
      doc["output_interval"] = 1;
  }
  return doc;
}

std::string stem_of(const fs::path& p) {
  std::string s;
  for (char c : p.stem().string()) s += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  return s;
}

// Tabs, newlines and bytes >= 0x7f of a manifest field written as \t, \n, \xNN.
std::string field(const std::string& s) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u == '\t') out += "\\t";
    else if (u == '\n') out += "\\n";
    else if (u < 0x20 || u >= 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02X", u);
      out += b;
    } else out += c;
  }
  return out.size() > 300 ? out.substr(0, 300) + "..." : out;
}

int usage(const std::string& why) {
  std::cerr << "etalon_scenario_mutator: " << why
            << "\nusage: etalon_scenario_mutator --seed S --count N --out DIR [--first K] [--full-every M] "
               "[--primary] SOURCE... [--secondary SOURCE...]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 0;
  std::size_t count = 0, first = 0, full_every = 25;
  bool primary = true;
  bool have_seed = false, have_count = false;
  fs::path out;
  std::vector<Source> sources;
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      auto value = [&]() -> std::string {
        if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++k];
      };
      if (a == "--seed") seed = std::stoull(value()), have_seed = true;
      else if (a == "--count") count = std::stoull(value()), have_count = true;
      else if (a == "--first") first = std::stoull(value());
      else if (a == "--full-every") full_every = std::stoull(value());
      else if (a == "--out") out = value();
      else if (a == "--primary") primary = true;
      else if (a == "--secondary") primary = false;
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
      else sources.push_back({a, "", false, {}, primary});
    }
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  if (!have_seed || !have_count || out.empty() || sources.empty()) return usage("--seed, --count, --out and a SOURCE are required");
  for (Source& s : sources) {
    std::ifstream in(s.path, std::ios::binary);
    if (!in) return usage("cannot read '" + s.path.string() + "'");
    std::ostringstream text;
    text << in.rdbuf();
    s.text = text.str();
    try {
      s.doc = json::parse(s.text);
      s.parsed = true;
    } catch (const json::exception&) {
    }
  }
  fs::create_directories(out);
  std::ofstream manifest(out / "manifest.tsv", first ? std::ios::app : std::ios::trunc);
  if (!first) manifest << "file\tclass\tsource\tdetail\n";
  const auto& classes = json_classes();
  // Classes drawn per file: the JSON classes, "combined", the two text classes, hostile_name.
  const std::size_t n_classes = classes.size() + 4;
  for (std::size_t k = first; k < first + count; ++k) {
    Rng rng{seed * 0x100000001b3ULL ^ (k + 1) * 0x9e3779b97f4a7c15ULL};
    rng.next();
    std::vector<const Source*> group[2];
    for (const Source& s : sources) group[s.primary ? 0 : 1].push_back(&s);
    const bool from_primary = group[1].empty() || (!group[0].empty() && rng.below(3) != 0);
    const Source& src = *rng.pick(group[from_primary ? 0 : 1]);
    const bool full = full_every > 0 && k % full_every == full_every - 1;
    std::size_t c = rng.below(n_classes);
    if (!src.parsed && c < classes.size() + 1) c = classes.size() + 1 + rng.below(2);   // text classes only
    std::string name;
    Mutation m;
    const std::string base_text = src.parsed ? prepared(src, full).dump(2) : src.text;
    std::string hostile;
    if (c < classes.size()) {
      json doc = prepared(src, full);
      name = classes[c].first;
      try {
        m = classes[c].second(doc, rng, sources);
      } catch (const json::exception& e) {   // the class does not apply to this document's shape
        m = {prepared(src, full).dump(2), std::string("not applicable, unchanged (") + e.what() + ")"};
      }
    } else if (c == classes.size()) {
      name = "combined";
      json doc = prepared(src, full);
      const std::size_t steps = 2 + rng.below(3);
      for (std::size_t j = 0; j < steps; ++j) {
        const auto& [cn, cf] = classes[rng.below(classes.size())];
        const bool last = j + 1 == steps;
        if (!last && !composable(cn)) continue;
        Mutation step;
        try {
          step = cf(doc, rng, sources);
        } catch (const json::exception&) {
          continue;
        }
        m.detail += (m.detail.empty() ? "" : "; ") + cn + ": " + step.detail;
        m.text = step.text;
        if (!last) {
          try {
            doc = json::parse(step.text);
          } catch (const json::exception&) {
            break;
          }
        }
      }
      if (m.text.empty()) m = {doc.dump(2), m.detail};
    } else if (c == classes.size() + 1) {
      name = "text_truncate";
      m = text_truncate(base_text, rng);
    } else if (c == classes.size() + 2) {
      name = "text_bytes";
      m = text_bytes(base_text, rng);
    } else {
      name = "hostile_name";
      hostile = "-" + rng.pick(kHostileNames);
      m = {base_text, "the file name holds " + json(hostile.substr(1)).dump(-1, ' ', true, json::error_handler_t::replace)};
    }
    char index[24];
    std::snprintf(index, sizeof index, "%05zu", k);
    const std::string file = std::string(index) + "-" + name + "-" + stem_of(src.path) + hostile + ".json";
    std::ofstream f(out / file, std::ios::binary);
    f << m.text;
    if (!f) {
      std::cerr << "etalon_scenario_mutator: cannot write " << field((out / file).string()) << "\n";
      return 1;
    }
    manifest << field(file) << '\t' << name << '\t' << field(src.path.filename().string()) << '\t'
             << field(m.detail) << (full ? " (full duration)" : "") << '\n';
  }
  std::cout << "etalon_scenario_mutator: " << count << " files from " << sources.size() << " sources, seed " << seed
            << ", " << n_classes << " classes, in " << out.string() << "\n";
  return manifest ? 0 : 1;
}
