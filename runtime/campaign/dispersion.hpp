#pragma once
// What one key of a campaign file's "dispersions" object does, as one descriptor, and the registry of
// them. A dispersion is one file, runtime/campaign/dispersions/<key>.cpp, that implements Dispersion
// and ends with ETALON_REGISTER_DISPERSION; everything a campaign does with it goes through the
// descriptor, in the registry's order:
//  - parse: the file's "dispersions.<key>" value, within its envelope, into the campaign's
//    Dispersions (refusals name the file and "dispersions.<key>...");
//  - require_valid: its checks before any run (require_valid_campaign), std::invalid_argument;
//  - streams: the RandomStream names it draws from, keyed by (seed, name, run) alone
//    (random_stream.hpp), so adding a dispersion leaves every other draw unchanged;
//  - draw: its values of run k (draw_run), a pure function of (seed, k, nominal run);
//  - apply: the drawn values into the run's RunSpec (build_run), by apply_rank;
//  - describe: its part of the campaign's one-line description;
//  - columns, cells: its columns of `etalon montecarlo --dry-run --csv`, by column_rank;
//  - check_reached: the dry run's check that the drawn values are those the built run holds.
// The six of the paper's campaigns keep their typed configuration in Dispersions and their typed
// draws in RunDraw (dispersions.hpp); a new dispersion keeps its configuration in Dispersions::more
// and its draws in RunDraw::more under its key (dispersion_config, the helpers below).
#include "etalon/runtime/campaign/dispersions.hpp"
#include "etalon/runtime/scenario/run_spec.hpp"
#include "etalon/runtime/scenario/scenario_fields.hpp"

#include <nlohmann/json.hpp>

#include <any>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace etalon {

struct Campaign;

// The dry run's check: the name it is reported under, the drawn value and the one the built run holds.
using ReachedCheck = std::function<void(const std::string& name, double drawn, double used)>;

class Dispersion {
 public:
  virtual ~Dispersion() = default;
  // The key under "dispersions", the stem of its file (registered with it).
  const std::string& key() const noexcept { return key_; }
  // Where the registry lists it (parsing, drawing, describe()): by rank, then key.
  int rank() const noexcept { return rank_; }
  // Where its columns stand in the dry run's CSV, and when its values are applied to a run (the
  // body before the program built on it, the program before the start taken on it).
  virtual int column_rank() const { return rank(); }
  virtual int apply_rank() const { return rank(); }

  // Reads `value` (the file's "dispersions.<key>", `file` the whole campaign file) into `out`.
  virtual void parse(const FileError& err, const nlohmann::json& value, const nlohmann::json& file,
                     Dispersions& out) const = 0;
  // Whether `d` disperses it (default: a configuration under its key in d.more).
  virtual bool configured(const Dispersions& d) const { return d.more.count(key()) != 0; }
  // The streams it draws from under `d` (none when not configured).
  virtual std::vector<std::string> streams(const Dispersions& d) const = 0;
  // Its checks of a campaign before any run; std::invalid_argument naming the value.
  virtual void require_valid(const Campaign& /*campaign*/) const {}
  // Run `run`'s values into `draw` (which holds the nominal ones); nothing when not configured.
  virtual void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun& nominal,
                    RunDraw& draw) const = 0;
  // The drawn values into run `law`'s RunSpec (its nominal one with the earlier applies done).
  // Called whether configured or not: the nominal draw then gives the nominal run.
  virtual void apply(const Campaign& /*campaign*/, std::size_t /*law*/, const RunDraw& /*draw*/,
                     RunSpec& /*run*/) const {}
  // Its part of the description ("" when not configured).
  virtual std::string describe(const Dispersions& d) const = 0;
  // Its dry-run CSV column names, and one row's cells (CSV text) for `draw` (RunDraw{} for a run
  // refused before its draw), `built` the run built for the row's law (null: refused).
  virtual std::vector<std::string> columns(const Dispersions& /*d*/) const { return {}; }
  virtual void cells(const Dispersions& /*d*/, const RunDraw& /*draw*/, const RunSpec* /*built*/,
                     std::vector<std::string>& /*row*/) const {}
  // The dry run's checks that `draw` reached `built`, the run of law `law`.
  virtual void check_reached(const Campaign& /*campaign*/, std::size_t /*law*/, const RunDraw& /*draw*/,
                             const RunSpec& /*built*/, const ReachedCheck& /*check*/) const {}

 private:
  friend bool register_dispersion(std::unique_ptr<Dispersion>, const char*, int, const char*);
  std::string key_;
  int rank_ = 0;
};

