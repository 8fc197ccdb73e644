#pragma once
// The nearest-rank percentiles of figures too many to hold: exact, by radix selection over their
// values read again from where they are kept (a run table on disk, exact_percentiles needs only to
// be shown them again). Each pass fixes 16 more bits of each wanted order statistic (ordered_bits),
// so four passes give the values themselves, the same as sorting all of them; memory is one
// histogram of 2^16 counts per figure and level (512 KiB), whatever the number of values.
#include "etalon/runtime/campaign/campaign_summary.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace etalon {

// Shows every value once: visit(figure, value) for each value of each figure (any order).
using FigureVisit = std::function<void(std::size_t figure, double value)>;
using FigureScan = std::function<void(const FigureVisit& visit)>;

// The percentiles (Percentiles::levels) of `counts.size()` figures, counts[f] values of figure f,
// from four calls of `scan`. std::logic_error if a scan shows a different number of values.
std::vector<Percentiles> exact_percentiles(const std::vector<std::uint64_t>& counts, const FigureScan& scan);

// The nearest rank (1-based) of level `percent` among n values: ⌈percent/100 · n⌉, at least 1.
std::uint64_t nearest_rank(double percent, std::uint64_t n);

}  // namespace etalon
