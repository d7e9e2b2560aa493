// check.hpp -- every row's outputs checked once against tests/contract.h before its time is reported.
#ifndef TMK_BENCH_CHECK_HPP
#define TMK_BENCH_CHECK_HPP
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include "calls.hpp"
#include "check_arclen.hpp"
#include "check_curve.hpp"
#include "oracle.hpp"

namespace tb {

[[noreturn]] inline void wrong(const Row &r, size_t c, size_t i, const char *what, long double x, const long double k[4],
                               double got, const tc_expect &e)
{
    std::fprintf(stderr,
                 "\ntmk_bench: %s is WRONG: channel %zu, sample %zu (%s=%.17Lg, knots %.17Lg %.17Lg %.17Lg %.17Lg):\n"
                 "  got %.17g, exact value %.17Lg, distance %.3Lg > %.3Lg allowed by tmk.h's contract.\n"
                 "  A benchmark of a wrong kernel is worthless: fix the kernel, then measure.\n",
                 r.name().c_str(), c, i, what, x, k[0], k[1], k[2], k[3], got, e.exact, fabsl((long double)got - e.exact),
                 e.bound);
    std::exit(3);
}

// One call on outputs poisoned with NaN (so a call that writes nothing cannot pass on what an
// earlier row left there), then the outputs against the exact value and the bound of the row's
// path (oracle.hpp). Splines: u clamped to [0, nseg], segment s = min(floor(u), nseg - 1),
// t = u - s; spline_sample's output s*ps + j at the real t = j/ps, the last one the end.
template <class S> void check_row(const Row &r, const Io<S> &io)
{
    for (S *o : io.out) std::fill(o, o + r.n, (S)NAN);
    with_call(r, io, [&](auto &&call) { expect_ok(call(), r); });
    const tc_prec prec = tc_prec_of(r.prec);
    if (!tc_ld_resolves(prec)) {
        std::fprintf(stderr, "tmk_bench: %s not checked: long double cannot resolve its bound here\n", r.name().c_str());
        return;
    }
    const tmk_basis m = basis_of(r.basis);
    const tc_path path = tc_path_of(r.kind);
    const double E = r.kind == Kind::table ? tmk_lut_weight_error(io.lut) : 0;
    const size_t nseg = r.nseg(), step = r.step(), ps = r.per_segment;
    for (size_t c = 0; c < io.out.size(); c++)
        for_checked(r.n, [&](size_t i) {
            long double t, k[4];
            long double in = 0; // the input the message quotes: t, or the spline's u
            const char *what = "t";
            if (r.is_spline()) {
                size_t s;
                if (r.kind == Kind::spline_sample) {
                    const bool end = i == r.n - 1;
                    s = end ? nseg - 1 : i / ps;
                    in = t = tc_sample_t(end ? ps : i % ps, ps);
                } else {
                    what = "u", in = io.t[i];
                    s = tc_spline_segment(nseg, io.t[i], &t);
                }
                for (int j = 0; j < 4; j++) k[j] = io.pts[c][s * step + (size_t)j];
            } else {
                in = io.t[i];
                t = path == TC_TABLE ? tc_table_t(io.t[i]) : io.t[i];
                for (int j = 0; j < 4; j++) k[j] = io.ch[c].k[j][i];
            }
            const tc_expect x = tc_point(prec, path, &m, t, k, E);
            if (!tc_ok(io.out[c][i], &x)) wrong(r, c, i, what, in, k, io.out[c][i], x);
        });
}

// Checks r once per run (limits compute nothing to check).
template <class S> void check_once(Session &session, const Row &r, const Io<S> &io)
{
    if (r.is_limit() || !session.checked.insert(r.name()).second) return;
    if (r.is_arclen())
        check_arclen(r, io);
    else if (r.is_curve())
        check_curve(r, io);
    else
        check_row(r, io);
}

} // namespace tb
#endif
