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
    // Curves (issue 12): the row's shape, dim, nderiv, npoints; u as the spline rows' (sorted or
    // random over [0, nseg]); orders in separate interleaved arrays (out_stride = dim).
    curve,             // tmk_curve_eval_f32 (_f64) on a curve made once for the run, per point
    curve_create,      // tmk_curve_create_f32 (_f64) and destroy, per point (n = npoints; flags 0)
    curve_peer_coeffs, // peer: a plain loop over the same curve's float coefficients (peer_curve.cpp)
    curve_peer_user,   // peer: the loop a user writes without tmk (segment, centripetal tangents, Hermite)
    curve_stream,      // machine limit: a curve row's bytes streamed (u and coefficients in, outputs out)
    curve_stream_nt,   // ... with non-temporal stores
    // Arc length (issue 13), on the curve of the row's shape made with TMK_CURVE_ARC_LENGTH:
    arclen_u,           // tmk_curve_u_at_length_f32 (_f64): n arc lengths s over [0, length]
    arclen_sample,      // tmk_curve_sample_by_length_f32 (_f64): n points, value only
    arclen_at,          // tmk_curve_length_at_f32 (_f64): n u over [0, nseg], as the curve rows'
    arclen_create,      // tmk_curve_create_f32 (_f64) with TMK_CURVE_ARC_LENGTH, and destroy, per point
    arclen_peer_u,      // peer: the user's trapezoid tables and bisection (peer_arclen.c), u at length
    arclen_peer_sample, // ... and its evenly spaced sampling
    // Yardsticks (issue 14): plain intrinsics kernels of the same formulas (yardstick.cpp), built
    // for the row's isa (avx2 or avx512); interleaved rounds only.
    yard_general,     // weights by Horner, then the dot (the general kernel's 16 ops)
    yard_catmull_rom, // Catmull-Rom in coefficient form (12 FP ops)
    yard_batched,     // general, 4 channels sharing the weights (nch = 4)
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
    Shape shape = Shape::cr_centripetal; // curve rows
    size_t dim = 0;                       // curve rows: coordinates a point
    int nderiv = 0;                       // curve rows: derivative orders besides the value
    Layout layout = Layout::staggered;    // where the arrays sit (the 4 KiB aliasing rows)
    bool every_block = false;             // curve_stream rows: every segment's coefficients, not
                                          // only those of the segments the u visit

    // The row's name, from its own fields only: results are keyed by it.
    std::string name() const;
    bool is_tmk() const
    {
        return kind == Kind::direct || kind == Kind::direct_general || kind == Kind::batched ||
               kind == Kind::batched_general || kind == Kind::table || kind == Kind::kernel ||
               kind == Kind::kernel_general || kind == Kind::curve || kind == Kind::arclen_u ||
               kind == Kind::arclen_sample || kind == Kind::arclen_at || is_spline();
    }
    bool is_spline() const
    {
        return kind == Kind::spline_eval || kind == Kind::spline_batched || kind == Kind::spline_sample;
    }
    bool is_yard() const
    {
        return kind == Kind::yard_general || kind == Kind::yard_catmull_rom || kind == Kind::yard_batched;
    }
    // Every row of a curve (its shape, dim, orders and points in the name), arc length's included.
    bool is_curve() const
    {
        return kind == Kind::curve || kind == Kind::curve_create || kind == Kind::curve_peer_coeffs ||
               kind == Kind::curve_peer_user || kind == Kind::curve_stream || kind == Kind::curve_stream_nt ||
               is_arclen();
    }
    // The arc-length rows: no streaming or FMA limit describes a table search and a Newton step.
    bool is_arclen() const
    {
        return kind == Kind::arclen_u || kind == Kind::arclen_sample || kind == Kind::arclen_at || kind == Kind::arclen_create ||
               kind == Kind::arclen_peer_u || kind == Kind::arclen_peer_sample;
    }
    // Rows made and destroyed once a call (n = npoints, per point).
    bool is_create() const { return kind == Kind::curve_create || kind == Kind::arclen_create; }
    // Rows that run on one ISA's code, named by it: tmk's dispatched rows and the yardsticks.
    bool has_isa() const { return is_tmk() || is_yard(); }
    bool is_limit() const
    {
        return kind == Kind::fma_peak || kind == Kind::stream || kind == Kind::stream_nt || kind == Kind::curve_stream ||
               kind == Kind::curve_stream_nt;
    }
    // Rows the scalar reference at the same n is a yardstick for (not the curves: a curve point
    // is dim coordinates and up to three orders, no reference computes that).
    bool has_reference() const { return !is_limit() && !is_curve() && kind != Kind::reference; }
    bool has_channels() const
    {
        return kind == Kind::batched || kind == Kind::batched_general || kind == Kind::stream ||
               kind == Kind::stream_nt || kind == Kind::spline_batched || kind == Kind::yard_batched;
    }
    double elsize() const { return prec == Prec::f64 ? 8.0 : 4.0; }
    // Splines: Bezier chains share end points (step 3); the others advance one point a segment.
    size_t step() const { return basis == Basis::bezier ? 3 : 1; }
    size_t nseg() const
    {
        if (is_curve()) return shape_segments(shape, npoints);
        return npoints < 4 ? 0 : (npoints - 4) / step() + 1;
    }
    // Curves: floats a segment's coefficients take (4 rows of TMK_CURVE_PAD(dim)), and the
    // output elements of a call (nderiv + 1 orders of n points of dim).
    size_t curve_pad() const { return dim == 1 ? 1 : (dim + 3) / 4 * 4; }
    size_t curve_coefs() const { return nseg() * 4 * curve_pad(); }
    // The segments whose coefficient blocks an eval call reads: those its u fall in.
    size_t curve_blocks() const;
    // ... or, for a stream row streaming every block, all of them.
    size_t curve_read() const { return every_block ? nseg() : curve_blocks(); }
    size_t curve_outs() const { return n * dim * (size_t)(nderiv + 1); }
    double items() const { return (double)n * (double)nch; } // samples (channel-samples) per call
    // What one timed unit is: an item, or for fma_peak rows the lane-FMAs of one call.
    double units() const { return kind == Kind::fma_peak ? peak.lane_fmas(fma_peak_iters) : items(); }
    // Bytes a call reads and writes: t, four knot arrays and one output per channel; splines u,
    // the outputs and every control value once. Curves: u, the outputs, and the coefficient block
    // (4 rows of TMK_CURVE_PAD(dim) elements) of each segment some u falls in, once: what the eval
    // kernel reads (10^6 u over 10^6 segments visit 1 - 1/e of them; sorted u visits them in
    // order, skipping the others -- in gaps of a line or two, which the prefetchers fetch anyway,
    // so issue 12's target takes every block's stream, targets.cpp); the user's loop reads the
    // points instead, create the points
    // and writes both coefficient copies.
    double bytes() const
    {
        const double e = elsize(), nn = (double)n, c = (double)nch, p = (double)npoints;
        switch (kind) {
        case Kind::spline_eval:
        case Kind::spline_batched: return e * (nn * (1 + c) + p * c);
        case Kind::spline_sample: return e * (nn + p);
        case Kind::curve:
        case Kind::curve_peer_coeffs:
        case Kind::curve_stream:
        case Kind::curve_stream_nt: return e * (nn + (double)curve_outs() + (double)(curve_read() * 4 * curve_pad()));
        case Kind::curve_peer_user: return e * (nn + (double)curve_outs() + p * (double)dim);
        case Kind::curve_create: return e * p * (double)dim + 12.0 * (double)curve_coefs();
        default: return e * nn * (1 + 5 * c);
        }
    }
    // The streaming-limit row that moves the same bytes, and what its ns per item is worth per
    // item of this row: the same row shape for float (factor 1), twice the floats for double;
    // a curve's own stream of u, coefficients and outputs; for splines and the user's curve loop
    // the one-channel stream of the same total bytes.
    Row stream_equivalent(double &factor) const
    {
        Row s{Kind::stream};
        if (kind == Kind::curve || kind == Kind::curve_peer_coeffs) {
            // f64: the float stream of the same shape, at twice its time (every array doubles).
            s = *this;
            s.kind = Kind::curve_stream, s.isa = TMK_ISA_SCALAR, s.sorted = false, s.prec = Prec::f32;
            factor = elsize() / 4;
            return s;
        }
        if (is_spline() || kind == Kind::curve_peer_user) {
            s.n = (size_t)std::ceil(bytes() / 24.0);
            factor = (double)s.n / items();
        } else {
            s.n = n * (size_t)(elsize() / 4);
            s.nch = nch;
            factor = elsize() / 4;
        }
        return s;
    }
    // The non-temporal twin of a stream limit row.
    Row nontemporal() const
    {
        Row s = *this;
        s.kind = kind == Kind::curve_stream ? Kind::curve_stream_nt : Kind::stream_nt;
        return s;
    }
};

