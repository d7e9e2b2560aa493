// calls.hpp -- a row's inputs and its call, written once for the timed rows, their checks and the interleaved rounds.
#ifndef TMK_BENCH_CALLS_HPP
#define TMK_BENCH_CALLS_HPP
#include <benchmark/benchmark.h>
#include <time.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <vector>
#include "testing.h"
#include "curves.hpp"
#include "peer_curve.hpp"
#include "peers.hpp"
#include "row.hpp"
#include "yardstick.hpp"

namespace tb {

// The entry points of one element type, so that every call below is written once.
template <class S> struct Api;
template <> struct Api<float> {
    typedef tmk_knots_f32 Knots;
    static constexpr auto reference = tmk_eval_reference_f32;
    static constexpr auto eval = tmk_eval_f32;
    static constexpr auto batched = tmk_eval_batched_f32;
    static constexpr auto lut = tmk_eval_lut_f32;
    static constexpr auto spline_eval = tmk_spline_eval_f32;
    static constexpr auto spline_batched = tmk_spline_eval_batched_f32;
    static constexpr auto spline_sample = tmk_spline_sample_f32;
    static constexpr auto to_s = tmk_basis_round_f32;
    static constexpr auto curve_create = tmk_curve_create_f32;
    static constexpr auto curve_eval = tmk_curve_eval_f32;
    static constexpr auto curve_coefficients = tmk_curve_coefficients_f32;
    static constexpr auto u_at_length = tmk_curve_u_at_length_f32;
    static constexpr auto length_at = tmk_curve_length_at_f32;
    static constexpr auto sample_by_length = tmk_curve_sample_by_length_f32;
    static const tmk_kernels_f32_part *part(const tmk_kernels *k) { return k->f32; }
};
template <> struct Api<double> {
    typedef tmk_knots_f64 Knots;
    static constexpr auto reference = tmk_eval_reference_f64;
    static constexpr auto eval = tmk_eval_f64;
    static constexpr auto batched = tmk_eval_batched_f64;
    static constexpr auto lut = tmk_eval_lut_f64;
    static constexpr auto spline_eval = tmk_spline_eval_f64;
    static constexpr auto spline_batched = tmk_spline_eval_batched_f64;
    static constexpr auto spline_sample = tmk_spline_sample_f64;
    static constexpr auto to_s = tmk_basis_round_f64;
    static constexpr auto curve_create = tmk_curve_create_f64;
    static constexpr auto curve_eval = tmk_curve_eval_f64;
    static constexpr auto curve_coefficients = tmk_curve_coefficients_f64;
    static constexpr auto u_at_length = tmk_curve_u_at_length_f64;
    static constexpr auto length_at = tmk_curve_length_at_f64;
    static constexpr auto sample_by_length = tmk_curve_sample_by_length_f64;
    static const tmk_kernels_f64_part *part(const tmk_kernels *k) { return k->f64; }
};

// Calls f with a value of the row's element type, so generic code picks its instantiation.
template <class F> void by_prec(const Row &r, F &&f)
{
    if (r.prec == Prec::f64)
        f(0.0);
    else
        f(0.0f);
}

// ---- Inputs -------------------------------------------------------------------------------------

// The arrays of one (n, element type) at a time, 64-byte aligned (or in another Layout), inputs
// fixed random: rows run grouped by n, so peak memory is one group's arrays (at most 1 + 5 * 8 of
// them), not the whole matrix's. A row holds its arrays while it runs, so a dependency measured at
// another n (which switches the pool) cannot free them under it.
class Pool {
    size_t n_ = 0, es_ = 0;
    std::map<std::array<size_t, 5>, std::shared_ptr<Buffer>> bufs_;

    template <class S, class Fill>
    std::shared_ptr<Buffer> get(size_t n, std::array<size_t, 5> key, size_t len, size_t slot, Fill fill,
                                Layout layout = Layout::staggered)
    {
        if (n != n_ || sizeof(S) != es_) {
            bufs_.clear();
            n_ = n, es_ = sizeof(S);
        }
        key[4] = (size_t)layout;
        std::shared_ptr<Buffer> &b = bufs_[key];
        if (!b) {
            b = std::make_shared<Buffer>(len * sizeof(S), slot, layout);
            fill(b->get<S>(), len); // also touches every page before timing
        }
        return b;
    }

