#pragma once
// The report's directory, checked before any work: the page, its plots and its data replace a
// directory DIR whole (the caller builds them aside and renames them into DIR's place; the etalon
// command: app/verbs/report_publish.hpp), so DIR may hold nothing but an earlier report.
//
// A report directory holds a manifest, DIR/.etalon-manifest, written last: every directory and
// regular file of the report with its size and FNV-1a hash. An existing DIR is replaced only when
// it is empty or its content is exactly what its manifest lists (files the report wrote, unchanged
// since): a file of the user's anywhere in it (DIR/data/notes.txt), a changed file, a symbolic link
// or a directory without a manifest is refused by name, so the replacement never deletes anything
// but an earlier report.
#include <filesystem>
#include <string>
#include <vector>

namespace etalon::report {

// The manifest's name in DIR.
inline constexpr const char* report_manifest = ".etalon-manifest";

// DIR made absolute and normalized, checked before any work: not the root, not an existing
// non-directory, an existing directory only if it is empty or an earlier report whose content is
// exactly its manifest's, neither equal to nor containing any of `inputs` (the run's files and
// directories). std::invalid_argument naming DIR (and the input, the first foreign or changed
// file) otherwise.
std::filesystem::path checked_report_dir(const std::string& dir, const std::vector<std::string>& inputs);

// An existing, non-empty directory `p` checked to be an earlier report whose content is exactly
// its manifest's; std::invalid_argument beginning with `named` ("report directory 'DIR'") naming
// the first foreign or changed file otherwise.
void check_earlier_report(const std::filesystem::path& p, const std::string& named);

// Writes the manifest of `dir`'s content (the report written there), DIR/.etalon-manifest;
// std::runtime_error if an entry cannot be listed or the manifest cannot be written.
void write_manifest(const std::filesystem::path& dir);

}  // namespace etalon::report
