#include "etalon/runtime/campaign/run_table.hpp"

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace etalon {

namespace {

enum class Kind { f64, u64, text };

// The columns of RunResult, in the table's order.
struct Column {
  const char* name;
  Kind kind;
  const char* units;
  double RunResult::*real = nullptr;
  std::uint64_t RunResult::*whole = nullptr;
};

const std::vector<Column>& result_columns() {
  static const std::vector<Column> columns{
      {"run", Kind::u64, "1", nullptr, &RunResult::run},
      {"outcome", Kind::text, "converged, not_converged, failed or refused"},
      {"outcome_code", Kind::u64, "0 converged, 1 not_converged, 2 failed, 3 refused"},
      {"phi0_deg", Kind::f64, "deg", &RunResult::phi0_deg},
      {"rate0", Kind::f64, "rad/s", &RunResult::rate0},
      {"settling_time", Kind::f64, "s (inf: never settled)", &RunResult::settling_time},
      {"predicted_settling_time", Kind::f64, "s (inf: not within the run)", &RunResult::predicted_settling_time},
      {"peak_rate", Kind::f64, "rad/s", &RunResult::peak_rate},
      {"peak_torque", Kind::f64, "N m", &RunResult::peak_torque},
      {"max_mu_error", Kind::f64, "1 (0 for a baseline: no exact transient)", &RunResult::max_mu_error},
      {"max_phi_deviation_deg", Kind::f64, "deg", &RunResult::max_phi_deviation_deg},
      {"final_error_deg", Kind::f64, "deg", &RunResult::final_error_deg},
      {"final_rate", Kind::f64, "rad/s", &RunResult::final_rate},
      {"end_time", Kind::f64, "s", &RunResult::end_time},
      {"samples", Kind::u64, "1", nullptr, &RunResult::samples},
      {"saturated_time", Kind::f64, "s", &RunResult::saturated_time},
      {"sign_switches", Kind::u64, "1", nullptr, &RunResult::sign_switches},
      {"message", Kind::text, "text (empty for a run that converged)"},
  };
  return columns;
}

constexpr hsize_t chunk_rows = 8192;
// Each dataset's chunk cache: HDF5's default is 1 MiB a dataset, 150 MiB over a campaign's tables
// of four laws; the rows are written and read in order, so two chunks a dataset are enough.
constexpr std::size_t chunk_cache_bytes = 2 * chunk_rows * sizeof(double);


// HDF5 prints its error stack by default; the table reports its own errors instead.
void quiet_hdf5() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

struct Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Handle() = default;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(Handle&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  Handle& operator=(Handle&& o) noexcept {
    reset();
    id = o.id, close = o.close, o.id = -1;
    return *this;
  }
  ~Handle() { reset(); }
  void reset() {
    if (id >= 0 && close) close(id);
    id = -1;
  }
  operator hid_t() const { return id; }
};

hid_t checked(hid_t id, const std::string& path, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5 file '" + path + "': cannot " + what);
  return id;
}
void checked(herr_t status, const std::string& path, const std::string& what, int) {
  if (status < 0) throw std::runtime_error("HDF5 file '" + path + "': cannot " + what);
}

Handle file_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_cache(fapl, 0, 521, chunk_cache_bytes, 1.0);
  return fapl;
}

Handle text_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

hid_t file_type(Kind k) { return k == Kind::f64 ? H5T_IEEE_F64LE : H5T_STD_U64LE; }

void write_text_attribute(hid_t where, const std::string& name, const std::string& text, const std::string& path) {
  const Handle type = text_type();
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(where, name.c_str()) > 0) H5Adelete(where, name.c_str());
  const Handle a(checked(H5Acreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), path, "create attribute " + name), H5Aclose);
  const char* p = text.c_str();
  checked(H5Awrite(a, type, &p), path, "write attribute " + name, 0);
}