  public:
    // Input 0 is t in [0,1); input 1 + 4c + j is knot j of channel c, in [-1,1). The same values
    // in every layout.
    template <class S> std::shared_ptr<Buffer> input(size_t n, size_t idx, Layout layout = Layout::staggered)
    {
        return get<S>(
            n, {0, idx, 0, 0, 0}, n, idx,
            [idx](S *p, size_t len) {
                Rng r(1000 + idx);
                for (size_t i = 0; i < len; i++) p[i] = idx == 0 ? r.unit_as<S>() : r.sym_as<S>();
            },
            layout);
    }
    template <class S> std::shared_ptr<Buffer> output(size_t n, size_t c, Layout layout = Layout::staggered)
    {
        // Past the 33 inputs of 8 channels: 64 distinct offsets.
        return get<S>(n, {1, c, 0, 0, 0}, n, 40 + c, [](S *p, size_t len) { std::fill(p, p + len, S(0)); }, layout);
    }
    // Spline parameters: n values u in [0, nseg], random, or the same values sorted.
    template <class S> std::shared_ptr<Buffer> spline_u(size_t n, size_t nseg, bool sorted)
    {
        return get<S>(n, {2, nseg, sorted, 0, 0}, n, 60 + sorted, [nseg, sorted](S *p, size_t len) {
            spline_u_values(p, len, nseg);
            if (sorted) std::sort(p, p + len);
        });
    }
    // Arc lengths: the spline parameters' values scaled from [0, nseg] to [0, length].
    template <class S> std::shared_ptr<Buffer> arclen_s(size_t n, size_t nseg, double length, bool sorted)
    {
        return get<S>(n, {5, nseg, sorted, 0, 0}, n, 62 + sorted, [nseg, length, sorted](S *p, size_t len) {
            spline_u_values(p, len, nseg);
            if (sorted) std::sort(p, p + len);
            for (size_t i = 0; i < len; i++) p[i] = (S)((double)p[i] * length / (double)nseg);
        });
    }
    // Control values of channel c, in [-1,1).
    template <class S> std::shared_ptr<Buffer> points(size_t n, size_t npoints, size_t c)
    {
        return get<S>(n, {3, npoints, c, 0, 0}, npoints, 50 + c, [c](S *p, size_t len) {
            Rng r(2000 + c);
            for (size_t i = 0; i < len; i++) p[i] = r.sym_as<S>();
        });
    }
    // A curve call's output of order o: len elements (n points of dim).
    template <class S> std::shared_ptr<Buffer> curve_out(size_t n, size_t len, int o)
    {
        return get<S>(n, {4, len, (size_t)o, 0, 0}, len, 56 + (size_t)o, [](S *p, size_t l) { std::fill(p, p + l, S(0)); });
    }
    void clear() { bufs_.clear(), n_ = 0; }
};

// The lookup tables the table rows call, by basis and entries, made on first use and kept for
// the whole run.
class Luts {
    std::map<std::pair<int, size_t>, tmk_lut *> luts_;

