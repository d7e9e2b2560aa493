// check_curve.hpp -- the curve rows' outputs checked against tests/contract.h, from exact coefficients computed here in long double.
#ifndef TMK_BENCH_CHECK_CURVE_HPP
#define TMK_BENCH_CHECK_CURVE_HPP
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include "calls.hpp"
#include "oracle.hpp"

namespace tb {

// The exact power-basis coefficients a[r] (of tau^r) of open segment s, coordinate d, from the
// points (dim a point, interleaved) in long double, by tmk.h's formulas as the issue states them,
// not as src/curve.c computes them: Catmull-Rom by the tangents m1 = (P1-P0)/D0 - (P2-P0)/(D0+D1)
// + (P2-P1)/D1 (and m2 likewise, with their cancellation, which long double's 64 bits absorb) and
// the Hermite cubic from P1 to P2 with tangents D1 m1, D1 m2; the matrix kinds by their integer
// matrices (B-spline's over 6), not tmk_basis's rounded doubles. The basis kind has no
// coefficients here: its contract is the segment form (tc_curve_basis).
template <class S> void exact_coeffs(Shape sh, const S *p, size_t dim, size_t s, size_t d, long double a[4])
{
    auto P = [&](size_t i, size_t c) { return (long double)p[i * dim + c]; };
    if (sh == Shape::cr_centripetal || sh == Shape::cr_uniform) {
        const long double alpha = sh == Shape::cr_uniform ? 0.0L : 0.5L;
        long double D[3];
        for (int g = 0; g < 3; g++) {
            long double q = 0.0L;
            for (size_t c = 0; c < dim; c++) {
                const long double x = P(s + (size_t)g + 1, c) - P(s + (size_t)g, c);
                q += x * x;
            }
            D[g] = alpha == 0.0L ? 1.0L : powl(sqrtl(q), alpha);
        }
        const long double P0 = P(s, d), P1 = P(s + 1, d), P2 = P(s + 2, d), P3 = P(s + 3, d);
        const long double m1 = (P1 - P0) / D[0] - (P2 - P0) / (D[0] + D[1]) + (P2 - P1) / D[1];
        const long double m2 = (P2 - P1) / D[1] - (P3 - P1) / (D[1] + D[2]) + (P3 - P2) / D[2];
        const long double T1 = D[1] * m1, T2 = D[1] * m2;
        a[0] = P1, a[1] = T1, a[2] = 3.0L * (P2 - P1) - 2.0L * T1 - T2, a[3] = 2.0L * (P1 - P2) + T1 + T2;
        return;
    }
    // Rows of tau^3, tau^2, tau, 1 against the segment's four points, and the divisor.
    static const int bspline[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
    static const int bezier[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
    static const int hermite[4][4] = {{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}}; // p, m, p, m
    const int(*M)[4] = sh == Shape::bspline ? bspline : sh == Shape::bezier ? bezier : hermite;
    const size_t first = sh == Shape::bezier ? 3 * s : sh == Shape::hermite ? 2 * s : s;
    const long double div = sh == Shape::bspline ? 6.0L : 1.0L;
    for (int r = 0; r < 4; r++) {
        long double v = 0.0L;
        for (int j = 0; j < 4; j++) v += (long double)M[r][j] * P(first + (size_t)j, d);
        a[3 - r] = v / div;
    }
}

// What coordinate d of order o at parameter u must be: tc_curve from the exact coefficients, or
// for the basis kind tc_curve_basis on the segment's points.
template <class S> tc_expect curve_expect(const Row &r, const S *pts, long double u, size_t d, int o)
{
    const tc_prec prec = tc_prec_of(r.prec);
    long double tau;
    const size_t s = tc_spline_segment(r.nseg(), u, &tau);
    if (r.shape == Shape::basis) {
        const tmk_basis m = *spec_of(r.shape, r.dim).basis;
        long double k[4];
        for (int j = 0; j < 4; j++) k[j] = pts[(s + (size_t)j) * r.dim + d];
        return tc_curve_basis(prec, o, &m, k, tau);
    }
    long double a[4];
    exact_coeffs(r.shape, pts, r.dim, s, d, a);
    return tc_curve(prec, o, a, tau);
}

// One call on outputs poisoned with NaN, then every checked point's coordinates of every order
// against the contract (the peers, which promise nothing, against the value's: a loop outside it
// is not worth racing). create: the curve it makes has the cached curve's segments and the same
// coefficients bit for bit (those the eval rows check).
template <class S> void check_curve(const Row &r, const Io<S> &io)
{
    if (r.kind == Kind::curve_create) {
        const tmk_curve_spec sp = spec_of(r.shape, r.dim);
        tmk_curve *c = nullptr;
        expect_ok(Api<S>::curve_create(&sp, io.cpts, r.npoints, r.dim, &c), r);
        size_t pad = 0;
        const S *coef = Api<S>::curve_coefficients(c, &pad);
        const bool same = tmk_curve_segments(c) == r.nseg() && pad == io.pad &&
                          std::memcmp(coef, io.coef, r.curve_coefs() * sizeof(S)) == 0;
        tmk_curve_destroy(c);
        if (!same) {
            std::fprintf(stderr, "tmk_bench: %s made a curve unlike the one the eval rows check\n", r.name().c_str());
            std::exit(3);
        }
        return;
    }
    for (S *o : io.out) std::fill(o, o + r.n * r.dim, (S)NAN);
    with_call(r, io, [&](auto &&call) { expect_ok(call(), r); });
    if (!tc_ld_resolves(tc_prec_of(r.prec))) {
        std::fprintf(stderr, "tmk_bench: %s not checked: long double cannot resolve its bound here\n", r.name().c_str());
        return;
    }
    for_checked(r.n, [&](size_t i) {
        for (size_t o = 0; o < io.out.size(); o++)
            for (size_t d = 0; d < r.dim; d++) {
                const tc_expect x = curve_expect(r, io.cpts, (long double)io.t[i], d, (int)o);
                const S got = io.out[o][i * r.dim + d];
                if (tc_ok(got, &x)) continue;
                std::fprintf(stderr,
                             "\ntmk_bench: %s is WRONG: point %zu (u=%.17g), coordinate %zu, order %zu:\n"
                             "  got %.17g, exact value %.17Lg, distance %.3Lg > %.3Lg allowed by tmk.h's contract.\n"
                             "  A benchmark of a wrong kernel is worthless: fix the kernel, then measure.\n",
                             r.name().c_str(), i, (double)io.t[i], d, o, (double)got, x.exact,
                             fabsl((long double)got - x.exact), x.bound);
                std::exit(3);
            }
    });
}

} // namespace tb
#endif
