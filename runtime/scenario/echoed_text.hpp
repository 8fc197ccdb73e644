#pragma once
// Values echoed on the terminal and in messages (a scenario's description, a bad value, a path):
// one rendering for all of them, so a hostile value can neither drive the terminal (control
// characters, bidirectional overrides, bytes that are not UTF-8 are escaped) nor flood it (long
// values are elided) nor crash the message (a JSON value is rendered to a bounded depth, never
// recursively in full).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace etalon {

inline constexpr std::size_t kEchoChars = 80;    // a value in a message
inline constexpr std::size_t kEchoPathChars = 240;  // a path in a message
inline constexpr std::size_t kDescriptionChars = 200;  // a scenario's description on the terminal
inline constexpr int kEchoDepth = 3;             // JSON levels shown; deeper ones as [...] / {...}

// `text` for a terminal: C0 and C1 control characters and DEL as \n, \t, \r, \xNN or \u00NN;
// bidirectional controls (U+200E, U+200F, U+202A-U+202E, U+2066-U+2069) and U+2028, U+2029 as
// \uXXXX; every byte that is not part of well-formed UTF-8 as \xNN; a backslash as \\. Beyond
// max_chars characters (of the escaped text) it is cut and "... (N bytes)" appended, N the size
// of `text`.
std::string terminal_text(std::string_view text, std::size_t max_chars = kEchoChars);

// A JSON value as a message shows it: compact JSON, strings escaped as terminal_text, containers
// deeper than kEchoDepth as [...] / {...}, and the whole cut after max_chars characters with
// "...". Bounded work and recursion whatever the value's size and depth; never throws.
std::string echo_json(const nlohmann::json& value, std::size_t max_chars = kEchoChars);

}  // namespace etalon