  public:
    Luts() = default;
    Luts(const Luts &) = delete;
    Luts &operator=(const Luts &) = delete;
    ~Luts()
    {
        for (auto &l : luts_) tmk_lut_destroy(l.second);
    }
    const tmk_lut *get(Basis b, size_t entries)
    {
        tmk_lut *&l = luts_[{(int)b, entries}];
        if (!l) {
            const tmk_basis m = basis_of(b);
            if (tmk_lut_create(&m, entries, &l) != TMK_OK) {
                std::fprintf(stderr, "tmk_bench: tmk_lut_create(%zu entries) failed\n", entries);
                std::exit(2);
            }
        }
        return l;
    }
};

// What the rows and the interleaved rounds share while they run: main owns one for the whole
// run and passes it to whatever makes a row's inputs or checks a row.
struct Session {
    Pool pool;
    Luts luts;
    Curves curves;
    std::set<std::string> checked; // rows whose outputs were checked (once a run each)
};

// One row's arrays: t and the knots (or u and the control values), and the outputs.
template <class S> struct Io {
    const S *t = nullptr; // t, or the spline's u
    std::vector<typename Api<S>::Knots> ch;
    std::vector<const S *> pts; // spline control values, one array per channel
    std::vector<S *> out;
    const tmk_lut *lut = nullptr; // table rows
    // Curve rows: the curve, its points (interleaved) and its coefficients in S (the peer's and
    // the stream limit's input); out holds one array a derivative order.
    const tmk_curve *curve = nullptr;
    const S *cpts = nullptr, *coef = nullptr;
    size_t pad = 0;
    const peer_arclen *peer = nullptr; // the arc-length peer rows' tables
    std::vector<std::shared_ptr<Buffer>> keep;
};

template <class S> Io<S> io_for(Session &session, const Row &r)
{
    Io<S> io;
    if (r.kind == Kind::fma_peak) return io;
    auto hold = [&](std::shared_ptr<Buffer> b) {
        io.keep.push_back(b);
        return b->get<S>();
    };
    if (r.is_arclen()) {
        // The curve with its arc-length tables; t holds the arc lengths (u_at_length rows) or u
        // (length_at, as the curve rows'), out one array: u, s, or the sampled points.
        const CurveEntry<S> &e = session.curves.get<S>(r.shape, r.dim, r.npoints, TMK_CURVE_ARC_LENGTH);
        io.curve = e.curve, io.cpts = e.points.data();
        if (r.kind == Kind::arclen_create) return io;
        if (r.kind == Kind::arclen_peer_u || r.kind == Kind::arclen_peer_sample)
            io.peer = session.curves.peer(r.shape, r.dim, r.npoints);
        const bool sampling = r.kind == Kind::arclen_sample || r.kind == Kind::arclen_peer_sample;
        if (r.kind == Kind::arclen_at) io.t = hold(session.pool.spline_u<S>(r.n, r.nseg(), r.sorted));
        else if (!sampling) io.t = hold(session.pool.arclen_s<S>(r.n, r.nseg(), tmk_curve_length(e.curve), r.sorted));
        io.out.push_back(hold(session.pool.curve_out<S>(r.n, sampling ? r.n * r.dim : r.n, 0)));
        return io;
    }
    if (r.is_curve()) {
        const CurveEntry<S> &e = session.curves.get<S>(r.shape, r.dim, r.npoints);
        io.curve = e.curve, io.cpts = e.points.data();
        io.coef = Api<S>::curve_coefficients(e.curve, &io.pad);
        if (r.kind == Kind::curve_create) return io;
        io.t = hold(session.pool.spline_u<S>(r.n, r.nseg(), r.sorted));
        const int orders = r.kind == Kind::curve || r.is_limit() ? r.nderiv + 1 : 1;
        for (int o = 0; o < orders; o++) io.out.push_back(hold(session.pool.curve_out<S>(r.n, r.n * r.dim, o)));
        return io;
    }
    if (r.is_spline()) {
        if (r.kind != Kind::spline_sample) io.t = hold(session.pool.spline_u<S>(r.n, r.nseg(), r.sorted));
        for (size_t c = 0; c < r.nch; c++) {
            io.pts.push_back(hold(session.pool.points<S>(r.n, r.npoints, c)));
            io.out.push_back(hold(session.pool.output<S>(r.n, c)));
        }
        return io;
    }
    // t, then each channel's knots and output: the order a user allocates them in (malloc layout).
    io.t = hold(session.pool.input<S>(r.n, 0, r.layout));
    for (size_t c = 0; c < r.nch; c++) {
        typename Api<S>::Knots k;
        for (int j = 0; j < 4; j++) k.k[j] = hold(session.pool.input<S>(r.n, 1 + 4 * c + (size_t)j, r.layout));
        io.ch.push_back(k);
        io.out.push_back(hold(session.pool.output<S>(r.n, c, r.layout)));
    }
    if (r.kind == Kind::table) io.lut = session.luts.get(r.basis, r.entries);
    return io;
}

// ---- Calls -------------------------------------------------------------------------------------

inline void expect_ok(tmk_status s, const Row &r)
{
    if (s == TMK_OK) return;
    std::fprintf(stderr, "tmk_bench: %s returned %s\n", r.name().c_str(), tmk_status_string(s));
    std::exit(2);
}

// CPU time of the process, the clock google-benchmark's rates use by default: on a shared
// machine it leaves out the time other jobs held the core.
inline double cpu_seconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// Builds row r's call (returning its tmk_status) and hands it to visit, so that the timed loop,
// the correctness check, a dependency's quick measurement and the interleaved rounds all run
// exactly the same code, inlined into each loop.
template <class S, class Visit> void with_call(const Row &r, const Io<S> &io, Visit &&visit)
{
    typedef Api<S> A;
    const tmk_basis m = basis_of(r.basis);
    const size_t n = r.n;
    const S *t = io.t;
    // The knots go by value from the Io's own copy in memory: holding them in a local let GCC
    // rebuild the 32-byte argument every call from 8-byte stores and reload it in 16-byte halves,
    // a store-forwarding stall (about 8 ns) in some instantiations of the timed loop and not in
    // others, which made n = 1 calls look 1.8x slower in one row than in the next.
    static const typename A::Knots none{};
    const typename A::Knots &k = io.ch.empty() ? none : io.ch[0];
    S *out = io.out.empty() ? nullptr : io.out[0];
    switch (r.kind) {
    case Kind::reference: visit([&] { return A::reference(&m, t, k, out, n); }); return;
    case Kind::direct: visit([&] { return A::eval(&m, t, k, out, n); }); return;
    case Kind::direct_general:
    case Kind::batched_general: {
        // The served call with specialisation off.
        Row served = r;
        served.kind = r.kind == Kind::direct_general ? Kind::direct : Kind::batched;
        const int was = tmk_specialize(0);
        with_call(served, io, visit);
        tmk_specialize(was);
        return;
    }
    case Kind::batched: {
        const size_t nch = r.nch;
        visit([&, nch] { return A::batched(&m, t, io.ch.data(), io.out.data(), nch, n); });
        return;
    }
    case Kind::table: {
        const tmk_lut *lut = io.lut;
        visit([&, lut] { return A::lut(lut, t, k, out, n); });
        return;
    }
    case Kind::kernel:
    case Kind::kernel_general: {
        // What the entry point adds is the difference to the direct rows.
        const tmk_kernels *kt = tmk_kernels_for(r.isa);
        const tmk_kind kind = r.kind == Kind::kernel ? tmk_basis_kind(&m) : TMK_KIND_GENERAL;
        S mf[16];
        A::to_s(&m, mf);
        const auto f = A::part(kt)->direct[kind];
        visit([&, f] {
            f(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
            return TMK_OK;
        });
        return;
    }
    case Kind::spline_eval: {
        const size_t step = r.step(), np = r.npoints;
        const S *p = io.pts[0];
        visit([&, step, np, p] { return A::spline_eval(&m, step, p, np, t, out, n); });
        return;
    }
    case Kind::spline_batched: {
        const size_t step = r.step(), np = r.npoints, nch = r.nch;
        visit([&, step, np, nch] { return A::spline_batched(&m, step, io.pts.data(), np, t, io.out.data(), nch, n); });
        return;
    }
    case Kind::spline_sample: {
        const size_t step = r.step(), np = r.npoints, ps = r.per_segment;
        const S *p = io.pts[0];
        visit([&, step, np, ps, p] { return A::spline_sample(&m, step, p, np, ps, out, n); });
        return;
    }
    case Kind::curve: {
        const tmk_curve *c = io.curve;
        const int nd = r.nderiv;
        const size_t dim = r.dim;
        S *const *outs = io.out.data();
        visit([&, c, nd, dim, outs] { return A::curve_eval(c, t, n, nd, outs, dim); });
        return;
    }
    case Kind::arclen_u: {
        const tmk_curve *c = io.curve;
        visit([&, c] { return A::u_at_length(c, t, out, n); });
        return;
    }
    case Kind::arclen_at: {
        const tmk_curve *c = io.curve;
        visit([&, c] { return A::length_at(c, t, out, n); });
        return;
    }
    case Kind::arclen_sample: {
        const tmk_curve *c = io.curve;
        const size_t dim = r.dim;
        S *const *outs = io.out.data();
        visit([&, c, dim, outs] { return A::sample_by_length(c, n, 0, outs, dim); });
        return;
    }
    case Kind::curve_create:
    case Kind::arclen_create: {
        // A curve made and destroyed: what a user pays to get one (one block allocated, freed).
        const tmk_curve_spec sp = spec_of(r.shape, r.dim, r.kind == Kind::arclen_create ? TMK_CURVE_ARC_LENGTH : 0);
        const S *p = io.cpts;
        const size_t np = r.npoints, dim = r.dim;
        visit([&, sp, p, np, dim] {
            tmk_curve *c = nullptr;
            const tmk_status st = A::curve_create(&sp, p, np, dim, &c);
            tmk_curve_destroy(c);
            return st;
        });
        return;
    }
    default: break;
    }
    // The limits and the peers exist in float only.
    if constexpr (std::is_same<S, float>::value) {
        float mf[16];
        tmk_basis_round_f32(&m, mf);
        switch (r.kind) {
        case Kind::fma_peak: {
            const FmaPeak p = r.peak;
            visit([p] {
                benchmark::DoNotOptimize(p.run(fma_peak_iters));
                return TMK_OK;
            });
            break;
        }
        case Kind::stream:
        case Kind::stream_nt: {
            const bool nt = r.kind == Kind::stream_nt;
            const size_t nch = r.nch;
            visit([&, nt, nch] {
                stream_channels(t, io.ch.data(), io.out.data(), nch, n, nt);
                return TMK_OK;
            });
            break;
        }
        case Kind::naive_native:
            visit([&] {
                tmk_peer_naive_native(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
                return TMK_OK;
            });
            break;
        case Kind::naive_baseline:
            visit([&] {
                tmk_peer_naive_baseline(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
                return TMK_OK;
            });
            break;
        case Kind::glm:
#ifdef TMK_BENCH_HAVE_GLM
            visit([&] {
                tmk_peer_glm(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
                return TMK_OK;
            });
#endif
            break;
        case Kind::curve_peer_coeffs: {
            const float *c = io.coef;
            const size_t pad = io.pad, nseg = r.nseg(), dim = r.dim;
            visit([&, c, pad, nseg, dim] {
                tmk_peer_curve_coeffs(c, pad, nseg, dim, t, n, out);
                return TMK_OK;
            });
            break;
        }
        case Kind::curve_peer_user: {
            const float *p = io.cpts;
            const size_t np = r.npoints, dim = r.dim;
            const float alpha = (float)spec_of(r.shape, r.dim).alpha;
            visit([&, p, np, dim, alpha] {
                tmk_peer_curve_user(p, np, dim, alpha, t, n, out);
                return TMK_OK;
            });
            break;
        }
        case Kind::arclen_peer_u: {
            const peer_arclen *p = io.peer;
            visit([&, p] {
                peer_arclen_u_at_length(p, t, out, n);
                return TMK_OK;
            });
            break;
        }
        case Kind::arclen_peer_sample: {
            const peer_arclen *p = io.peer;
            visit([&, p] {
                peer_arclen_sample(p, n, out);
                return TMK_OK;
            });
            break;
        }
        case Kind::curve_stream:
        case Kind::curve_stream_nt: {
            const bool nt = r.kind == Kind::curve_stream_nt;
            const float *in[2] = {t, io.coef};
            const size_t in_len[2] = {n, r.curve_read() * 4 * r.curve_pad()}, nout = io.out.size();
            size_t out_len[3];
            for (size_t o = 0; o < nout; o++) out_len[o] = n * r.dim;
            visit([&, nt, nout] {
                benchmark::DoNotOptimize(stream_arrays(in, in_len, 2, io.out.data(), out_len, nout, nt));
                return TMK_OK;
            });
            break;
        }
#ifdef TMK_BENCH_HAVE_YARD
        case Kind::yard_general: {
            const auto f = r.isa == TMK_ISA_AVX512 ? tmk_yard_general_avx512 : tmk_yard_general_avx2;
            visit([&, f] {
                f(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
                return TMK_OK;
            });
            break;
        }
        case Kind::yard_catmull_rom: {
            const auto f = r.isa == TMK_ISA_AVX512 ? tmk_yard_catmull_rom_avx512 : tmk_yard_catmull_rom_avx2;
            visit([&, f] {
                f(t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
                return TMK_OK;
            });
            break;
        }
        case Kind::yard_batched: {
            const auto f = r.isa == TMK_ISA_AVX512 ? tmk_yard_batched4_avx512 : tmk_yard_batched4_avx2;
            const float *kk[4][4];
            float *oo[4];
            for (size_t c = 0; c < 4; c++) {
                for (int j = 0; j < 4; j++) kk[c][j] = io.ch[c].k[j];
                oo[c] = io.out[c];
            }
            visit([&, f] {
                f(mf, t, kk, oo, n);
                return TMK_OK;
            });
            break;
        }
#endif
        default: break;
        }
    }
}

} // namespace tb
#endif
