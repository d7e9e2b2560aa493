// rows.hpp -- the benchmark matrix: one Row per google-benchmark row, the run's configuration, results.
#ifndef TMK_BENCH_ROWS_HPP
#define TMK_BENCH_ROWS_HPP
#include <cmath>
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
    reference, // tmk_eval_reference_f32 (_f64)
    direct,    // tmk_eval_f32 (_f64)
    direct_general, // tmk_eval_f32 with tmk_specialize(0): the general kernel on the same inputs
    batched,        // tmk_eval_batched_f32 (_f64), nch channels, timed per channel-sample
    batched_general, // the same with tmk_specialize(0)
    table,          // tmk_eval_lut_f32 (_f64) on a table of `entries` rows
    spline_eval,    // tmk_spline_eval_f32 (_f64): n parameters u over npoints control values
    spline_batched, // tmk_spline_eval_batched_f32 (_f64), nch channels, per channel-sample
    spline_sample,  // tmk_spline_sample_f32 (_f64): n = nseg * per_segment + 1 outputs
    kernel,         // diagnostic, interleaved rounds only: the kernel of the basis's kind called
                    // straight from the ISA's table, no argument checks, no recognition
    kernel_general, // ... the general kernel likewise
    naive_native,   // peers: the literal formula as a loop, -O3 -march=native
    naive_baseline, // ... -O3 for the architecture's baseline
    glm,            // glm::catmullRom on glm::vec1, -O3 -march=native, default contraction
};

struct Row {
    Kind kind;
    tmk_isa isa = TMK_ISA_SCALAR; // for every tmk row but the reference
    Basis basis = Basis::catmull_rom;
    size_t n = 0;       // samples (spline_eval: parameters; spline_sample: outputs)
    size_t nch = 1;     // channels (batched, spline_batched, and the stream limit matching them)
    size_t entries = 0; // table rows
    int peak = -1;      // index into the available FMA peaks (fma_peak rows)
    Prec prec = Prec::f32;
    size_t npoints = 0;     // spline rows: control values per channel
    bool sorted = false;    // spline_eval rows: u ascending, else in random order
    size_t per_segment = 0; // spline_sample rows

    std::string name() const;
    bool is_tmk() const
    {
        return kind == Kind::direct || kind == Kind::direct_general || kind == Kind::batched ||
               kind == Kind::batched_general || kind == Kind::table || kind == Kind::kernel ||
               kind == Kind::kernel_general || is_spline();
    }
    bool is_spline() const
    {
        return kind == Kind::spline_eval || kind == Kind::spline_batched || kind == Kind::spline_sample;
    }
    bool is_limit() const { return kind == Kind::fma_peak || kind == Kind::stream || kind == Kind::stream_nt; }
    bool has_channels() const
    {
        return kind == Kind::batched || kind == Kind::batched_general || kind == Kind::stream ||
               kind == Kind::stream_nt || kind == Kind::spline_batched;
    }
    double elsize() const { return prec == Prec::f64 ? 8.0 : 4.0; }
    // Splines: Bezier chains share end points (step 3); the others advance one point a segment.
    size_t step() const { return basis == Basis::bezier ? 3 : 1; }
    size_t nseg() const { return npoints < 4 ? 0 : (npoints - 4) / step() + 1; }
    double items() const { return (double)n * (double)nch; } // samples (channel-samples) per call
    // Bytes a call reads and writes: t, four knot arrays and one output per channel; splines u,
    // the outputs and every control value once.
    double bytes() const
    {
        const double e = elsize(), nn = (double)n, c = (double)nch, p = (double)npoints;
        switch (kind) {
        case Kind::spline_eval:
        case Kind::spline_batched: return e * (nn * (1 + c) + p * c);
        case Kind::spline_sample: return e * (nn + p);
        default: return e * nn * (1 + 5 * c);
        }
    }
    // The streaming-limit row that moves the same bytes, and what its ns per item is worth per
    // item of this row: the same row shape for float (factor 1), twice the floats for double, and
    // for splines the one-channel stream of the same total bytes.
    Row stream_equivalent(double &factor) const
    {
        Row s{Kind::stream};
        if (is_spline()) {
            s.n = (size_t)std::ceil(bytes() / 24.0);
            factor = (double)s.n / items();
        } else {
            s.n = n * (size_t)(elsize() / 4);
            s.nch = nch;
            factor = elsize() / 4;
        }
        return s;
    }
};

// The rows a row is compared with: the scalar reference at its n and precision (splines: the
// reference per sample at the same n), and for spline rows the direct SoA call at the same n
// (spline_sample: at n = segments * per_segment, as issue 6 states its target).
Row reference_of(const Row &r);
Row direct_of_spline(const Row &r);

const char *kind_name(Kind k);

// What the command line chose; main.cpp fills it, every report section reads it.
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
    tmk_isa best() const;              // the best of isas, as tmk's dispatcher ranks them
};

// The static model of each row: the kernel kind that serves it and its FMA-class operations per
// item, from the counted body.
struct Model {
    OpCounts reference, table, glm;
    std::map<tmk_kind, OpCounts> direct, spline;                   // by kind
    std::map<std::pair<tmk_kind, size_t>, OpCounts> batched, spline_batched; // by kind and channels
    std::map<size_t, OpCounts> sample;                            // by per_segment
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
    // The interleaved comparison: ns per item of each round, by row name (apart from the rows'
    // own google-benchmark values).
    std::map<std::string, std::vector<double>> rounds;
    double median(const std::string &name) const; // NaN when not measured
    double lowest(const std::string &name) const;
    double highest(const std::string &name) const;
    double round_median(const std::string &name) const; // NaN when not measured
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
        s.kind = Kind::stream_nt;
        const double nt = factor * ns_of(s);
        if (nt < bound) bound = nt;
    }
    which = "bw";
    const int p = m.peak_for(r.isa);
    if (r.is_tmk() && p >= 0) {
        Row f{Kind::fma_peak};
        f.peak = p;
        // A double lane-FMA takes the width of two float lanes.
        const double fma_bound = m.fma_ops(r) * ns_of(f) * (r.elsize() / 4);
        if (fma_bound > bound) {
            bound = fma_bound;
            which = m.peaks[(size_t)p].name;
        }
    }
    return bound;
}

// The interleaved comparison (interleave.cpp): the variants of one contest timed in turn, round
// after round, into res.rounds; rows are the registered rows (the spline variants come from them).
std::vector<std::vector<Row>> contests(const Config &cfg, const std::vector<Row> &rows);
void run_interleaved(const Config &cfg, const Model &model, const std::vector<Row> &rows, Results &res);

void print_report(const Config &cfg, const Model &model, const std::vector<Row> &rows, const Results &res);

} // namespace tb
#endif
