#include "etalon/runtime/campaign/exact_percentiles.hpp"

#include "etalon/runtime/campaign/law_tally.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

std::uint64_t nearest_rank(double percent, std::uint64_t n) {
  const double rank = std::ceil(percent / 100 * static_cast<double>(n) - 1e-9);
  return static_cast<std::uint64_t>(std::clamp(rank, 1.0, static_cast<double>(n)));
}

std::vector<Percentiles> exact_percentiles(const std::vector<std::uint64_t>& counts, const FigureScan& scan) {
  constexpr std::size_t levels = Percentiles::levels.size();
  constexpr int digit_bits = 16;
  constexpr std::size_t buckets = std::size_t{1} << digit_bits;
  struct Wanted {
    std::uint64_t prefix = 0;  // the key's bits fixed so far (the high ones)
    std::uint64_t rank = 0;    // 0-based rank among the values with that prefix
  };
  const std::size_t figures = counts.size();
  std::vector<Wanted> wanted(figures * levels);
  for (std::size_t f = 0; f < figures; ++f)
    for (std::size_t l = 0; l < levels; ++l)
      if (counts[f] > 0) wanted[f * levels + l].rank = nearest_rank(Percentiles::levels[l], counts[f]) - 1;
  std::vector<std::uint64_t> histogram(wanted.size() * buckets);
  for (int pass = 0; pass < 64 / digit_bits; ++pass) {
    const int fixed = pass * digit_bits;             // bits of the prefix
    const int shift = 64 - fixed - digit_bits;        // of this pass's digit
    std::fill(histogram.begin(), histogram.end(), 0);
    std::vector<std::uint64_t> seen(figures, 0);
    scan([&](std::size_t f, double value) {
      if (f >= figures) throw std::logic_error("exact_percentiles: figure " + std::to_string(f) + " of " + std::to_string(figures));
      ++seen[f];
      const std::uint64_t key = ordered_bits(value);
      const std::uint64_t prefix = fixed ? key >> (64 - fixed) : 0;
      const std::size_t digit = static_cast<std::size_t>((key >> shift) & (buckets - 1));
      for (std::size_t l = 0; l < levels; ++l)
        if (wanted[f * levels + l].prefix == prefix) ++histogram[(f * levels + l) * buckets + digit];
    });
    for (std::size_t f = 0; f < figures; ++f) {
      if (seen[f] != counts[f])
        throw std::logic_error("exact_percentiles: figure " + std::to_string(f) + " showed " + std::to_string(seen[f]) +
                               " values, expected " + std::to_string(counts[f]));
      if (!counts[f]) continue;
      for (std::size_t l = 0; l < levels; ++l) {
        Wanted& w = wanted[f * levels + l];
        const std::uint64_t* h = &histogram[(f * levels + l) * buckets];
        std::size_t digit = 0;
        while (w.rank >= h[digit]) w.rank -= h[digit++];
        w.prefix = (w.prefix << digit_bits) | digit;
      }
    }
  }
  std::vector<Percentiles> out(figures);
  for (std::size_t f = 0; f < figures; ++f) {
    out[f].count = counts[f];
    if (counts[f])
      for (std::size_t l = 0; l < levels; ++l) out[f].values[l] = from_ordered_bits(wanted[f * levels + l].prefix);
  }
  return out;
}

}  // namespace etalon
