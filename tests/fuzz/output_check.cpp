// etalon_fuzz_output_check PATH...: the fuzz test's check of etalon's output files (a directory:
// every file in it). A .json file must parse and hold no null and no non-finite number (nlohmann
// writes NaN and infinity as null); a .csv file must be a header line and rows whose every field is
// a finite number (strtod, the whole field). Any other file is a problem too (an output the run
// did not name, e.g. a left-over FILE.partial). Prints one line per problem ("PATH: what"), exit 1
// if there is any, 0 otherwise, 2 on a usage error.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

int problems = 0;

void problem(const fs::path& p, const std::string& what) {
  ++problems;
  std::cout << p.string() << ": " << what << "\n";
}

// The first null or non-finite number under `j`, as a JSON pointer ("" if none).
bool bad_number(const json& j, const std::string& at, std::string& where) {
  if (j.is_null() || (j.is_number_float() && !std::isfinite(j.get<double>()))) {
    where = at.empty() ? "/" : at;
    return true;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (bad_number(*it, at + "/" + it.key(), where)) return true;
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      if (bad_number(j[k], at + "/" + std::to_string(k), where)) return true;
  }
  return false;
}

void check_json(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    problem(p, std::string("not JSON: ") + e.what());
    return;
  }
  std::string where;
  if (bad_number(j, "", where)) problem(p, "null or non-finite number at " + where);
}

void check_csv(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) {
    problem(p, "empty CSV (no header)");
    return;
  }
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    std::stringstream fields(line);
    std::string f;
    for (std::size_t col = 1; std::getline(fields, f, ','); ++col) {
      char* end = nullptr;
      const double x = std::strtod(f.c_str(), &end);   // an overflow is ±HUGE_VAL: not finite
      if (f.empty() || end != f.c_str() + f.size() || !std::isfinite(x)) {
        problem(p, "line " + std::to_string(row) + ", field " + std::to_string(col) + " is not a finite number: '" +
                       f.substr(0, 40) + "'");
        return;
      }
    }
  }
}

void check(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    for (const auto& e : fs::directory_iterator(p, ec)) check(e.path());
    return;
  }
  const std::string ext = p.extension().string();
  if (ext == ".json") check_json(p);
  else if (ext == ".csv") check_csv(p);
  else problem(p, "an output file the run did not name");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: etalon_fuzz_output_check PATH...\n";
    return 2;
  }
  for (int k = 1; k < argc; ++k) check(argv[k]);
  return problems ? 1 : 0;
}
