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

GeneratedFile generate_law(const Law& law);
// generated/catalogue.hpp: every kernel with its id, equations, reference form and operation count.
GeneratedFile generate_catalogue(const std::vector<GeneratedFile>& kernels);
// One file per law of the catalogue, then the catalogue header.
std::vector<GeneratedFile> generate_all();

// Files under `root` that differ from what the generator produces now (missing ones included).
std::vector<std::string> stale_files(const std::string& root);
// Rewrites every generated file under `root`; returns the paths written.
std::vector<std::string> write_all(const std::string& root);

}  // namespace etalon::symbolic