std::string read_text_attribute(hid_t where, const std::string& name, const std::string& path) {
  const Handle a(checked(H5Aopen(where, name.c_str(), H5P_DEFAULT), path, "open attribute " + name), H5Aclose);
  const Handle type = text_type();
  const Handle stored(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(stored) != H5T_STRING || H5Tis_variable_str(stored) <= 0)
    throw std::runtime_error("HDF5 file '" + path + "': attribute " + name + " is no text");
  char* p = nullptr;
  checked(H5Aread(a, type, &p), path, "read attribute " + name, 0);
  std::string out = p ? p : "";
  H5free_memory(p);
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : "\n") + s;
  return out;
}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  std::size_t from = 0;
  for (std::size_t at; (at = s.find('\n', from)) != std::string::npos; from = at + 1) out.push_back(s.substr(from, at - from));
  out.push_back(s.substr(from));
  return out;
}

std::string draw_name(const std::string& column) { return "draw." + column; }

}  // namespace

struct RunTableWriter::Impl {
  Handle file;
  std::vector<Handle> groups;
  std::vector<std::vector<Handle>> datasets;  // [law][result columns, then draw columns]
  std::vector<hsize_t> rows;
  std::vector<TableLaw> laws;
};

RunTableWriter::RunTableWriter(const std::string& path, const std::vector<TableLaw>& laws, std::uint64_t rows)
    : impl_(std::make_unique<Impl>()), path_(path) {
  quiet_hdf5();
  Impl& m = *impl_;
  m.laws = laws;
  const Handle fapl = file_access();
  m.file = Handle(checked(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl), path, "be created"), H5Fclose);
  std::vector<std::string> ids;
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  const hsize_t chunk = std::max<hsize_t>(1, std::min<hsize_t>(chunk_rows, rows));
  H5Pset_chunk(dcpl, 1, &chunk);
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  const Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  const Handle text = text_type();
  for (std::size_t l = 0; l < laws.size(); ++l) {
    const TableLaw& law = laws[l];
    if (law.id.empty() || law.id.find('/') != std::string::npos || law.id == ".")
      throw std::invalid_argument("run table: law id '" + law.id + "' cannot name a group");
    ids.push_back(law.id);
    m.groups.emplace_back(checked(H5Gcreate2(m.file, law.id.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                                  "create group " + law.id),
                          H5Gclose);
    write_text_attribute(m.groups.back(), "equations", law.equations, path);
    write_text_attribute(m.groups.back(), "baseline", law.baseline ? "1" : "0", path);
    write_text_attribute(m.groups.back(), "index", std::to_string(l), path);
    std::vector<Handle> sets;
    auto create = [&](const std::string& name, hid_t type, const std::string& units) {
      sets.emplace_back(checked(H5Dcreate2(m.groups.back(), name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                                path, "create dataset " + law.id + "/" + name),
                        H5Dclose);
      write_text_attribute(sets.back(), "units", units, path);
    };
    for (const Column& c : result_columns()) create(c.name, c.kind == Kind::text ? hid_t(text) : file_type(c.kind), c.units);
    for (const std::string& d : law.draw_columns) create(draw_name(d), H5T_IEEE_F64LE, "as the dry run's column " + d);
    write_text_attribute(m.groups.back(), "draw_columns", join(law.draw_columns), path);
    m.datasets.push_back(std::move(sets));
  }
  m.rows.assign(laws.size(), 0);
  write_text_attribute(m.file, "laws", join(ids), path);
}

RunTableWriter::~RunTableWriter() = default;

namespace {

void append_column(hid_t set, hid_t type, hsize_t at, hsize_t n, const void* data, const std::string& path) {
  const hsize_t size = at + n;
  checked(H5Dset_extent(set, &size), path, "extend a dataset", 0);
  const Handle file_space(H5Dget_space(set), H5Sclose);
  checked(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &at, nullptr, &n, nullptr), path, "select rows", 0);
  const Handle memory_space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  checked(H5Dwrite(set, type, memory_space, file_space, H5P_DEFAULT, data), path, "write rows", 0);
}

}  // namespace

