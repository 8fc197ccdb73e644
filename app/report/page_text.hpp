#pragma once
// Text for the report's page: HTML-escaped strings and formatted numbers.
#include <string>

namespace etalon::app {

// & < > " ' as HTML entities.
std::string html(const std::string& s);
// One number through a printf format ("%.4g").
std::string number(const char* format, double x);

}  // namespace etalon::app
