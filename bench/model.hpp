// model.hpp -- the static model of the rows: the kernel kind serving each, its counted FMA work, and the roofline.
#ifndef TMK_BENCH_MODEL_HPP
#define TMK_BENCH_MODEL_HPP
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include "counts.hpp"
#include "limits.hpp"
#include "row.hpp"

namespace tb {

// The static model of each row: the kernel kind that serves it and its FMA-class operations per
// item, from the counted body.
struct Model {
    OpCounts reference, table, glm;
    std::map<tmk_kind, OpCounts> direct, spline;                   // by kind
    std::map<std::pair<tmk_kind, size_t>, OpCounts> batched, spline_batched; // by kind and channels
    std::map<size_t, OpCounts> sample;                            // by per_segment
    std::map<std::pair<size_t, int>, OpCounts> curve;              // by dim and nderiv
    std::vector<FmaPeak> peaks;
    tmk_kind kind_of(const Row &r) const; // as the library picks it for r's call
    double fma_ops(const Row &r) const;
    // The FMA peak that bounds r's ISA: its own vector width, or the widest the machine has for
    // ISAs without FMA (scalar, sse2: what the machine could do). -1: none measured.
    int peak_for(tmk_isa isa) const;
    // Counts what the rows' FMA bounds need (every kind; the channel counts and per_segment
    // values the rows use).
    void count_for(const std::vector<Row> &rows);
};

// Roofline: a row can go no faster than its bytes at the streaming speed measured for the same
// bytes (the better of ordinary and non-temporal stores), nor than its FMA-class operations at
// the FMA peak of its vector width. ns_of(row) gives a limit row's ns per item (for an fma_peak
// row: ns per lane-FMA). Returns the binding bound in ns per item and names it in which ("bw" or
// the peak's name).
template <class NsOf> double roofline_ns(const Model &m, const Row &r, NsOf ns_of, std::string &which)
{
    double factor = 1;
    Row s = r.stream_equivalent(factor);
    double bound = factor * ns_of(s);
    if (stream_nontemporal_supported()) {
        const double nt = factor * ns_of(s.nontemporal());
        if (nt < bound) bound = nt;
    }
    which = "bw";
    const int p = m.peak_for(r.isa);
    if (r.is_tmk() && p >= 0 && std::isfinite(m.fma_ops(r))) {
        const FmaPeak &peak = m.peaks[(size_t)p];
        // A double lane-FMA takes the width of two float lanes.
        const double fma_bound = m.fma_ops(r) * ns_of(fma_row(peak)) * (r.elsize() / 4);
        if (fma_bound > bound) {
            bound = fma_bound;
            which = peak.name;
        }
    }
    return bound;
}

} // namespace tb
#endif
