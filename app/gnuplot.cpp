#include "app/gnuplot.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace etalon::app {

std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::filesystem::path exe = std::filesystem::path(dir) / "gnuplot";
    std::error_code ec;
    if (std::filesystem::is_regular_file(exe, ec)) return exe.string();
  }
  return {};
}

namespace {
// A path as one shell word: '...' with every ' written as '\''.
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void run_gnuplot(const std::string& gnuplot, const std::string& script, const std::string& log) {
  const std::string command = shell_quoted(gnuplot) + " " + shell_quoted(script) + " >" +
                              shell_quoted(log) + " 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0)
    throw std::runtime_error("gnuplot failed on '" + script + "' (status " + std::to_string(status) +
                             "; its messages are in '" + log + "')");
}

}  // namespace etalon::app
