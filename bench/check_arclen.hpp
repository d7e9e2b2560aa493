// check_arclen.hpp -- the arc-length rows' outputs checked against tests/contract.h, from the exact curve of tests/arclen_ref.h (arclen_check.c).
#ifndef TMK_BENCH_CHECK_ARCLEN_HPP
#define TMK_BENCH_CHECK_ARCLEN_HPP
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include "arclen_check.h"
#include "calls.hpp"
#include "oracle.hpp"

namespace tb {

// Checked entries: about 1000 a row (the reference's root finder takes microseconds a point).
inline size_t arclen_stride(size_t n) { return n > 1000 ? n / 1000 : 1; }

// One call on outputs poisoned with NaN, then u_at_length's u, length_at's s or
// sample_by_length's points against the contract (the peers, which promise nothing, are
// measured in the report instead).
// create: the curve it makes has the cached curve's length, bit for bit.
template <class S> void check_arclen(const Row &r, const Io<S> &io)
{
    if (r.kind == Kind::arclen_peer_u || r.kind == Kind::arclen_peer_sample) return;
    if (r.kind == Kind::arclen_create) {
        const tmk_curve_spec sp = spec_of(r.shape, r.dim, TMK_CURVE_ARC_LENGTH);
        tmk_curve *c = nullptr;
        expect_ok(Api<S>::curve_create(&sp, io.cpts, r.npoints, r.dim, &c), r);
        const bool same = tmk_curve_length(c) == tmk_curve_length(io.curve);
        tmk_curve_destroy(c);
        if (!same) {
            std::fprintf(stderr, "tmk_bench: %s made a curve unlike the one the arc-length rows check\n", r.name().c_str());
            std::exit(3);
        }
        return;
    }
    const size_t len = r.kind == Kind::arclen_sample ? r.n * r.dim : r.n;
    for (S *o : io.out) std::fill(o, o + len, (S)NAN);
    with_call(r, io, [&](auto &&call) { expect_ok(call(), r); });
    const int f64 = std::is_same<S, double>::value;
    if (!tc_ld_resolves(f64 ? TC_F64 : TC_F32)) {
        std::fprintf(stderr, "tmk_bench: %s not checked: long double cannot resolve its bound here\n", r.name().c_str());
        return;
    }
    const tmk_curve_spec sp = spec_of(r.shape, r.dim);
    tb_arclen_ref *ref = tb_arclen_ref_new(&sp, f64 ? nullptr : (const float *)(const void *)io.cpts,
                                           f64 ? (const double *)(const void *)io.cpts : nullptr, r.npoints);
    if (!ref) std::abort();
    const size_t st = arclen_stride(r.n);
    const double worst = r.kind == Kind::arclen_u    ? tb_arclen_u_worst(ref, f64, io.t, io.out[0], r.n, st)
                         : r.kind == Kind::arclen_at ? tb_arclen_at_worst(ref, f64, io.t, io.out[0], r.n, st)
                                                     : tb_arclen_sample_worst(ref, f64, io.out[0], r.n, st);
    tb_arclen_ref_free(ref);
    if (worst <= 1) return;
    std::fprintf(stderr,
                 "\ntmk_bench: %s is WRONG: an output is %.3g times the distance tmk.h's arc-length contract allows.\n"
                 "  A benchmark of a wrong kernel is worthless: fix the kernel, then measure.\n",
                 r.name().c_str(), worst);
    std::exit(3);
}

} // namespace tb
#endif