// Every registered dispersion, by rank then key; std::logic_error when two share a key or a file of
// runtime/campaign/dispersions/ is not named by its key.
const std::vector<const Dispersion*>& registered_dispersions();
// By key; null when none has it.
const Dispersion* find_dispersion(const std::string& key);
// The keys of registered_dispersions(), in their order, and ", "-separated for messages.
std::vector<std::string> dispersion_keys();
std::string dispersion_names();
// The file a dispersion was registered from (its __FILE__).
std::string dispersion_source_file(const Dispersion& d);
bool register_dispersion(std::unique_ptr<Dispersion> d, const char* key, int rank, const char* source_file);

// The registry's order for columns and for applying.
std::vector<const Dispersion*> dispersions_by_column();
std::vector<const Dispersion*> dispersions_by_apply();

// The dry run's CSV: the columns after "law,run" and before "refusal", and one row's cells.
std::vector<std::string> dry_run_columns(const Dispersions& d);
std::vector<std::string> dry_run_cells(const Dispersions& d, const RunDraw& draw, const RunSpec* built);

// A new dispersion's configuration of type T in d.more (null: not configured) ...
template <class T>
const T* dispersion_config(const Dispersions& d, const std::string& key) {
  const auto it = d.more.find(key);
  return it == d.more.end() ? nullptr : std::any_cast<T>(&it->second);
}
// ... and its drawn values in draw.more (empty: none).
const std::vector<double>& drawn_values(const RunDraw& draw, const std::string& key);

// Helpers of the parsers: an interval [lo, hi] within [lo_bound, hi_bound] `unit` at `key`, and
// {"magnitude": [lo, hi]} within [0, max].
Interval read_interval(const FileError& err, const std::string& key, const nlohmann::json& v, double lo_bound,
                       double hi_bound, const char* unit);
Interval read_magnitude(const FileError& err, const std::string& key, const nlohmann::json& v, double max,
                        const char* unit);
// A finite interval with lo <= hi (and lo >= lo_bound); std::invalid_argument naming `name`.
void require_interval(const Interval& i, const std::string& name, double lo_bound = -std::numeric_limits<double>::infinity());
// A number as the dry run writes it (%.17g), a text as a quoted CSV field.
std::string csv_number(double x);
std::string csv_quoted(const std::string& s);

}  // namespace etalon

// At global scope in runtime/campaign/dispersions/<key>.cpp, after the class: registers it under
// `key` (an identifier, the file's stem) and `rank`. The build links every file of
// runtime/campaign/dispersions/ by the anchor etalon::dispersion_anchor::<key>, which a list made at
// configure time references (runtime/CMakeLists.txt), so a static etalon_campaign keeps the
// registration. A test may register one in its own file too (it is then linked anyway).
#define ETALON_REGISTER_DISPERSION(DispersionClass, key, rank)                                                \
  namespace etalon::dispersion_anchor {                                                                      \
  void key() {}                                                                                               \
  }                                                                                                           \
  namespace {                                                                                                 \
  const bool dispersion_registered = ::etalon::register_dispersion(std::make_unique<DispersionClass>(), #key, \
                                                                   rank, __FILE__);                           \
  }
