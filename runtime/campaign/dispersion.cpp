#include "etalon/runtime/campaign/dispersion.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace etalon {

// Defined by the list the build makes of runtime/campaign/dispersions/ (runtime/CMakeLists.txt): it
// references every dispersion file's anchor, so linking the registry links every registration.
void link_registered_dispersions();

namespace {

struct Registered {
  std::unique_ptr<Dispersion> dispersion;
  std::string file;
};

std::vector<Registered>& registry() {
  static std::vector<Registered> entries;
  return entries;
}

std::vector<const Dispersion*> checked_registry() {
  link_registered_dispersions();
  std::vector<const Dispersion*> out;
  std::map<std::string, std::string> seen;  // key -> file
  for (const Registered& r : registry()) {
    const std::string& key = r.dispersion->key();
    const std::filesystem::path file(r.file);
    if (file.parent_path().filename() == "dispersions" && file.stem().string() != key)
      throw std::logic_error("dispersion " + key + " is defined in " + r.file + " (name the file " + key + ".cpp)");
    if (const auto it = seen.find(key); it != seen.end())
      throw std::logic_error("two dispersions with key " + key + ": " + it->second + " and " + r.file);
    seen[key] = r.file;
    out.push_back(r.dispersion.get());
  }
  std::sort(out.begin(), out.end(), [](const Dispersion* a, const Dispersion* b) {
    return a->rank() != b->rank() ? a->rank() < b->rank() : a->key() < b->key();
  });
  return out;
}

std::vector<const Dispersion*> sorted_by(int (Dispersion::*rank)() const) {
  std::vector<const Dispersion*> out = registered_dispersions();
  std::stable_sort(out.begin(), out.end(), [rank](const Dispersion* a, const Dispersion* b) { return (a->*rank)() < (b->*rank)(); });
  return out;
}

}  // namespace

const std::vector<const Dispersion*>& registered_dispersions() {
  static const std::vector<const Dispersion*> sorted = checked_registry();
  return sorted;
}

const Dispersion* find_dispersion(const std::string& key) {
  for (const Dispersion* d : registered_dispersions())
    if (d->key() == key) return d;
  return nullptr;
}

std::vector<std::string> dispersion_keys() {
  std::vector<std::string> out;
  for (const Dispersion* d : registered_dispersions()) out.push_back(d->key());
  return out;
}

std::string dispersion_names() {
  std::string out;
  for (const std::string& k : dispersion_keys()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string dispersion_source_file(const Dispersion& d) {
  for (const Registered& r : registry())
    if (r.dispersion.get() == &d) return r.file;
  return {};
}

bool register_dispersion(std::unique_ptr<Dispersion> d, const char* key, int rank, const char* source_file) {
  d->key_ = key;
  d->rank_ = rank;
  registry().push_back({std::move(d), source_file});
  return true;
}

std::vector<const Dispersion*> dispersions_by_column() {
  static const std::vector<const Dispersion*> sorted = sorted_by(&Dispersion::column_rank);
  return sorted;
}

std::vector<const Dispersion*> dispersions_by_apply() {
  static const std::vector<const Dispersion*> sorted = sorted_by(&Dispersion::apply_rank);
  return sorted;
}

std::vector<std::string> dry_run_columns(const Dispersions& d) {
  std::vector<std::string> out;
  for (const Dispersion* x : dispersions_by_column())
    for (std::string& c : x->columns(d)) out.push_back(std::move(c));
  return out;
}

std::vector<std::string> dry_run_cells(const Dispersions& d, const RunDraw& draw, const RunSpec* built) {
  std::vector<std::string> out;
  for (const Dispersion* x : dispersions_by_column()) x->cells(d, draw, built, out);
  return out;
}

const std::vector<double>& drawn_values(const RunDraw& draw, const std::string& key) {
  static const std::vector<double> none;
  const auto it = draw.more.find(key);
  return it == draw.more.end() ? none : it->second;
}

Interval read_interval(const FileError& err, const std::string& key, const nlohmann::json& v, double lo, double hi,
                       const char* unit) {
  const auto a = err.numbers<2>(key, v);
  for (double x : a)
    if (!(x >= lo && x <= hi))
      err.bad_value(key, v, "an interval [lo, hi] within [" + format_number(lo) + ", " + format_number(hi) + "]" +
                                (*unit ? std::string(" ") + unit : std::string()));
  if (!(a[0] <= a[1])) err.bad_value(key, v, "an interval [lo, hi] with lo <= hi (the bounds are reversed)");
  return {a[0], a[1]};
}

Interval read_magnitude(const FileError& err, const std::string& key, const nlohmann::json& v, double max,
                        const char* unit) {
  err.object(key, v, {"magnitude"}, {"magnitude"});
  return read_interval(err, key + ".magnitude", v.at("magnitude"), 0, max, unit);
}

void require_interval(const Interval& i, const std::string& name, double lo_bound) {
  if (!(std::isfinite(i.lo) && std::isfinite(i.hi) && i.lo <= i.hi && i.lo >= lo_bound))
    throw std::invalid_argument(name + " must be a finite interval [lo, hi] with lo <= hi" +
                                (std::isfinite(lo_bound) ? " and lo >= " + format_number(lo_bound) : std::string()) +
                                ", got [" + format_number(i.lo) + ", " + format_number(i.hi) + "]");
}

std::string csv_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string csv_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : c == '\n' || c == '\r' ? std::string(" ") : std::string(1, c);
  return out + "\"";
}

}  // namespace etalon
