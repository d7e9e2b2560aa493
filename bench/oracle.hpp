// oracle.hpp -- the bench's door to tests/contract.h, the one statement of tmk.h's accuracy contract.
#ifndef TMK_BENCH_ORACLE_HPP
#define TMK_BENCH_ORACLE_HPP
#include <cstddef>
#include "contract.h"
#include "row.hpp"

namespace tb {

// The samples a row's check visits: every one up to 2^16 a channel; past that the first and the
// last 2^15 (loop heads and tails, the streaming stores' peeled head and the start of their
// aligned body) and every 127th between (a prime stride, so every lane and unroll position comes
// round). The oracle works in long double, hundreds of times a kernel's cost per sample: every
// sample of the 2^24 rows would take far longer than timing them.
template <class F> void for_checked(size_t n, F &&f)
{
    const size_t all = (size_t)1 << 16, edge = all / 2, stride = 127;
    if (n <= all) {
        for (size_t i = 0; i < n; i++) f(i);
        return;
    }
    for (size_t i = 0; i < edge; i++) f(i);
    for (size_t i = edge; i < n - edge; i += stride) f(i);
    for (size_t i = n - edge; i < n; i++) f(i);
}

inline tc_prec tc_prec_of(Prec p) { return p == Prec::f64 ? TC_F64 : TC_F32; }

// The contract that binds a row's outputs. The peers promise nothing, but a peer that misses
// direct's contract is not worth racing, so they are held to it.
inline tc_path tc_path_of(Kind k)
{
    switch (k) {
    case Kind::reference: return TC_REFERENCE;
    case Kind::batched:
    case Kind::batched_general:
    case Kind::yard_batched: return TC_BATCHED;
    case Kind::table: return TC_TABLE;
    case Kind::spline_eval:
    case Kind::spline_batched: return TC_SPLINE_EVAL;
    case Kind::spline_sample: return TC_SPLINE_SAMPLE;
    case Kind::curve:
    case Kind::curve_peer_coeffs:
    case Kind::curve_peer_user: return TC_CURVE;
    default: return TC_DIRECT;
    }
}

} // namespace tb
#endif
