#include "report/gnuplot.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace etalon::report {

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

std::string gnuplot_literal(const std::string& s) {
  static const std::string allowed = " _.,:+-()/|*=^{}%[]";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    const bool ok = u >= 0x80 || (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') ||
                    allowed.find(c) != std::string::npos;
    if (!ok)
      throw std::logic_error("gnuplot script: character " + std::to_string(u) +
                             " is not generated text (a caller's string must not reach the script)");
  }
  return "'" + s + "'";
}

std::string gnuplot_file(const std::string& s) {
  auto alnum = [](unsigned char u) { return (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z'); };
  bool ok = !s.empty() && alnum(static_cast<unsigned char>(s[0])) && s.find("..") == std::string::npos;
  for (const char c : s) ok = ok && (alnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/');
  if (!ok) throw std::logic_error("gnuplot script: '" + s + "' is not a generated relative file name");
  return "'" + s + "'";
}

void run_gnuplot(const std::string& gnuplot, const std::string& directory, const std::string& script,
                 const std::string& log) {
  const std::string where = "gnuplot '" + script + "' in '" + directory + "'";
  // Everything the child touches is prepared here: after fork only async-signal-safe calls.
  std::string exe = gnuplot, dir = directory, arg = script, out = log;
  char* argv[] = {exe.data(), arg.data(), nullptr};
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(where + ": fork failed: " + std::strerror(errno));
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) _exit(126);
    const int null_in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (null_in >= 0) dup2(null_in, STDIN_FILENO);   // gnuplot never waits on the terminal
    execv(exe.c_str(), argv);
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(where + ": waitpid failed: " + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                            : "signal " + std::to_string(WTERMSIG(status));
  throw std::runtime_error(where + " failed (" + how + "; its messages are in '" + log + "')");
}

}  // namespace etalon::report