void RunTableWriter::append(std::size_t law, const std::vector<RunResult>& results, const std::vector<DrawRow>& draws) {
  Impl& m = *impl_;
  if (law >= m.datasets.size()) throw std::invalid_argument("run table: no law " + std::to_string(law));
  if (draws.size() != results.size()) throw std::invalid_argument("run table: draws and results differ in rows");
  const hsize_t n = results.size(), at = m.rows[law];
  if (!n) return;
  const auto& columns = result_columns();
  const Handle text = text_type();
  std::vector<double> reals(n);
  std::vector<std::uint64_t> wholes(n);
  std::vector<const char*> texts(n);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const Column& col = columns[c];
    hid_t set = m.datasets[law][c];
    if (col.kind == Kind::f64) {
      for (hsize_t i = 0; i < n; ++i) reals[i] = results[i].*col.real;
      append_column(set, H5T_NATIVE_DOUBLE, at, n, reals.data(), path_);
    } else if (col.kind == Kind::u64) {
      for (hsize_t i = 0; i < n; ++i)
        wholes[i] = col.whole ? results[i].*col.whole : static_cast<std::uint64_t>(results[i].outcome);
      append_column(set, H5T_NATIVE_UINT64, at, n, wholes.data(), path_);
    } else {
      const bool outcome = std::strcmp(col.name, "outcome") == 0;
      for (hsize_t i = 0; i < n; ++i) texts[i] = outcome ? to_string(results[i].outcome) : results[i].message.c_str();
      append_column(set, text, at, n, texts.data(), path_);
    }
  }
  const std::vector<std::string>& names = m.laws[law].draw_columns;
  for (std::size_t d = 0; d < names.size(); ++d) {
    for (hsize_t i = 0; i < n; ++i) {
      if (draws[i].size() != names.size()) throw std::invalid_argument("run table: a draw row of the wrong length");
      reals[i] = draws[i][d];
    }
    append_column(m.datasets[law][columns.size() + d], H5T_NATIVE_DOUBLE, at, n, reals.data(), path_);
  }
  m.rows[law] = at + n;
}

void RunTableWriter::set_attribute(const std::string& name, const std::string& text) {
  write_text_attribute(impl_->file, name, text, path_);
}

void RunTableWriter::close() {
  Impl& m = *impl_;
  if (m.file.id < 0) return;
  m.datasets.clear();
  m.groups.clear();
  checked(H5Fflush(m.file, H5F_SCOPE_GLOBAL), path_, "be flushed", 0);
  const herr_t closed = H5Fclose(m.file.id);
  m.file.id = -1;
  checked(closed, path_, "be closed", 0);
  // On disk before anyone renames it into place.
  const int fd = ::open(path_.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("HDF5 file '" + path_ + "': cannot be synced to disk");
  }
  ::close(fd);
}

struct RunTableReader::Impl {
  Handle file;
  std::vector<TableLaw> laws;
  std::vector<Handle> groups;
};

RunTableReader::RunTableReader(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  quiet_hdf5();
  Impl& m = *impl_;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error("'" + path + "' is no HDF5 file");
  const Handle fapl = file_access();
  m.file = Handle(checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), path, "be opened"), H5Fclose);
  if (H5Aexists(m.file, "laws") <= 0) throw std::runtime_error("HDF5 file '" + path + "' holds no campaign run table (no attribute laws)");
  for (const std::string& id : split(read_text_attribute(m.file, "laws", path))) {
    m.groups.emplace_back(checked(H5Gopen2(m.file, id.c_str(), H5P_DEFAULT), path, "open group " + id), H5Gclose);
    m.laws.push_back({id, read_text_attribute(m.groups.back(), "equations", path),
                      read_text_attribute(m.groups.back(), "baseline", path) == "1",
                      split(read_text_attribute(m.groups.back(), "draw_columns", path))});
  }
}

RunTableReader::~RunTableReader() = default;

const std::vector<TableLaw>& RunTableReader::laws() const noexcept { return impl_->laws; }

