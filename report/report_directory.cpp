#include "report/report_directory.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

namespace etalon::report {
namespace fs = std::filesystem;

namespace {
// `inner` is `outer` or below it (both absolute and normalized).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (o->empty()) continue;   // a trailing separator
    else if (i == inner.end() || *i != *o) return false;
  return true;
}

fs::path normalized(const std::string& p) {
  std::error_code ec;
  fs::path n = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) n = fs::absolute(p).lexically_normal();
  return n;
}

std::string shown_path(const std::string& path) { return "'" + terminal_text(path, kEchoPathChars) + "'"; }

// The manifest's line of a regular file: "f SIZE HASH PATH" (FNV-1a 64 of the bytes, hex), PATH
// relative to the report, generic form; "" if it cannot be read.
std::string file_line(const fs::path& file, const std::string& relative) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::uint64_t hash = 14695981039346656037ull, size = 0;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    const std::streamsize n = in.gcount();
    for (std::streamsize k = 0; k < n; ++k) hash = (hash ^ static_cast<unsigned char>(buf[k])) * 1099511628211ull;
    size += static_cast<std::uint64_t>(n);
    if (!in) break;
  }
  if (in.bad()) return "";
  char head[64];
  std::snprintf(head, sizeof head, "f %" PRIu64 " %016" PRIx64 " ", size, hash);
  return head + relative;
}

// The manifest of `root`'s content, path -> line ("d PATH" for a directory); the manifest itself
// left out. An entry that is neither a directory nor a regular file gets the line "? PATH" (never
// a manifest's).
std::map<std::string, std::string> content_of(const fs::path& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec);
  if (ec) throw std::invalid_argument("report directory " + shown_path(root.string()) + " cannot be read: " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(root).generic_string();
    if (rel == report_manifest) continue;
    const fs::file_status st = it->symlink_status(ec);
    if (fs::is_directory(st)) out[rel] = "d " + rel;
    else if (fs::is_regular_file(st)) out[rel] = file_line(it->path(), rel);
    else out[rel] = "? " + rel;
    if (out[rel].empty()) out[rel] = "? " + rel;
  }
  if (ec) throw std::invalid_argument("report directory " + shown_path(root.string()) + " cannot be read: " + ec.message());
  return out;
}

constexpr const char* kManifestHead = "etalon report manifest 1";

}  // namespace

void check_earlier_report(const fs::path& p, const std::string& named) {
  std::map<std::string, std::string> listed;
  std::ifstream in(p / report_manifest, std::ios::binary);
  std::string line;
  const bool has_manifest = in && std::getline(in, line) && line == kManifestHead;
  if (has_manifest)
    while (std::getline(in, line)) {   // "d PATH" or "f SIZE HASH PATH"
      std::size_t at = std::string::npos;
      if (line.rfind("d ", 0) == 0) at = 2;
      else if (line.rfind("f ", 0) == 0)
        if (const std::size_t size_end = line.find(' ', 2); size_end != std::string::npos)
          if (const std::size_t hash_end = line.find(' ', size_end + 1); hash_end != std::string::npos) at = hash_end + 1;
      if (at == std::string::npos || at >= line.size())
        throw std::invalid_argument(named + ": its manifest " + report_manifest + " is malformed");
      listed[line.substr(at)] = line;
    }
  for (const auto& [rel, have] : content_of(p)) {
    const std::string what = named + " holds " + shown_path(rel);
    if (!has_manifest)
      throw std::invalid_argument(what + " and no manifest " + report_manifest +
                                  " of an etalon report (the report replaces the directory whole): choose a new or "
                                  "empty directory");
    const auto l = listed.find(rel);
    if (l == listed.end())
      throw std::invalid_argument(what + ", which the earlier report did not write (not in its manifest " +
                                  report_manifest + "; the report replaces the directory whole): move it away or "
                                  "choose a new or empty directory");
    if (l->second != have)
      throw std::invalid_argument(what + ", which was changed since the earlier report wrote it (its manifest " +
                                  report_manifest + "; the report replaces the directory whole): move it away or "
                                  "choose a new or empty directory");
  }
}

fs::path checked_report_dir(const std::string& dir, const std::vector<std::string>& inputs) {
  if (dir.empty()) throw std::invalid_argument("report directory '' is empty");
  const fs::path p = normalized(dir);
  const std::string named = "report directory " + shown_path(dir);
  if (!p.has_filename() || p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw std::invalid_argument(named + " names no directory of its own (" + p.string() + ")");
  for (const std::string& input : inputs)
    if (within(normalized(input), p))
      throw std::invalid_argument(named + " is or contains the input " + shown_path(input) +
                                  " (the report replaces the directory whole): write it elsewhere");
  std::error_code ec;
  const fs::file_status s = fs::status(p, ec);
  if (fs::exists(s) && !fs::is_directory(s)) throw std::invalid_argument(named + " exists and is not a directory");
  if (fs::is_directory(s)) check_earlier_report(p, named);
  return p;
}

void write_manifest(const fs::path& dir) {
  std::ostringstream manifest;
  manifest << kManifestHead << '\n';
  for (const auto& [rel, line] : content_of(dir)) {
    if (line.rfind("? ", 0) == 0) throw std::runtime_error("report: " + shown_path(rel) + " cannot be listed in the manifest");
    manifest << line << '\n';
  }
  std::ofstream out(dir / report_manifest, std::ios::binary);
  out << manifest.str();
  out.close();
  if (!out) throw std::runtime_error("cannot write " + shown_path((dir / report_manifest).string()));
}

}  // namespace etalon::report
