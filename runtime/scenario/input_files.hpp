#pragma once
// Input files of a run (a scenario file, a tracking CSV, an errata JSON), checked before they are
// read: a regular file (not a directory, a device such as /dev/zero, a FIFO) of bounded size; and
// JSON read with its nesting depth bounded before nlohmann parses it.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <string_view>

namespace etalon {

inline constexpr std::uintmax_t kMaxScenarioBytes = std::uintmax_t{16} << 20;   // 16 MiB
inline constexpr std::uintmax_t kMaxStreamBytes = std::uintmax_t{256} << 20;    // 256 MiB (~2e6 rows)
inline constexpr int kMaxJsonDepth = 64;

// Empty when `path` is a regular file of at most max_bytes; else why not ("is a directory",
// "is not a regular file", "does not exist", "is N bytes, beyond the bound of M bytes").
std::string input_file_problem(const std::string& path, std::uintmax_t max_bytes);

// Empty when the JSON text nests arrays and objects at most max_depth deep; else "nests deeper
// than max_depth levels at line L, column C". A linear scan (strings and escapes skipped), so a
// 100 000-deep text is refused without recursion.
std::string json_depth_problem(std::string_view text, int max_depth = kMaxJsonDepth);

// Reads the whole file (after input_file_problem) and parses it (after json_depth_problem) by
// parse_json_document (json_document.hpp: a key twice in one object is refused, both places named);
// std::invalid_argument "WHAT 'PATH': REASON", nlohmann's line and column for invalid JSON.
nlohmann::json read_json_file(const std::string& what, const std::string& path,
                              std::uintmax_t max_bytes = kMaxScenarioBytes);

}  // namespace etalon
