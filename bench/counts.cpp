// counts.cpp -- instantiates kernels/body.h and the reference's formula over Counted, and counts.
#include "vec_count.hpp"
#include "testing.h"
#define TMK_SUFFIX count
#define TMK_BODY_NO_TABLE
#include "body.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include "common.hpp"
#include "counts.hpp"
#ifdef TMK_BENCH_HAVE_GLM
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/spline.hpp>
#endif

namespace tb {
namespace {

// The loop body of tmk_reference_kernel in src/reference.c, expression for expression; the bit
// check in check_counted_code() fails the run if the two ever drift apart.
template <class T> T reference_formula(const float *mf, T ti, T k0, T k1, T k2, T k3)
{
    const T p[4] = {ti * ti * ti, ti * ti, ti, T(1.0f)};
    const T k[4] = {k0, k1, k2, k3};
    T w[4];
    for (int j = 0; j < 4; j++)
        w[j] = p[0] * mf[j] + p[1] * mf[4 + j] + p[2] * mf[8 + j] + p[3] * mf[12 + j];
    return w[0] * k[0] + w[1] * k[1] + w[2] * k[2] + w[3] * k[3];
}

// A counted load, for the code written with ordinary operators.
CountedArith load(const float *p) { return CountedArith(vf_loadu(p).v); }

struct Inputs {
    std::vector<float> t, k[4], out;
    explicit Inputs(size_t n, uint64_t seed = 1) : t(n), out(n)
    {
        Rng r(seed);
        for (auto &x : t) x = r.unit();
        for (auto &kj : k) {
            kj.resize(n);
            for (auto &x : kj) x = r.sym();
        }
    }
    tmk_knots_f32 knots() const { return {{k[0].data(), k[1].data(), k[2].data(), k[3].data()}}; }
};

std::vector<float> basis_float(const tmk_basis &m)
{
    std::vector<float> mf(16);
    tmk_basis_round_f32(&m, mf.data());
    return mf;
}

OpCounts tally_delta(const CountTally &a, const CountTally &b, double per)
{
    OpCounts c;
    c.mul = (b.mul - a.mul) / per;
    c.addsub = (b.addsub - a.addsub) / per;
    c.fma = (b.fma - a.fma) / per;
    c.minmax = (b.minmax - a.minmax) / per;
    c.cvt = (b.cvt - a.cvt) / per;
    c.load = (b.load - a.load) / per;
    c.store = (b.store - a.store) / per;
    return c;
}

// Counts of run(x) at two sizes, differenced: what one more sample costs, without the once-a-call
// setup (the basis broadcast) and whatever the unrolled and tail loops do differently. weight: the
// items one unit of x stands for (channels, or outputs a segment).
template <class Run> OpCounts per_sample(Run run, double weight = 1.0, size_t x1 = 64, size_t x2 = 128)
{
    count_tally = CountTally();
    run(x1);
    const CountTally a = count_tally;
    count_tally = CountTally();
    run(x2);
    return tally_delta(a, count_tally, (double)(x2 - x1) * weight);
}

// A spline over nseg segments of step 3 (Bezier chains' step; the kernels take any), two channels:
// control values in [-1,1), parameters u in [-1, nseg + 1] with every integer in range among
// them, so clamping and segment ends are exercised.
struct SplineInputs {
    static const size_t step = 3, nseg = 13, npoints = 4 + step * (nseg - 1);
    std::vector<float> pts[2], u, out[2];
    const float *pts_of[2];
    float *out_of[2];
    explicit SplineInputs(size_t n, uint64_t seed = 3) : u(n)
    {
        Rng r(seed);
        for (int c = 0; c < 2; c++) {
            pts[c].resize(npoints);
            for (auto &x : pts[c]) x = r.sym();
            out[c].resize(n);
            pts_of[c] = pts[c].data(), out_of[c] = out[c].data();
        }
        for (size_t i = 0; i < n; i++) u[i] = i % 5 == 0 ? (float)(i / 5 % (nseg + 1)) : r.unit() * (nseg + 2) - 1;
    }
    SplineInputs(const SplineInputs &) = delete;
};

const tmk_basis cr = tmk_basis_catmull_rom();

// The kernels body_tmpl.h built over Counted, in the library's own table layout (by kind).
const tmk_kernels_f32_part &counted = tmk_part_f32_count;

} // namespace

tmk_basis basis_of_kind(tmk_kind k)
{
    const tmk_basis d = tmk_basis_derivative(&cr);
    switch (k) {
    case TMK_KIND_QUADRATIC: {
        const tmk_basis b = tmk_basis_bezier();
        return tmk_basis_derivative(&b);
    }
    case TMK_KIND_LINEAR: return tmk_basis_derivative(&d);
    case TMK_KIND_CARDINAL_DERIVATIVE: return d;
    case TMK_KIND_BSPLINE: return tmk_basis_bspline();
    case TMK_KIND_BEZIER: return tmk_basis_bezier();
    case TMK_KIND_HERMITE: return tmk_basis_hermite();
    case TMK_KIND_CARDINAL: return cr;
    // Tension past 1 leaves the cardinal family's fast path: an ordinary matrix to the library.
    default: return tmk_basis_cardinal(1.5);
    }
}

OpCounts count_reference()
{
    const std::vector<float> mf = basis_float(cr);
    Inputs in(128);
    return per_sample([&](size_t n) {
        for (size_t i = 0; i < n; i++) {
            const CountedArith r = reference_formula(mf.data(), load(&in.t[i]), load(&in.k[0][i]),
                                                     load(&in.k[1][i]), load(&in.k[2][i]), load(&in.k[3][i]));
            vf_storeu(&in.out[i], r);
        }
    });
}

OpCounts count_direct(tmk_kind k)
{
    const std::vector<float> mf = basis_float(basis_of_kind(k));
    Inputs in(128);
    return per_sample([&](size_t n) {
        counted.direct[k](mf.data(), in.t.data(), in.k[0].data(), in.k[1].data(), in.k[2].data(),
                          in.k[3].data(), in.out.data(), n);
    });
}

OpCounts count_table()
{
    tmk_lut *lut = nullptr;
    if (tmk_lut_create(&cr, 1000, &lut) != TMK_OK) std::abort();
    Inputs in(128);
    OpCounts c = per_sample([&](size_t n) {
        counted.lut(tmk_lut_rows_f32(lut), tmk_lut_entries(lut), in.t.data(), in.k[0].data(), in.k[1].data(),
                    in.k[2].data(), in.k[3].data(), in.out.data(), n);
    });
    tmk_lut_destroy(lut);
    return c;
}

OpCounts count_spline(tmk_kind k)
{
    const std::vector<float> mf = basis_float(basis_of_kind(k));
    SplineInputs in(128);
    return per_sample([&](size_t n) {
        counted.spline[k](mf.data(), in.step, in.pts_of[0], (float)in.nseg, (float)(in.nseg - 1), in.u.data(),
                          in.out_of[0], n);
    });
}

OpCounts count_spline_batched(tmk_kind k, size_t nch)
{
    const std::vector<float> mf = basis_float(basis_of_kind(k));
    SplineInputs in(128);
    // Every channel reads the same control values (the count does not depend on them).
    const std::vector<const float *> pts(nch, in.pts_of[0]);
    std::vector<std::vector<float>> outs(nch, std::vector<float>(128));
    std::vector<float *> op;
    for (auto &o : outs) op.push_back(o.data());
    return per_sample(
        [&](size_t n) {
            counted.spline_batched[k](mf.data(), in.step, pts.data(), (float)in.nseg, (float)(in.nseg - 1),
                                      in.u.data(), op.data(), nch, n);
        },
        (double)nch);
}

OpCounts count_sample(size_t per_segment)
{
    const std::vector<float> mf = basis_float(cr);
    SplineInputs in(2 * per_segment + 1);
    // One segment more: per_segment more outputs and one more set of coefficients.
    return per_sample([&](size_t nseg) { counted.sample(mf.data(), in.step, in.pts_of[0], nseg, per_segment, in.out_of[0]); },
                      (double)per_segment, 1, 2);
}

OpCounts count_batched(tmk_kind k, size_t nch)
{
    const std::vector<float> mf = basis_float(basis_of_kind(k));
    std::vector<Inputs> ch;
    for (size_t c = 0; c < nch; c++) ch.emplace_back(128, 10 + c);
    std::vector<tmk_knots_f32> knots;
    std::vector<float *> outs;
    for (auto &c : ch) {
        knots.push_back(c.knots());
        outs.push_back(c.out.data());
    }
    return per_sample(
        [&](size_t n) { counted.batched[k](mf.data(), ch[0].t.data(), knots.data(), outs.data(), nch, n); },
        (double)nch);
}

namespace {

// A centripetal Catmull-Rom curve of dim coordinates on 24 points, its float coefficients, and
// parameters u in [-1, nseg + 1] with every integer in range among them (clamping and the end).
struct CurveInputs {
    tmk_curve *curve = nullptr;
    size_t nseg = 0, pad = 0;
    const float *coef = nullptr;
    std::vector<float> u;
    CurveInputs(size_t dim, size_t n, uint64_t seed = 5) : u(n)
    {
        Rng r(seed);
        std::vector<float> p(24 * dim);
        for (auto &x : p) x = r.sym();
        tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, nullptr, 0, dim, 0};
        if (tmk_curve_create_f32(&sp, p.data(), 24, dim, &curve) != TMK_OK) std::abort();
        nseg = tmk_curve_segments(curve);
        coef = tmk_curve_coefficients_f32(curve, &pad);
        for (size_t i = 0; i < n; i++) u[i] = i % 5 == 0 ? (float)(i / 5 % (nseg + 1)) : r.unit() * (float)(nseg + 2) - 1;
    }
    CurveInputs(const CurveInputs &) = delete;
    ~CurveInputs() { tmk_curve_destroy(curve); }
    // The counted kernel, as tmk_curve_eval_f32 calls it (nseg < 2^24: exact in float).
    void run(size_t dim, size_t n, int nderiv, float *const *out) const
    {
        counted.curve(coef, dim, (float)nseg, (float)(nseg - 1), u.data(), n, nderiv, out, dim);
    }
};

} // namespace

