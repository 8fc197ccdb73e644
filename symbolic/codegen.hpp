#pragma once
// C++ emission of a law's structured form: dead steps dropped, repeated subexpressions hoisted into
// temporaries, integer powers written as products, operands in a canonical order (independent of
// GiNaC's internal symbol order, so regeneration is byte-stable), and every emitted operator counted.
#include "symbolic/law.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

struct GeneratedFile {
  std::string path;        // relative to the repository root, e.g. "generated/law_5_7_5_12.hpp"
  std::string text;
  int operations = 0;      // each +, -, *, /, unary minus and function call counts one
  std::string input_hash;  // CRC-32 of the law's structured form, as printed in the banner
};

// generated/<law id>.hpp: the law kernel; its error kernel is its error variable's (below).
GeneratedFile generate_law(const Law& law);
// "error_N_star": the error kernel of every law of `variable`, in generated/error_N_star.hpp.
std::string error_kernel_name(ErrorVariable variable);
// generated/error_<variable>.hpp: x of the reference form and its rate, for the laws of `laws` with
// error variable `variable`. Derived from each of them; std::logic_error when they differ (a law
// whose state rates change ẋ needs its own variable), when the kernel reads the gains, or when no
// law of `laws` has the variable.
GeneratedFile generate_error_kernel(ErrorVariable variable, const std::vector<const Law*>& laws);
// generated/law_interface.hpp: the argument structs, the shape enums and the catalogue entry type.
GeneratedFile generate_interface();
// generated/<name>.hpp: including every file of `kernels`, an entry per law of `laws` (in that
// order) with its id, equations, shape, its kernel, its error variable's shared error kernel and
// their operation counts, as `etalon::generated::<name>[]`.
GeneratedFile generate_catalogue(const std::vector<const Law*>& laws,
                                 const std::vector<GeneratedFile>& kernels, const std::string& name);
// generated/<name>_kernels.hpp: the same laws' kernels, in the same order, for any scalar, as the
// variable template `etalon::generated::<name>_kernels<Scalar>[]` (no double instance named).
GeneratedFile generate_catalogue_kernels(const std::vector<const Law*>& laws,
                                         const std::vector<GeneratedFile>& kernels, const std::string& name);
// One file per law, one per error variable of those laws (in kErrorVariables order), then their
// catalogue named `catalogue_name` and its kernels for any scalar (no interface file).
std::vector<GeneratedFile> generate_files(const std::vector<const Law*>& laws,
                                          const std::string& catalogue_name);
// The interface, one file per law of the catalogue, one per error variable, then generated/catalogue.hpp
// and generated/catalogue_kernels.hpp.
std::vector<GeneratedFile> generate_all();

// Files under `root` that differ from `files` (missing ones included); default: generate_all().
std::vector<std::string> stale_files(const std::string& root, const std::vector<GeneratedFile>& files);
std::vector<std::string> stale_files(const std::string& root);
// Writes `files` (default: generate_all()) under `root`; returns the paths written.
std::vector<std::string> write_files(const std::string& root, const std::vector<GeneratedFile>& files);
std::vector<std::string> write_all(const std::string& root);

}  // namespace etalon::symbolic
