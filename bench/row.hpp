// row.hpp -- one google-benchmark row: what it calls, its name, its bytes, and the rows it is compared with.
#ifndef TMK_BENCH_ROW_HPP
#define TMK_BENCH_ROW_HPP
#include <cmath>
#include <cstddef>
#include <string>
#include "common.hpp"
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

const char *kind_name(Kind k);

// Iterations of an fma_peak row's loop per call.
constexpr long fma_peak_iters = 1 << 12;

struct Row {
    Kind kind;
    tmk_isa isa = TMK_ISA_SCALAR; // for every tmk row but the reference
    Basis basis = Basis::catmull_rom;
    size_t n = 0;       // samples (spline_eval: parameters; spline_sample: outputs)
    size_t nch = 1;     // channels (batched, spline_batched, and the stream limit matching them)
    size_t entries = 0; // table rows
    FmaPeak peak{};     // fma_peak rows: the loop they time, whose name they go by
    Prec prec = Prec::f32;
    size_t npoints = 0;     // spline rows: control values per channel
    bool sorted = false;    // spline_eval rows: u ascending, else in random order
    size_t per_segment = 0; // spline_sample rows

    // The row's name, from its own fields only: results are keyed by it.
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
    // What one timed unit is: an item, or for fma_peak rows the lane-FMAs of one call.
    double units() const { return kind == Kind::fma_peak ? peak.lane_fmas(fma_peak_iters) : items(); }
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

// A row of the given shape; the fields a kind does not use stay at their defaults.
Row mk(Kind k, size_t n, tmk_isa isa = TMK_ISA_SCALAR, size_t nch = 1, size_t entries = 0,
       Basis b = Basis::catmull_rom, Prec p = Prec::f32);
// The limit row of one FMA peak.
Row fma_row(const FmaPeak &p);

// The rows a row is compared with: the scalar reference at its n and precision (splines: the
// reference per sample at the same n), and for spline rows the direct SoA call at the same n
// (spline_sample: at n = segments * per_segment, as issue 6 states its target).
Row reference_of(const Row &r);
Row direct_of_spline(const Row &r);

} // namespace tb
#endif