OpCounts count_curve(size_t dim, int nderiv)
{
    CurveInputs in(dim, 128);
    std::vector<float> o[3];
    float *outs[3];
    for (int k = 0; k < 3; k++) o[k].resize(128 * dim), outs[k] = o[k].data();
    return per_sample([&](size_t n) { in.run(dim, n, nderiv, outs); });
}

OpCounts count_glm()
{
#ifdef TMK_BENCH_HAVE_GLM
    Inputs in(128);
    return per_sample([&](size_t n) {
        for (size_t i = 0; i < n; i++) {
            const CountedArith r = glm::catmullRom(load(&in.k[0][i]), load(&in.k[1][i]), load(&in.k[2][i]),
                                                   load(&in.k[3][i]), load(&in.t[i]));
            vf_storeu(&in.out[i], r);
        }
    });
#else
    return OpCounts();
#endif
}

namespace {

// The first index where a and b differ in their bits, or -1.
long first_difference(const std::vector<float> &a, const std::vector<float> &b)
{
    for (size_t i = 0; i < a.size(); i++)
        if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) return (long)i;
    return -1;
}

std::string mismatch(const char *what, const char *basis, long i, float got, float want)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s (%s), sample %ld: counted %.9g, library %.9g\n", what, basis, i,
                  (double)got, (double)want);
    return buf;
}

