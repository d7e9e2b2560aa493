/* vec_quad128.h -- the curve kernels' quads where a vector holds four floats (vec_sse2.h, vec_neon.h include it last). */
#ifndef TMK_VEC_QUAD128_H
#define TMK_VEC_QUAD128_H

/* Quads for the curve kernels (four coordinates of one point): a float quad is vf itself; a
 * double quad two vd. store_n writes the first n (1..4) elements only. */
typedef vf qf;
#define qf_loadu vf_loadu
#define qf_storeu vf_storeu
#define qf_store_n vf_store_partial
#define qf_set1 vf_set1
#define qf_mul vf_mul
#define qf_fma vf_fma
typedef struct qd { vd lo, hi; } qd;
static inline qd qd_loadu(const double *p) { qd r = {vd_loadu(p), vd_loadu(p + 2)}; return r; }
static inline void qd_storeu(double *p, qd a) { vd_storeu(p, a.lo); vd_storeu(p + 2, a.hi); }
static inline void qd_store_n(double *p, qd a, size_t n)
{
    if (n >= 2) vd_storeu(p, a.lo); else vd_store_partial(p, a.lo, n);
    if (n > 2) vd_store_partial(p + 2, a.hi, n - 2);
}
static inline qd qd_set1(double x) { qd r = {vd_set1(x), vd_set1(x)}; return r; }
static inline qd qd_mul(qd a, qd b) { qd r = {vd_mul(a.lo, b.lo), vd_mul(a.hi, b.hi)}; return r; }
static inline qd qd_fma(qd a, qd b, qd c) { qd r = {vd_fma(a.lo, b.lo, c.lo), vd_fma(a.hi, b.hi, c.hi)}; return r; }

#endif
