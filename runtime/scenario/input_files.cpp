#include "etalon/runtime/scenario/input_files.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/scenario/json_document.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

namespace etalon {

namespace fs = std::filesystem;

std::string input_file_problem(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return "cannot be read (no such file)";
  if (fs::is_directory(st)) return "is a directory, not a file";
  if (!fs::is_regular_file(st)) return "is not a regular file (a device, a FIFO or a socket)";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "cannot be read: " + ec.message();
  if (size > max_bytes)
    return "is " + std::to_string(size) + " bytes, beyond the bound of " + std::to_string(max_bytes) + " bytes";
  return "";
}

std::string json_depth_problem(std::string_view text, int max_depth) {
  int depth = 0;
  std::size_t line = 1, column = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    ++column;
    if (c == '\n') ++line, column = 0;
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        return "nests arrays and objects deeper than " + std::to_string(max_depth) + " levels (at line " +
               std::to_string(line) + ", column " + std::to_string(column) + ")";
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return "";
}

nlohmann::json read_json_file(const std::string& what, const std::string& path, std::uintmax_t max_bytes) {
  const std::string name = what + " '" + terminal_text(path, kEchoPathChars) + "': ";
  if (const std::string p = input_file_problem(path, max_bytes); !p.empty()) throw std::invalid_argument(name + p);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(name + "cannot be read");
  const std::string s{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::invalid_argument(name + "cannot be read");
  if (const std::string p = json_depth_problem(s); !p.empty()) throw std::invalid_argument(name + p);
  try {
    return parse_json_document(s);   // a key twice in one object refused, both places named
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + e.what());
  }
}

}  // namespace etalon
