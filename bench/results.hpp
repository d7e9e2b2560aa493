// results.hpp -- what the rows and the interleaved rounds measured, by row name, and their medians.
#ifndef TMK_BENCH_RESULTS_HPP
#define TMK_BENCH_RESULTS_HPP
#include <map>
#include <string>
#include <vector>

namespace tb {

// Per-repetition values the display reporter saw, by row name: ns per item, or lane-FMAs per ns
// for fma_peak rows.
struct Results {
    std::map<std::string, std::vector<double>> values;
    std::map<std::string, std::string> labels;
    std::map<std::string, double> medians; // when only aggregates were reported
    // Rows that did not run as rows (filtered out) but were measured as another row's reference
    // or limit: one value each, used where values has none.
    std::map<std::string, double> quick;
    // The interleaved comparison: ns per item of each round, by row name (apart from the rows'
    // own google-benchmark values).
    std::map<std::string, std::vector<double>> rounds;
    // Where the arrays of each row in the rounds start, modulo 4 KiB (hex: t, then each channel's
    // knots and output), for the aliasing section.
    std::map<std::string, std::string> offsets;
    double median(const std::string &name) const; // NaN when not measured
    double lowest(const std::string &name) const;
    double highest(const std::string &name) const;
    double round_median(const std::string &name) const; // NaN when not measured
};

} // namespace tb
#endif
