// rows.hpp -- the benchmark matrix: one Row per google-benchmark row, the run's configuration, results.
#ifndef TMK_BENCH_ROWS_HPP
#define TMK_BENCH_ROWS_HPP
#include <cstddef>
#include <map>
#include <string>
#include <vector>
#include "common.hpp"
#include "counts.hpp"
#include "limits.hpp"

namespace tb {

enum class Kind {
    fma_peak,  // machine limit: register-only FMA loop of one vector width
    stream,    // machine limit: the row's bytes streamed with ordinary stores
    stream_nt, // ... with non-temporal stores
    reference, // tmk_eval_reference_f32
    direct,    // tmk_eval_f32
    direct_general, // tmk_eval_f32 with tmk_specialize(0): the general kernel on the same inputs
    batched,        // tmk_eval_batched_f32, nch channels, timed per channel-sample
    table,          // tmk_eval_lut_f32 on a table of `entries` rows
    naive_native,   // peers: the literal formula as a loop, -O3 -march=native
    naive_baseline, // ... -O3 for the architecture's baseline
    glm,            // glm::catmullRom on glm::vec1, -O3 -march=native, default contraction
};

struct Row {
    Kind kind;
    tmk_isa isa = TMK_ISA_SCALAR; // for direct, batched, table
    Basis basis = Basis::catmull_rom;
    size_t n = 0;
    size_t nch = 1;     // channels (batched, and the stream limit matching it)
    size_t entries = 0; // table rows
    int peak = -1;      // index into the available FMA peaks (fma_peak rows)

    std::string name() const;
    bool is_tmk() const
    {
        return kind == Kind::direct || kind == Kind::direct_general || kind == Kind::batched || kind == Kind::table;
    }
    bool is_limit() const { return kind == Kind::fma_peak || kind == Kind::stream || kind == Kind::stream_nt; }
    double items() const { return (double)n * (double)nch; } // samples (channel-samples) per call
    // Bytes a call reads and writes: t, four knot arrays and one output per channel.
    double bytes() const { return 4.0 * (double)n * (double)(1 + 5 * nch); }
};

const char *kind_name(Kind k);

// What the command line chose; main.cpp fills it, every report section reads it.
struct Config {
    std::vector<tmk_isa> isas;       // tmk ISAs to time (available ones only)
    std::vector<size_t> sizes;       // n for every strategy
    std::vector<size_t> nchannels;   // batched channel counts
    std::vector<size_t> entries;     // table sizes
    size_t accuracy_samples = (size_t)1 << 20;
    double max_bytes = 3.5 * (1ull << 30); // rows whose arrays exceed this are left out
    bool full = false;
    std::string min_time = "default", repetitions = "1"; // as passed to google-benchmark
    std::string report_out;                                // the report's JSON, "" for none
};

// The static model of each row: the kernel kind that serves it and its FMA-class operations per
// item, from the counted body.
struct Model {
    OpCounts reference, table, glm;
    std::map<tmk_kind, OpCounts> direct;                          // by kind
    std::map<std::pair<tmk_kind, size_t>, OpCounts> batched;      // by kind and channel count
    std::vector<FmaPeak> peaks;
    tmk_kind kind_of(const Row &r) const; // as the library picks it for r's call
    double fma_ops(const Row &r) const;
    // The FMA peak that bounds r's ISA: its own vector width, or the widest the machine has for
    // ISAs without FMA (scalar, sse2: what the machine could do). -1: none measured.
    int peak_for(tmk_isa isa) const;
};

// Per-repetition values the display reporter saw, by row name: ns per item, or lane-FMAs per ns
// for fma_peak rows.
struct Results {
    std::map<std::string, std::vector<double>> values;
    std::map<std::string, std::string> labels;
    std::map<std::string, double> medians; // when only aggregates were reported
    // Rows that did not run as rows (filtered out) but were measured as another row's reference
    // or limit: one value each, used where values has none.
    std::map<std::string, double> quick;
    double median(const std::string &name) const; // NaN when not measured
    double lowest(const std::string &name) const;
    double highest(const std::string &name) const;
};

// Roofline: a row can go no faster than its bytes at the streaming speed measured for the same
// bytes (the better of ordinary and non-temporal stores), nor than its FMA-class operations at
// the FMA peak of its vector width. ns_of(row) gives a limit row's ns per item (for an fma_peak
// row: ns per lane-FMA). Returns the binding bound in ns per item and names it in which ("bw" or
// the peak's name).
template <class NsOf> double roofline_ns(const Model &m, const Row &r, NsOf ns_of, std::string &which)
{
    Row s{Kind::stream};
    s.n = r.n;
    s.nch = r.nch;
    double bound = ns_of(s);
    if (stream_nontemporal_supported()) {
        s.kind = Kind::stream_nt;
        const double nt = ns_of(s);
        if (nt < bound) bound = nt;
    }
    which = "bw";
    const int p = m.peak_for(r.isa);
    if (r.is_tmk() && p >= 0) {
        Row f{Kind::fma_peak};
        f.peak = p;
        const double fma_bound = m.fma_ops(r) * ns_of(f);
        if (fma_bound > bound) {
            bound = fma_bound;
            which = m.peaks[(size_t)p].name;
        }
    }
    return bound;
}

void print_report(const Config &cfg, const Model &model, const Results &res);

} // namespace tb
#endif