// A row of the given shape; the fields a kind does not use stay at their defaults.
Row mk(Kind k, size_t n, tmk_isa isa = TMK_ISA_SCALAR, size_t nch = 1, size_t entries = 0,
       Basis b = Basis::catmull_rom, Prec p = Prec::f32);
// A curve row (Kind::curve*, Kind::arclen*): the curve's shape, dim and points, the orders and
// parameters of the call (curve_create, arclen_create: n = npoints, per point).
Row mk_curve(Kind k, Shape sh, size_t dim, int nderiv, size_t npoints, size_t n, bool sorted = true,
             tmk_isa isa = TMK_ISA_SCALAR, Prec p = Prec::f32);
// The curve rows' two cases (issue 12): 10^3 points and 10^4 parameters (cache-resident), and
// 10^6 of each (memory).
constexpr size_t curve_points = 1000, curve_n = 10000, curve_big = 1000000;
// What the curve rows at curve_n are compared with: tmk_spline_eval_batched_f32, uniform
// Catmull-Rom, 3 channels (one array each) over curve_points values, on the same sorted u.
Row curve_spline_row(tmk_isa isa);
// The limit row of one FMA peak.
Row fma_row(const FmaPeak &p);

// The rows a row is compared with: the scalar reference at its n and precision (splines: the
// reference per sample at the same n), and for spline rows the direct SoA call at the same n
// (spline_sample: at n = segments * per_segment, as issue 6 states its target).
Row reference_of(const Row &r);
Row direct_of_spline(const Row &r);

} // namespace tb
#endif