std::string fmt_curve(size_t dim, int order)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "counted curve body vs scalar kernel, dim %zu, order %d", dim, order);
    return buf;
}

} // namespace

std::string check_counted_code()
{
    std::string bad;
    const size_t n = 4099; // past every ISA's unrolled loop, with a tail, and past TMK_SPECIALIZE_MIN_N
    const tmk_isa was = tmk_isa_active();
    const int spec = tmk_specialize(1);
    tmk_isa_select(TMK_ISA_SCALAR);
    for (int kk = 0; kk < TMK_KIND_COUNT; kk++) {
        const tmk_kind kind = (tmk_kind)kk;
        const tmk_basis m = basis_of_kind(kind);
        const std::vector<float> mf = basis_float(m);
        const char *name = tmk_kind_name(kind);
        if (tmk_basis_kind(&m) != kind) bad += std::string("basis_of_kind(") + name + ") is not recognised as such\n";
        Inputs in(n, 7), lib(n, 7);
        // Wider t than [0,1] too: the formula's rounding should agree everywhere.
        for (size_t i = 0; i < n; i += 3) in.t[i] = lib.t[i] = 4.0f * in.t[i] - 2.0f;

        for (size_t i = 0; i < n; i++)
            in.out[i] = reference_formula(mf.data(), CountedArith(in.t[i]), CountedArith(in.k[0][i]),
                                          CountedArith(in.k[1][i]), CountedArith(in.k[2][i]),
                                          CountedArith(in.k[3][i])).v;
        tmk_eval_reference_f32(&m, lib.t.data(), lib.knots(), lib.out.data(), n);
        long i = first_difference(in.out, lib.out);
        if (i >= 0) bad += mismatch("reference template vs src/reference.c", name, i, in.out[i], lib.out[i]);

        // The specialized kernel of this kind, then the general one with specialization off.
        for (int general = 0; general < 2; general++) {
            const tmk_kind k = general ? TMK_KIND_GENERAL : kind;
            tmk_specialize(!general);
            const std::string what = std::string("counted ") + tmk_kind_name(k) + " body vs scalar kernel";
            counted.direct[k](mf.data(), in.t.data(), in.k[0].data(), in.k[1].data(), in.k[2].data(),
                              in.k[3].data(), in.out.data(), n);
            tmk_eval_f32(&m, lib.t.data(), lib.knots(), lib.out.data(), n);
            i = first_difference(in.out, lib.out);
            if (i >= 0) bad += mismatch((what + ", direct").c_str(), name, i, in.out[i], lib.out[i]);

            // Batched, two channels: channel 1 must equal what the library's batched call writes.
            Inputs in2(n, 8), lib2(n, 8);
            const tmk_knots_f32 kc[2] = {in.knots(), in2.knots()}, kl[2] = {lib.knots(), lib2.knots()};
            float *oc[2] = {in.out.data(), in2.out.data()}, *ol[2] = {lib.out.data(), lib2.out.data()};
            // Two channels share weights: the library takes the kind tmk_call_kind picks for that.
            const tmk_kind kb = general ? TMK_KIND_GENERAL : tmk_call_kind(&m, 2 * n, 2);
            counted.batched[kb](mf.data(), in.t.data(), kc, oc, 2, n);
            tmk_eval_batched_f32(&m, lib.t.data(), kl, ol, 2, n);
            i = first_difference(in2.out, lib2.out);
            if (i >= 0) bad += mismatch((what + ", batched").c_str(), name, i, in2.out[i], lib2.out[i]);
        }
        // The spline loops of the same kinds, one channel and two, on the same parameters.
        for (int general = 0; general < 2; general++) {
            const tmk_kind k = general ? TMK_KIND_GENERAL : kind;
            tmk_specialize(!general);
            const std::string what = std::string("counted ") + tmk_kind_name(k) + " body vs scalar kernel";
            SplineInputs sc(n), sl(n);
            const size_t st = sc.step, np = sc.npoints;
            const float ns = (float)sc.nseg, last = (float)(sc.nseg - 1);
            counted.spline[k](mf.data(), st, sc.pts_of[0], ns, last, sc.u.data(), sc.out_of[0], n);
            tmk_spline_eval_f32(&m, st, sl.pts_of[0], np, sl.u.data(), sl.out_of[0], n);
            i = first_difference(sc.out[0], sl.out[0]);
            if (i >= 0) bad += mismatch((what + ", spline_eval").c_str(), name, i, sc.out[0][i], sl.out[0][i]);
            const tmk_kind kb = general ? TMK_KIND_GENERAL : tmk_call_kind(&m, 2 * n, 2);
            counted.spline_batched[kb](mf.data(), st, sc.pts_of, ns, last, sc.u.data(), sc.out_of, 2, n);
            tmk_spline_eval_batched_f32(&m, st, sl.pts_of, np, sl.u.data(), sl.out_of, 2, n);
            i = first_difference(sc.out[1], sl.out[1]);
            if (i >= 0) bad += mismatch((what + ", spline_eval_batched").c_str(), name, i, sc.out[1][i], sl.out[1][i]);
        }
        tmk_specialize(1);

        if (kind == TMK_KIND_GENERAL) {
            // spline_sample has one kernel for every basis: coefficients, then Horner.
            const size_t ps = 7, nout = SplineInputs::nseg * ps + 1;
            SplineInputs sc(nout), sl(nout);
            counted.sample(mf.data(), sc.step, sc.pts_of[0], sc.nseg, ps, sc.out_of[0]);
            tmk_spline_sample_f32(&m, sl.step, sl.pts_of[0], sl.npoints, ps, sl.out_of[0], nout);
            i = first_difference(sc.out[0], sl.out[0]);
            if (i >= 0) bad += mismatch("counted sample body vs scalar kernel", name, i, sc.out[0][i], sl.out[0][i]);
        }

        if (kind == TMK_KIND_GENERAL || kind == TMK_KIND_BEZIER) {
            tmk_lut *lut = nullptr;
            if (tmk_lut_create(&m, 1000, &lut) != TMK_OK) std::abort();
            counted.lut(tmk_lut_rows_f32(lut), tmk_lut_entries(lut), in.t.data(), in.k[0].data(), in.k[1].data(),
                        in.k[2].data(), in.k[3].data(), in.out.data(), n);
            tmk_eval_lut_f32(lut, lib.t.data(), lib.knots(), lib.out.data(), n);
            tmk_lut_destroy(lut);
            i = first_difference(in.out, lib.out);
            if (i >= 0) bad += mismatch("counted table body vs scalar kernel", name, i, in.out[i], lib.out[i]);
        }
    }
    // The curve kernel: every dim path (one coordinate by lanes, one quad, several quads, a
    // padded last quad) and every order.
    for (size_t dim : {(size_t)1, (size_t)2, (size_t)3, (size_t)4, (size_t)7})
        for (int nd = 0; nd <= 2; nd++) {
            CurveInputs in(dim, 999);
            std::vector<float> oc[3], ol[3];
            float *pc[3], *pl[3];
            for (int k = 0; k < 3; k++) {
                oc[k].assign(999 * dim, 0.0f), ol[k].assign(999 * dim, 0.0f);
                pc[k] = oc[k].data(), pl[k] = ol[k].data();
            }
            in.run(dim, 999, nd, pc);
            if (tmk_curve_eval_f32(in.curve, in.u.data(), 999, nd, pl, dim) != TMK_OK) bad += "tmk_curve_eval_f32 failed\n";
            for (int k = 0; k <= nd; k++) {
                const long i = first_difference(oc[k], ol[k]);
                if (i >= 0)
                    bad += mismatch(fmt_curve(dim, k).c_str(), "cr0.5", i, oc[k][(size_t)i], ol[k][(size_t)i]);
            }
        }
    tmk_specialize(spec);
    if (was != TMK_ISA_COUNT) tmk_isa_select(was);
    return bad;
}

} // namespace tb
