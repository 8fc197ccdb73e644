#pragma once
// Values between the libraries and Python: JSON records as Python objects (dict, list, float, …)
// and back, and numpy arrays of rows checked for their shape (a caller's mistake is
// std::invalid_argument naming the argument, ValueError in Python).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace etalon::python {

namespace py = pybind11;

// A JSON value as the Python value json.loads would give (numbers keep their type: unsigned and
// signed integers as int, doubles as float to the bit).
py::object to_python(const nlohmann::json& j);
// A Python value made of dict (str keys), list/tuple, str, int, float, bool, None as JSON;
// std::invalid_argument naming `what` and the path inside it for anything else (a non-finite float
// included: JSON has none) and for nesting deeper than a JSON file may have (kMaxJsonDepth).
nlohmann::json from_python(const py::handle& value, const std::string& what);

// A path given as str or os.PathLike, as the libraries take it; std::invalid_argument naming
// `what` for anything else (bytes included).
std::string path_of(const py::handle& value, const char* what);

// Rows of a numpy array (or anything numpy converts) of shape (n, k), or (k,) for one row given to
// every one of n rows: row(i) is the i-th k-vector. std::invalid_argument naming `what`, the shape
// and k otherwise, and for a non-finite entry (naming its row).
class Rows {
 public:
  // one_row: only the shape (k,) is accepted (a single vector argument).
  Rows(const py::handle& value, const char* what, int k, bool one_row = false);
  std::size_t count() const noexcept { return n_; }   // 1 for a broadcast single row
  bool broadcast() const noexcept { return broadcast_; }
  const double* row(std::size_t i) const noexcept { return data_.data() + (broadcast_ ? 0 : i * static_cast<std::size_t>(k_)); }
  template <int K>
  Eigen::Matrix<double, K, 1> vector(std::size_t i) const {
    return Eigen::Map<const Eigen::Matrix<double, K, 1>>(row(i));
  }

 private:
  std::vector<double> data_;
  std::size_t n_ = 0;
  int k_ = 0;
  bool broadcast_ = false;
};

// The common row count of several Rows (a broadcast one fits any); std::invalid_argument naming the
// mismatch.
std::size_t common_rows(std::initializer_list<const Rows*> rows, std::initializer_list<const char*> names);

// One vector of K numbers, shape (K,): std::invalid_argument naming `what` and the shape otherwise,
// or a non-finite entry.
template <int K>
Eigen::Matrix<double, K, 1> vector_of(const py::handle& value, const char* what) {
  const Rows r(value, what, K, true);
  return r.vector<K>(0);
}

// A fixed-size Eigen vector (shape (K,)) or matrix (shape (R, C)) as a new float64 array.
template <class Derived>
py::array_t<double> to_numpy(const Eigen::MatrixBase<Derived>& m) {
  const auto& x = m.derived();
  const bool vector = Derived::ColsAtCompileTime == 1;
  py::array_t<double> a = vector ? py::array_t<double>(static_cast<py::ssize_t>(x.rows()))
                                 : py::array_t<double>({static_cast<py::ssize_t>(x.rows()), static_cast<py::ssize_t>(x.cols())});
  double* out = a.mutable_data();
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.cols(); ++j) out[i * x.cols() + j] = x(i, j);
  return a;
}

// A new n × k float64 array and its data (row-major), filled by the caller.
py::array_t<double> new_matrix(std::size_t n, std::size_t k);
// A 1-D float64 array holding `values` (copied once, into numpy's own buffer).
py::array_t<double> new_column(const std::vector<double>& values);

}  // namespace etalon::python
