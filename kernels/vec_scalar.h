/* vec_scalar.h -- the vector ops of body.h for one float lane, multiply and add kept separate. */
#ifndef TMK_VEC_SCALAR_H
#define TMK_VEC_SCALAR_H
#include <stddef.h>
#include <stdint.h>

typedef float vf;
#define VF_LANES 1
#define VF_FUSED 0
#define VF_HAS_STREAM 0
#define VF_ISA TMK_ISA_SCALAR

static inline vf vf_loadu(const float *p) { return *p; }
static inline vf vf_load1(const float *p) { return vf_loadu(p); }
static inline void vf_storeu(float *p, vf v) { *p = v; }
/* With one lane a partial vector is never needed; defined for the body's tail code. */
static inline vf vf_load_partial(const float *p, size_t n) { return n ? *p : 0.0f; }
static inline void vf_store_partial(float *p, vf v, size_t n) { if (n) *p = v; }
static inline vf vf_set1(float x) { return x; }
static inline vf vf_add(vf a, vf b) { return a + b; }
static inline vf vf_sub(vf a, vf b) { return a - b; }
static inline vf vf_mul(vf a, vf b) { return a * b; }
static inline vf vf_div(vf a, vf b) { return a / b; }
/* Not fused: built with -ffp-contract=off, so scalar agrees bit for bit with sse2. */
static inline vf vf_fma(vf a, vf b, vf c) { return a * b + c; }
static inline vf vf_fnma(vf a, vf b, vf c) { return c - a * b; }
static inline vf vf_max_sel(vf a, vf b) { return a > b ? a : b; }
static inline vf vf_min_sel(vf a, vf b) { return a < b ? a : b; }
/* xf is a row index in [0, entries-2] (not yet truncated); r receives w0..w3, d0..d3 of that row. */
static inline vf vf_lut_fetch(const float *rows, vf xf, vf r[8])
{
    const int32_t i = (int32_t)xf;
    const float *p = rows + (size_t)i * 8;
    for (int j = 0; j < 8; j++) r[j] = p[j];
    return (float)i;
}

/* The same for double. */
typedef double vd;
#define VD_LANES 1
#define VD_HAS_STREAM 0

static inline vd vd_loadu(const double *p) { return *p; }
static inline vd vd_load1(const double *p) { return vd_loadu(p); }
static inline void vd_storeu(double *p, vd v) { *p = v; }
static inline vd vd_load_partial(const double *p, size_t n) { return n ? *p : 0.0; }
static inline void vd_store_partial(double *p, vd v, size_t n) { if (n) *p = v; }
static inline vd vd_set1(double x) { return x; }
static inline vd vd_add(vd a, vd b) { return a + b; }
static inline vd vd_sub(vd a, vd b) { return a - b; }
static inline vd vd_mul(vd a, vd b) { return a * b; }
static inline vd vd_div(vd a, vd b) { return a / b; }
static inline vd vd_sqrt(vd a) { return __builtin_sqrt(a); }
static inline vd vd_round32(vd a) { volatile float f = (float)a; return f; } /* (volatile: see src/curve_arclen.c round_to) */
static inline vd vd_fma(vd a, vd b, vd c) { return a * b + c; }
static inline vd vd_fnma(vd a, vd b, vd c) { return c - a * b; }
static inline vd vd_max_sel(vd a, vd b) { return a > b ? a : b; }
static inline vd vd_min_sel(vd a, vd b) { return a < b ? a : b; }
static inline vd vd_lut_fetch(const double *rows, vd xf, vd r[8])
{
    const int32_t i = (int32_t)xf;
    const double *p = rows + (size_t)i * 8;
    for (int j = 0; j < 8; j++) r[j] = p[j];
    return (double)i;
}

/* Spline helpers: segment offsets and four consecutive points a lane. */
static inline vf vf_iota(void) { return 0.0f; }
static inline vf vf_trunc_offsets(vf x, size_t step, size_t off[1])
{
    const int32_t i = (int32_t)x;
    off[0] = (size_t)i * step;
    return (float)i;
}
static inline void vf_fetch4(const float *base, const size_t off[1], vf k[4])
{
    for (int j = 0; j < 4; j++) k[j] = base[off[0] + j];
}
static inline vd vd_iota(void) { return 0.0; }
static inline vd vd_trunc_offsets(vd x, size_t step, size_t off[1])
{
    const int32_t i = (int32_t)x;
    off[0] = (size_t)i * step;
    return (double)i;
}
static inline void vd_fetch4(const double *base, const size_t off[1], vd k[4])
{
    for (int j = 0; j < 4; j++) k[j] = base[off[0] + j];
}
static inline void vd_put4(double *base, const size_t off[1], const vd k[4])
{
    for (int j = 0; j < 4; j++) base[off[0] + j] = k[j];
}

/* Quads for the curve kernels (four coordinates of one point: qf float, qd double): plain arrays,
 * the same separate multiply and add as vf_fma. */
typedef struct qf { float v[4]; } qf;
static inline qf qf_loadu(const float *p) { qf r; for (int i = 0; i < 4; i++) r.v[i] = p[i]; return r; }
static inline void qf_storeu(float *p, qf a) { for (int i = 0; i < 4; i++) p[i] = a.v[i]; }
static inline void qf_store_n(float *p, qf a, size_t n) { for (size_t i = 0; i < n; i++) p[i] = a.v[i]; }
static inline qf qf_set1(float x) { qf r; for (int i = 0; i < 4; i++) r.v[i] = x; return r; }
static inline qf qf_mul(qf a, qf b) { qf r; for (int i = 0; i < 4; i++) r.v[i] = a.v[i] * b.v[i]; return r; }
static inline qf qf_fma(qf a, qf b, qf c) { qf r; for (int i = 0; i < 4; i++) r.v[i] = a.v[i] * b.v[i] + c.v[i]; return r; }
typedef struct qd { double v[4]; } qd;
static inline qd qd_loadu(const double *p) { qd r; for (int i = 0; i < 4; i++) r.v[i] = p[i]; return r; }
static inline void qd_storeu(double *p, qd a) { for (int i = 0; i < 4; i++) p[i] = a.v[i]; }
static inline void qd_store_n(double *p, qd a, size_t n) { for (size_t i = 0; i < n; i++) p[i] = a.v[i]; }
static inline qd qd_set1(double x) { qd r; for (int i = 0; i < 4; i++) r.v[i] = x; return r; }
static inline qd qd_mul(qd a, qd b) { qd r; for (int i = 0; i < 4; i++) r.v[i] = a.v[i] * b.v[i]; return r; }
static inline qd qd_fma(qd a, qd b, qd c) { qd r; for (int i = 0; i < 4; i++) r.v[i] = a.v[i] * b.v[i] + c.v[i]; return r; }

#endif
