#!/usr/bin/env bash
# The pipeline's layering, checked on the sources (the `layering` test): the include roots of
# cmake/etalon_stage.cmake hide the project's other stages, but /usr/include (GiNaC, Simbody, Boost)
# is always searched and a quoted "../x" include resolves next to the including file, so those are
# checked here. Prints one `file:line: rule` per violation and exits 1 if there is any, 0 if none,
# 2 for a bad root.
#
#   layering_check.sh ROOT [EXCLUDE...]   ROOT: a source tree; EXCLUDE: dirs relative to ROOT to skip
#
# Rules, by the including file's place under ROOT:
#   runtime/, generated/: no GiNaC (<ginac/..>, <cln/..>), no Simbody (<Simbody.h>, <simbody/..>,
#                         SimTK*), no MuJoCo (<mujoco/..>), nothing under symbolic/, verify/,
#                         traceability/, report/, app/;
#   generated/:           standard C++ library headers and "generated/..." only;
#   runtime/flight/:      no runtime/simulation/, runtime/design/, no Boost (Odeint or any other);
#   runtime/design/:      no runtime/simulation/;   runtime/simulation/: no runtime/design/;
#   symbolic/:            no runtime/, generated/, verify/, traceability/, report/, app/;
#   traceability/:        no runtime/, generated/, verify/, report/, app/ (it sits on symbolic/ only);
#   verify/:              no report/, app/;
#   report/:              no app/ (it sits on verify/, traceability/ and the runtime; the command on it);
#   python/:              the runtime only: no GiNaC, no Simbody, no MuJoCo, nothing under symbolic/, verify/,
#                         traceability/, report/, app/ (the package links no computer algebra);
#   everywhere:           no include path with a ".." component.
# "etalon/runtime/..." and "etalon/generated/..." (the prefixed spelling) are read as runtime/...,
# generated/....
set -u
if [ $# -lt 1 ] || [ ! -d "$1" ]; then
  echo "usage: layering_check.sh ROOT [EXCLUDE...] (ROOT must be a directory, got '${1:-}')" >&2
  exit 2
fi
root=${1%/}
shift
cd "$root" || exit 2

# The project's source directories (a build tree or .git under ROOT is not the project's).
dirs=()
for d in symbolic generated runtime verify traceability report app python tests bench; do
  [ -d "$d" ] && dirs+=("$d")
done
prune=()
for e in "$@"; do
  prune+=(-path "${e%/}" -prune -o)
done

# C++17 standard library headers (including the <cxxx> C library headers).
std_headers="algorithm any array atomic bitset cassert cctype cerrno cfenv cfloat charconv chrono
cinttypes climits clocale cmath codecvt complex condition_variable csetjmp csignal cstdarg cstddef
cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype deque exception execution filesystem
forward_list fstream functional future initializer_list iomanip ios iosfwd iostream istream iterator
limits list locale map memory memory_resource mutex new numeric optional ostream queue random ratio
regex scoped_allocator set shared_mutex sstream stack stdexcept streambuf string string_view
system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set utility valarray
variant vector"

sources() {
  [ ${#dirs[@]} -eq 0 ] && return
  find "${dirs[@]}" "${prune[@]}" -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.h' -o -name '*.cc' \
       -o -name '*.hh' -o -name '*.ipp' -o -name '*.tpp' -o -name '*.inl' \) -print | LC_ALL=C sort
}
report=$(sources |
  while IFS= read -r file; do
    awk -v file="$file" -v shown="$root/$file" -v std_headers="$std_headers" '
      BEGIN {
        n = split(std_headers, h, /[ \n]+/)
        for (i = 1; i <= n; i++) is_std[h[i]] = 1
        under_runtime = file ~ /^runtime\//
        under_generated = file ~ /^generated\//
        under_flight = file ~ /^runtime\/flight\//
        under_design = file ~ /^runtime\/design\//
        under_simulation = file ~ /^runtime\/simulation\//
        under_symbolic = file ~ /^symbolic\//
        under_traceability = file ~ /^traceability\//
        under_verify = file ~ /^verify\//
        under_report = file ~ /^report\//
        under_python = file ~ /^python\//
      }
      function bad(rule) { printf "%s:%d: %s (#include %s)\n", shown, FNR, rule, spelled }
      /^[ \t]*#[ \t]*include[ \t]*[<"]/ {
        line = $0
        sub(/^[ \t]*#[ \t]*include[ \t]*/, "", line)
        delim = substr(line, 1, 1)
        close_delim = (delim == "<") ? ">" : "\""
        rest = substr(line, 2)
        end = index(rest, close_delim)
        if (end == 0) { spelled = line; bad("unterminated include"); next }
        path = substr(rest, 1, end - 1)
        spelled = delim path close_delim
        # The stages a user links are spelled under the etalon/ prefix (cmake/etalon_stage.cmake).
        if (path ~ /^etalon\/(runtime|generated)\//) path = substr(path, 8)

        if (path ~ /(^|\/)\.\.(\/|$)/) bad("relative include with \"..\"")
        if (under_runtime || under_generated) {
          if (path ~ /^(ginac|cln)\//) bad("GiNaC in " (under_runtime ? "runtime/" : "generated/"))
          if (path ~ /^Simbody\.h$/ || path ~ /^simbody\// || path ~ /^SimTK/)
            bad("Simbody in " (under_runtime ? "runtime/" : "generated/"))
          if (path ~ /^mujoco\//) bad("MuJoCo in " (under_runtime ? "runtime/" : "generated/"))
          if (path ~ /^(symbolic|verify|traceability|report|app)\//)
            bad("a later stage or symbolic/ in " (under_runtime ? "runtime/" : "generated/"))
        }
        if (under_generated && !(path in is_std) && !(delim == "\"" && path ~ /^generated\//))
          bad("generated/ includes only standard C++ headers and \"etalon/generated/...\"")
        if (under_flight) {
          if (path ~ /^runtime\/(simulation|design)\//) bad("runtime/flight/ includes " path)
          if (path ~ /^boost\//) bad("Boost" (path ~ /^boost\/numeric\/odeint/ ? ".Odeint" : "") \
                                     " in runtime/flight/ (Eigen only)")
        }
        if (under_design && path ~ /^runtime\/simulation\//) bad("runtime/design/ includes runtime/simulation/")
        if (under_simulation && path ~ /^runtime\/design\//) bad("runtime/simulation/ includes runtime/design/")
        if (under_symbolic && path ~ /^(runtime|generated|verify|traceability|report|app)\//)
          bad("symbolic/ includes a later stage")
        if (under_traceability && path ~ /^(runtime|generated|verify|report|app)\//)
          bad("traceability/ includes a stage other than symbolic/")
        if (under_verify && path ~ /^(report|app)\//) bad("verify/ includes report/ or app/")
        if (under_report && path ~ /^app\//) bad("report/ includes app/ (the command sits on the report)")
        if (under_python) {
          if (path ~ /^(ginac|cln)\// || path ~ /^Simbody\.h$/ || path ~ /^simbody\// || path ~ /^SimTK/ || path ~ /^mujoco\//)
            bad("GiNaC, Simbody or MuJoCo in python/ (the package binds the runtime only)")
          if (path ~ /^(symbolic|verify|traceability|report|app)\//) bad("python/ includes " path " (the runtime only)")
        }
      }
    ' "$file"
  done)
files=$(sources | wc -l)
if [ -n "$report" ]; then
  printf '%s\n' "$report"
  echo "layering: $(printf '%s\n' "$report" | wc -l) violation(s) under $root"
  exit 1
fi
echo "layering: no violation in $files files under $root"
