// config.hpp -- what the command line chose: main.cpp fills it, the row families and every report section read it.
#ifndef TMK_BENCH_CONFIG_HPP
#define TMK_BENCH_CONFIG_HPP
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>
#include "tmk.h"

namespace tb {

struct Config {
    std::vector<tmk_isa> isas;       // tmk ISAs to time (available ones only)
    std::vector<size_t> sizes;       // n for every strategy
    std::vector<size_t> nchannels;   // batched channel counts
    std::vector<size_t> entries;     // table sizes
    std::vector<size_t> f64_sizes;   // n for the float64 rows (full: every ISA, else direct at the best)
    std::vector<size_t> f64_channels = {1, 4}, f64_entries = {1000, 65536};
    size_t accuracy_samples = (size_t)1 << 20;
    double max_bytes = 3.5 * (1ull << 30); // rows whose arrays exceed this are left out
    bool full = false;
    std::string min_time = "default", repetitions = "1"; // as passed to google-benchmark
    std::string report_out;                                // the report's JSON, "" for none
    int rounds = 31;           // interleaved rounds of the basis-aware comparison (0: none)
    double round_ms = 2;       // CPU time of one variant's batch of calls in a round
    std::vector<tmk_isa> contest_isas; // ISAs of the interleaved comparison
    std::vector<size_t> matrix_sizes;  // every n some strategy row was registered at
    std::vector<std::string> families; // row families to time (matrix.hpp's names; empty: all)
    // The best of isas, as tmk's dispatcher ranks them: tmk_isa orders each architecture's ISAs
    // narrowest first.
    tmk_isa best() const { return isas.empty() ? TMK_ISA_SCALAR : *std::max_element(isas.begin(), isas.end()); }
    // The ISAs the intrinsics yardsticks (bench/yardstick.cpp, issue 14) are built for and that
    // this run times: avx2 and avx512, where selected (and so available).
    std::vector<tmk_isa> yard_isas() const
    {
        std::vector<tmk_isa> v;
#ifdef TMK_BENCH_HAVE_YARD
        for (tmk_isa i : {TMK_ISA_AVX2, TMK_ISA_AVX512})
            if (std::find(isas.begin(), isas.end(), i) != isas.end()) v.push_back(i);
#endif
        return v;
    }
};

} // namespace tb
#endif
