#pragma once
// gnuplot (Debian's gnuplot-nox), driven by the report: the report's plots are gnuplot's,
// from data files the report writes. One script, one process, no shell: the script names its files
// relative to the directory gnuplot runs in, so no caller's path or name ever enters the script.
#include <string>

namespace etalon::report {

// The gnuplot executable on PATH, or "" if there is none.
std::string find_gnuplot();

// A gnuplot string literal '...' of generated text: ASCII letters, digits, space and
// _ . , : + - ( ) / | * = ^ { } % [ ], or UTF-8 bytes >= 0x80 (the report's φ, μ, ω). Anything
// else (a quote, a backslash, a backquote, $, @, a control character) is std::logic_error: a
// caller's string must never reach a script, and single quotes are gnuplot's only protection.
std::string gnuplot_literal(const std::string& generated);

// A gnuplot string literal naming a generated relative file: letters, digits, _ - . and /, its
// first byte a letter or digit (gnuplot pipes a name beginning with '<' or '|' through a shell),
// no "..". std::logic_error otherwise.
std::string gnuplot_file(const std::string& relative);

// Runs `gnuplot script` in `directory` (fork + exec, no shell), its stdout and stderr into `log`
// (both relative to `directory`); std::runtime_error naming the script, gnuplot's status and the
// log if it fails.
void run_gnuplot(const std::string& gnuplot, const std::string& directory, const std::string& script,
                 const std::string& log);

}  // namespace etalon::report