std::uint64_t RunTableReader::rows(std::size_t law) const {
  const Handle set(checked(H5Dopen2(impl_->groups.at(law), "run", H5P_DEFAULT), path_, "open dataset run"), H5Dclose);
  const Handle space(H5Dget_space(set), H5Sclose);
  hsize_t n = 0;
  if (H5Sget_simple_extent_ndims(space) != 1) throw std::runtime_error("HDF5 file '" + path_ + "': run is not 1-D");
  H5Sget_simple_extent_dims(space, &n, nullptr);
  return n;
}

namespace {

void read_column(hid_t group, const std::string& name, hid_t type, hsize_t first, hsize_t n, void* data,
                 const std::string& path) {
  const Handle set(checked(H5Dopen2(group, name.c_str(), H5P_DEFAULT), path, "open dataset " + name), H5Dclose);
  const Handle file_space(H5Dget_space(set), H5Sclose);
  hsize_t size = 0;
  H5Sget_simple_extent_dims(file_space, &size, nullptr);
  if (first + n > size) throw std::runtime_error("HDF5 file '" + path + "': dataset " + name + " has " + std::to_string(size) + " rows, fewer than asked");
  checked(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &first, nullptr, &n, nullptr), path, "select rows", 0);
  const Handle memory_space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  checked(H5Dread(set, type, memory_space, file_space, H5P_DEFAULT, data), path, "read dataset " + name, 0);
}

}  // namespace

std::vector<RunResult> RunTableReader::read(std::size_t law, std::uint64_t first, std::uint64_t count,
                                            std::vector<DrawRow>* draws, bool figures_only) const {
  const hid_t g = impl_->groups.at(law);
  std::vector<RunResult> out(count);
  if (!count) return out;
  std::vector<double> reals(count);
  std::vector<std::uint64_t> wholes(count);
  std::vector<char*> texts(count);
  const Handle text = text_type();
  for (const Column& col : result_columns()) {
    if (figures_only && (col.kind == Kind::text || std::strcmp(col.name, "run") == 0 || std::strcmp(col.name, "samples") == 0))
      continue;
    if (col.kind == Kind::f64) {
      read_column(g, col.name, H5T_NATIVE_DOUBLE, first, count, reals.data(), path_);
      for (std::uint64_t i = 0; i < count; ++i) out[i].*col.real = reals[i];
    } else if (col.kind == Kind::u64) {
      read_column(g, col.name, H5T_NATIVE_UINT64, first, count, wholes.data(), path_);
      for (std::uint64_t i = 0; i < count; ++i) {
        if (col.whole) {
          out[i].*col.whole = wholes[i];
        } else {
          if (wholes[i] > static_cast<std::uint64_t>(RunOutcome::refused))
            throw std::runtime_error("HDF5 file '" + path_ + "': outcome_code " + std::to_string(wholes[i]) + " is no outcome");
          out[i].outcome = static_cast<RunOutcome>(wholes[i]);
        }
      }
    } else if (std::strcmp(col.name, "message") == 0) {
      read_column(g, col.name, text, first, count, texts.data(), path_);
      for (std::uint64_t i = 0; i < count; ++i) {
        out[i].message = texts[i] ? texts[i] : "";
        H5free_memory(texts[i]);
        texts[i] = nullptr;
      }
    }
  }
  if (draws) {
    const std::vector<std::string>& names = impl_->laws.at(law).draw_columns;
    draws->assign(count, DrawRow(names.size()));
    for (std::size_t d = 0; d < names.size(); ++d) {
      read_column(g, draw_name(names[d]), H5T_NATIVE_DOUBLE, first, count, reals.data(), path_);
      for (std::uint64_t i = 0; i < count; ++i) (*draws)[i][d] = reals[i];
    }
  }
  return out;
}

bool RunTableReader::has_attribute(const std::string& name) const { return H5Aexists(impl_->file, name.c_str()) > 0; }

std::string RunTableReader::attribute(const std::string& name) const {
  if (!has_attribute(name)) throw std::runtime_error("HDF5 file '" + path_ + "' has no attribute " + name);
  return read_text_attribute(impl_->file, name, path_);
}

}  // namespace etalon
