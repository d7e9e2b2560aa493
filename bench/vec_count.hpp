// vec_count.hpp -- body.h's float vector ops over Counted, a one-lane float that tallies every operation.
#ifndef TMK_BENCH_VEC_COUNT_HPP
#define TMK_BENCH_VEC_COUNT_HPP
#include <cstddef>
#include <cstdint>
#include "tmk.h"

// What the counting instantiations tally. One counter set for the process: the harness counts on
// one thread, before any benchmark runs.
struct CountTally {
    long long mul = 0, addsub = 0, fma = 0, minmax = 0, cvt = 0, load = 0, store = 0, bcast = 0, div = 0;
};
inline CountTally count_tally;

// A float that can only be combined through the vf_ ops below. It deliberately has no arithmetic
// operators: an operation that body.h performed outside the vf_ ops would not compile, so nothing
// the kernels compute can escape the tally.
struct Counted {
    float v;
    Counted() : v(0.0f) {}
    explicit Counted(float x) : v(x) {}
};

typedef Counted vf;
#define VF_LANES 1
// Not fused, like vec_scalar.h: the counted body then reproduces the scalar kernels bit for bit,
// which the harness checks, so the counts provably come from the same code the library runs.
#define VF_FUSED 0
#define VF_HAS_STREAM 0
#define VF_ISA TMK_ISA_COUNT

static inline vf vf_loadu(const float *p) { count_tally.load++; return Counted(*p); }
static inline vf vf_load1(const float *p) { return vf_loadu(p); }
static inline void vf_storeu(float *p, vf v) { count_tally.store++; *p = v.v; }
static inline vf vf_load_partial(const float *p, size_t n)
{
    count_tally.load++;
    return Counted(n ? *p : 0.0f);
}
static inline void vf_store_partial(float *p, vf v, size_t n)
{
    count_tally.store++;
    if (n) *p = v.v;
}
static inline vf vf_set1(float x) { count_tally.bcast++; return Counted(x); }
static inline vf vf_add(vf a, vf b) { count_tally.addsub++; return Counted(a.v + b.v); }
static inline vf vf_sub(vf a, vf b) { count_tally.addsub++; return Counted(a.v - b.v); }
static inline vf vf_mul(vf a, vf b) { count_tally.mul++; return Counted(a.v * b.v); }
static inline vf vf_div(vf a, vf b) { count_tally.div++; return Counted(a.v / b.v); }
// The harness is built with -ffp-contract=off, so this rounds twice, exactly as vec_scalar.h does.
static inline vf vf_fma(vf a, vf b, vf c) { count_tally.fma++; return Counted(a.v * b.v + c.v); }
static inline vf vf_fnma(vf a, vf b, vf c) { count_tally.fma++; return Counted(c.v - a.v * b.v); }
static inline vf vf_max_sel(vf a, vf b) { count_tally.minmax++; return a.v > b.v ? a : b; }
static inline vf vf_min_sel(vf a, vf b) { count_tally.minmax++; return a.v < b.v ? a : b; }
// As vec_scalar.h: truncate to a row index (one conversion), fetch the row's eight floats, and hand
// the index back as a float (a second conversion).
static inline vf vf_lut_fetch(const float *rows, vf xf, vf r[8])
{
    count_tally.cvt += 2;
    const int32_t i = (int32_t)xf.v;
    const float *p = rows + (size_t)i * 8;
    for (int j = 0; j < 8; j++) {
        count_tally.load++;
        r[j] = Counted(p[j]);
    }
    return Counted((float)i);
}

// Spline helpers (body_tmpl.h's spline and sample kernels), counted alike: a truncation to a
// segment offset and back is two conversions, each point fetched one load.
static inline vf vf_iota(void) { count_tally.bcast++; return Counted(0.0f); }
static inline vf vf_trunc_offsets(vf x, size_t step, size_t off[1])
{
    count_tally.cvt += 2;
    const int32_t i = (int32_t)x.v;
    off[0] = (size_t)i * step;
    return Counted((float)i);
}
static inline void vf_fetch4(const float *base, const size_t off[1], vf k[4])
{
    for (int j = 0; j < 4; j++) {
        count_tally.load++;
        k[j] = Counted(base[off[0] + j]);
    }
}

// Quads of the curve kernel (four coordinates of a point): one counted operation a quad op.
struct qf { Counted v[4]; };
static inline qf qf_loadu(const float *p) { count_tally.load++; qf r; for (int i = 0; i < 4; i++) r.v[i] = Counted(p[i]); return r; }
static inline void qf_storeu(float *p, qf a) { count_tally.store++; for (int i = 0; i < 4; i++) p[i] = a.v[i].v; }
static inline void qf_store_n(float *p, qf a, size_t n) { count_tally.store++; for (size_t i = 0; i < n; i++) p[i] = a.v[i].v; }
static inline qf qf_set1(float x) { count_tally.bcast++; qf r; for (int i = 0; i < 4; i++) r.v[i] = Counted(x); return r; }
static inline qf qf_mul(qf a, qf b) { count_tally.mul++; qf r; for (int i = 0; i < 4; i++) r.v[i] = Counted(a.v[i].v * b.v[i].v); return r; }
static inline qf qf_fma(qf a, qf b, qf c) { count_tally.fma++; qf r; for (int i = 0; i < 4; i++) r.v[i] = Counted(a.v[i].v * b.v[i].v + c.v[i].v); return r; }

// The same tally for code written with ordinary operators (the reference's literal expression,
// glm's formula): CountedArith adds the operators that Counted withholds.
struct CountedArith : Counted {
    typedef CountedArith value_type; // a scalar in glm's genType sense, so glm's templates take it
    CountedArith() = default;
    explicit CountedArith(float x) : Counted(x) {}
};
inline CountedArith operator*(CountedArith a, CountedArith b) { count_tally.mul++; return CountedArith(a.v * b.v); }
inline CountedArith operator+(CountedArith a, CountedArith b) { count_tally.addsub++; return CountedArith(a.v + b.v); }
inline CountedArith operator-(CountedArith a, CountedArith b) { count_tally.addsub++; return CountedArith(a.v - b.v); }
// A negation is a sign flip, but count it: a compiler usually folds it into an add or subtract.
inline CountedArith operator-(CountedArith a) { count_tally.addsub++; return CountedArith(-a.v); }
// Division only ever appears as glm's "/ 2", which compilers turn into an exact multiply by 0.5.
inline CountedArith operator/(CountedArith a, CountedArith b) { count_tally.mul++; return CountedArith(a.v / b.v); }
// A float operand (a basis entry held in memory) counts as a load-free constant.
inline CountedArith operator*(CountedArith a, float b) { return a * CountedArith(b); }

#endif
