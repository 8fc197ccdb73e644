#pragma once
// Text for the report's page: HTML-escaped strings, formatted numbers, a caller's string made
// visible, ids and URLs.
#include <string>

namespace etalon::report {

// & < > " ' as HTML entities.
std::string html(const std::string& s);
// One number through a printf format ("%.4g").
std::string number(const char* format, double x);

// A caller's string (a path, a description) as visible text: valid UTF-8 kept, a control character
// or an invalid byte written as \n, \t, \r or \xNN (`keep_lines`: newlines and tabs kept).
std::string printable(const std::string& s, bool keep_lines = false);

// An id for HTML and file names: `prefix` and the letters, digits, '-' and '_' of `name`, each run
// of other bytes one '_', at most 48 of them. With an index in `prefix` it cannot collide.
std::string safe_id(const std::string& prefix, const std::string& name);

// A URL's path or fragment: every byte outside RFC 3986's unreserved set percent-encoded
// ('/' kept between segments when `path`).
std::string url(const std::string& s, bool path = false);

}  // namespace etalon::report
