#include "python/bindings/python_values.hpp"

#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/input_files.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace etalon::python {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& x : j) list.append(to_python(x));
      return std::move(list);
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, x] : j.items()) dict[py::str(key)] = to_python(x);
      return std::move(dict);
    }
    default: throw std::invalid_argument("a JSON value of no Python type");
  }
}

namespace {

nlohmann::json from_python(const py::handle& value, const std::string& what, int depth) {
  if (depth > kMaxJsonDepth)
    throw std::invalid_argument(what + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      try {
        return value.cast<std::uint64_t>();
      } catch (const py::cast_error&) {
        throw std::invalid_argument(what + ": the integer " + py::str(value).cast<std::string>() + " is outside 64 bits");
      }
    }
  }
  if (py::isinstance<py::float_>(value)) {
    const double x = value.cast<double>();
    if (!std::isfinite(x)) throw std::invalid_argument(what + ": " + format_number(x) + " is no JSON number");
    return x;
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, x] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw std::invalid_argument(what + ": the key " + py::repr(key).cast<std::string>() + " is not a string");
      const std::string k = key.cast<std::string>();
      j[k] = from_python(x, what + "." + k, depth + 1);
    }
    return j;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json j = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& x : value) j.push_back(from_python(x, what + "[" + std::to_string(i++) + "]", depth + 1));
    return j;
  }
  throw std::invalid_argument(what + ": a " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                              " is not a JSON value (dict, list, str, int, float, bool or None)");
}

}  // namespace

nlohmann::json from_python(const py::handle& value, const std::string& what) { return from_python(value, what, 1); }

std::string path_of(const py::handle& value, const char* what) {
  py::object path;
  try {
    path = py::module_::import("os").attr("fspath")(value);
  } catch (const py::error_already_set&) {
    throw std::invalid_argument(std::string(what) + " takes a path (str or os.PathLike), not a " +
                                py::str(value.get_type().attr("__name__")).cast<std::string>());
  }
  if (!py::isinstance<py::str>(path)) throw std::invalid_argument(std::string(what) + ": a path given as bytes; give it as str");
  return path.cast<std::string>();
}

Rows::Rows(const py::handle& value, const char* what, int k, bool one_row) : k_(k) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!a) throw std::invalid_argument(std::string(what) + " is not an array of numbers");
  std::string shape = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
  shape += a.ndim() == 1 ? ",)" : ")";
  if (a.ndim() == 1 && a.shape(0) == k) {
    broadcast_ = true;
    n_ = 1;
  } else if (a.ndim() == 2 && a.shape(1) == k && !one_row) {
    n_ = static_cast<std::size_t>(a.shape(0));
  } else if (one_row) {
    throw std::invalid_argument(std::string(what) + " has shape " + shape + ", not (" + std::to_string(k) + ",): one vector of " +
                                std::to_string(k) + " numbers");
  } else {
    throw std::invalid_argument(std::string(what) + " has shape " + shape + ", not (n, " + std::to_string(k) + ") or (" +
                                std::to_string(k) + ",)");
  }
  data_.resize(n_ * static_cast<std::size_t>(k));
  if (!data_.empty()) std::memcpy(data_.data(), a.data(), data_.size() * sizeof(double));
  for (std::size_t i = 0; i < data_.size(); ++i)
    if (!std::isfinite(data_[i]))
      throw std::invalid_argument(std::string(what) + (broadcast_ ? "" : " row " + std::to_string(i / static_cast<std::size_t>(k))) +
                                  " has the entry " + format_number(data_[i]) + ": not finite");
}

std::size_t common_rows(std::initializer_list<const Rows*> rows, std::initializer_list<const char*> names) {
  std::size_t n = 1;
  const char* from = nullptr;
  auto name = names.begin();
  for (const Rows* r : rows) {
    const char* this_name = name != names.end() ? *name++ : "?";
    if (!r || r->broadcast()) continue;
    if (!from) {
      n = r->count();
      from = this_name;
    } else if (r->count() != n) {
      throw std::invalid_argument(std::string(this_name) + " has " + std::to_string(r->count()) + " rows, " + from + " has " +
                                  std::to_string(n));
    }
  }
  return n;
}

py::array_t<double> new_matrix(std::size_t n, std::size_t k) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
}

py::array_t<double> new_column(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  if (!values.empty()) std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(double));
  return a;
}

}  // namespace etalon::python
