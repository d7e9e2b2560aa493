// oracle.hpp -- the bench's door to tests/contract.h, the one statement of tmk.h's accuracy contract.
#ifndef TMK_BENCH_ORACLE_HPP
#define TMK_BENCH_ORACLE_HPP
#include "contract.h"
#include "row.hpp"

namespace tb {

inline tc_prec tc_prec_of(Prec p) { return p == Prec::f64 ? TC_F64 : TC_F32; }

// The contract that binds a row's outputs. The peers promise nothing, but a peer that misses
// direct's contract is not worth racing, so they are held to it.
inline tc_path tc_path_of(Kind k)
{
    switch (k) {
    case Kind::reference: return TC_REFERENCE;
    case Kind::batched:
    case Kind::batched_general: return TC_BATCHED;
    case Kind::table: return TC_TABLE;
    case Kind::spline_eval:
    case Kind::spline_batched: return TC_SPLINE_EVAL;
    case Kind::spline_sample: return TC_SPLINE_SAMPLE;
    default: return TC_DIRECT;
    }
}

} // namespace tb
#endif
