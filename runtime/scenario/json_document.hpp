#pragma once
// JSON documents as etalon reads them (scenario files, campaign files, an errata table): built by
// nlohmann's SAX parser, so a key that occurs twice in one object is refused instead of the last
// occurrence silently winning, with both places named. Iterative throughout (no recursion on the
// text's nesting), the nesting bounded.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace etalon {

inline constexpr int kMaxJsonDocumentDepth = 64;

// The document `text` holds. std::invalid_argument with the reason, positions as line and column
// (1-based, the column in bytes) of the text:
//   duplicate key "gyro.noise_rad_s" at line 9, column 5 (first at line 7, column 5)
//     (the key's full path, escaped and shortened as terminal_text does; the positions are those
//     of each occurrence's opening quote);
//   nests arrays and objects deeper than 64 levels (at line L, column C)  (the first bracket beyond);
//   is not valid JSON: <nlohmann's message, with its line and column>.
nlohmann::json parse_json_document(std::string_view text, int max_depth = kMaxJsonDocumentDepth);

// The file `path` read whole and parsed by parse_json_document: a regular file (not a directory,
// a device, a FIFO) of at most max_bytes. std::invalid_argument "'PATH': REASON" (PATH escaped).
nlohmann::json read_json_document(const std::string& path, std::uintmax_t max_bytes = std::uintmax_t{16} << 20);

}  // namespace etalon
