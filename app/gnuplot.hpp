#pragma once
// gnuplot (Debian's gnuplot-nox), driven by the etalon command: the report's plots are gnuplot's,
// from data files the report writes. One script, one process.
#include <string>

namespace etalon::app {

// The gnuplot executable on PATH, or "" if there is none.
std::string find_gnuplot();

// Runs `gnuplot script`, its messages into `log`; std::runtime_error naming the script, gnuplot's
// status and the log if it fails.
void run_gnuplot(const std::string& gnuplot, const std::string& script, const std::string& log);

}  // namespace etalon::app
