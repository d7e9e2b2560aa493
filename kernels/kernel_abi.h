/* kernel_abi.h -- what a kernel is, for the code that calls kernels: signatures, the kernel table, the table row layout. */
#ifndef TMK_KERNEL_ABI_H
#define TMK_KERNEL_ABI_H

#include <stddef.h>
#include <stdint.h>
#include "tmk.h"

#ifdef __cplusplus
#define TMK_RESTRICT __restrict
#define TMK_STATIC_ASSERT(c, msg) static_assert(c, msg)
extern "C" {
#else
#define TMK_RESTRICT restrict
#define TMK_STATIC_ASSERT(c, msg) _Static_assert(c, msg)
#endif

#define TMK_XCAT_(a, b) a##b
#define TMK_XCAT(a, b) TMK_XCAT_(a, b)

/* Element types by suffix, so that a template needs only its suffix (f32 or f64). */
#define TMK_ELEM_f32 float
#define TMK_ELEM_f64 double
#define TMK_ELEM(sfx) TMK_XCAT(TMK_ELEM_, sfx)
#define TMK_KNOTS(sfx) TMK_XCAT(tmk_knots_, sfx)

/* One signature macro per kernel kind keeps the typedefs, every per-ISA prototype and the table in
 * step; S is the element type (float or double), KNOTS its knots struct. mf is the basis rounded
 * to S, row-major (mf[4*r + j] multiplies t^(3-r) and knot j). Kernels never check arguments:
 * the entry points in src/ have done it. out may equal t or a knot array exactly (in place);
 * kernels read every input of a sample before writing its output. */
#define TMK_DIRECT_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, const S *t, const S *k0, const S *k1, const S *k2,     \
              const S *k3, S *out, size_t n)
#define TMK_BATCHED_SIG(name, S, KNOTS)                                                         \
    void name(const S *TMK_RESTRICT mf, const S *t, const KNOTS *channels, S *const *out,      \
              size_t nchannels, size_t n)
/* rows: TMK_LUT_ROW_WIDTH elements per entry (see below); 2 <= entries <= 2^20. */
#define TMK_LUT_SIG(name, S)                                                                    \
    void name(const S *TMK_RESTRICT rows, size_t entries, const S *t, const S *k0, const S *k1, \
              const S *k2, const S *k3, S *out, size_t n)

/* Splines: segment s uses points[s*step + j]; nseg_down and last_down are nseg and nseg - 1
 * rounded down to S, so that clamping u never rounds up past the last segment (nseg < 2^31). */
#define TMK_SPLINE_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *points, S nseg_down, S last_down, \
              const S *u, S *out, size_t n)
#define TMK_SPLINE_BATCHED_SIG(name, S)                                                         \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *const *points, S nseg_down,      \
              S last_down, const S *u, S *const *out, size_t nchannels, size_t n)
/* Uniform sampling: writes nseg * per_segment + 1 outputs. */
#define TMK_SAMPLE_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *points, size_t nseg,             \
              size_t per_segment, S *out)

/* Curves (src/curve.c): a segment's power-basis coefficients a3, a2, a1, a0 (value = ((a3 tau +
 * a2) tau + a1) tau + a0), each row TMK_CURVE_PAD(dim) elements (coordinates d < dim, the rest
 * zero), the four rows of segment s at coeffs + 4 * TMK_CURVE_PAD(dim) * s. One coordinate packs
 * its four in a row of one (so that one load fetches a segment); more pack into quads, so that one
 * point is a few four-wide vectors. The layout outlives ISA selection, like the table's. out[o]
 * receives order o (0..nderiv) of point i at out[o] + i * out_stride (elements d < dim only). */
#define TMK_CURVE_PAD(dim) ((dim) == 1 ? (size_t)1 : ((size_t)(dim) + 3) / 4 * 4)
#define TMK_CURVE_SIG(name, S)                                                                  \
    void name(const S *TMK_RESTRICT coeffs, size_t dim, S nseg_down, S last_down, const S *u,    \
              size_t n, int nderiv, S *const *out, size_t out_stride)

/* Arc length (src/curve_arclen.c builds the tables at create, from the double coefficients). The
 * curve is split into pieces, each an interval [a, a + h] of one segment's tau, pieces in u order.
 * Piece p's row (TMK_ARCLEN_WIDTH(sfx) elements, four-element chunks for vf_fetch4), with
 * x = 2 (tau - a) / h - 1 in [-1, 1] and e = 2 (s - cum) / P(1) - 1:
 *   [0] cum = arc length from u = 0 to the piece's start  [1] 2/P(1) (0 for a piece of length 0)
 *   with Newton steps (TMK_ARCLEN_NEWTON_sfx > 0): [2] h/2  [3] seg + a + h/2 (the piece's middle
 *     in u), then at TMK_ARCLEN_OFF_Q q_0 .. q_DQ: x ~ q_0 + q_1 e + ... + q_DQ e^DQ, the start
 *     of the steps on P;
 *   without: at TMK_ARCLEN_OFF_Q (2) the inverse in u directly, u ~ w_0 + w_1 e + ... + w_DQ e^DQ
 *     (w = q h/2, w_0 plus the middle), so that u at length reads two chunks;
 *   [TMK_ARCLEN_OFF_P ..] c_0 .. c_DP: L(seg + tau) - cum ~ c_0 + c_1 x + ... + c_DP x^DP
 *   [TMK_ARCLEN_OFF_A] a  [+1] 2/h
 * so that u at length reads the first TMK_ARCLEN_OFF_P elements (TMK_ARCLEN_OFF_A with Newton
 * steps, which take P) and length at u all but the inverse.
 * first[s] is segment s's first piece (first[nseg] = npieces); length is the table's total; the
 * grid starts the search for an arc length near its piece, whatever the order of the inputs. DP,
 * DQ and the Newton steps after the inverse are per element type: float's inverse alone meets its
 * bound (create checks it so), double's takes two steps. */
#define TMK_ARCLEN_DP_f32 7
#define TMK_ARCLEN_DQ_f32 5
#define TMK_ARCLEN_NEWTON_f32 0
#define TMK_ARCLEN_DP_f64 21
#define TMK_ARCLEN_DQ_f64 5
#define TMK_ARCLEN_NEWTON_f64 2
#define TMK_ARCLEN_OFF_Q(sfx) (TMK_XCAT(TMK_ARCLEN_NEWTON_, sfx) ? 4 : 2)
#define TMK_ARCLEN_OFF_P(sfx) (TMK_ARCLEN_OFF_Q(sfx) + TMK_XCAT(TMK_ARCLEN_DQ_, sfx) + 1)
#define TMK_ARCLEN_OFF_A(sfx) (TMK_ARCLEN_OFF_P(sfx) + TMK_XCAT(TMK_ARCLEN_DP_, sfx) + 1)
#define TMK_ARCLEN_WIDTH(sfx) ((size_t)(TMK_ARCLEN_OFF_A(sfx) + 2 + 3) / 4 * 4)
/* A grid cell: the piece p at the cell's start (less a margin for the rounding of the cell
 * index) and the start c1 of the next piece (+inf if none) up to its end (plus the margin), so the
 * piece of an arc length s in the cell is p + (s >= c1); bit 31 of p set: more pieces start there,
 * search. The grid is fine enough (8 cells a piece in float, 4 in double) that few cells are.
 * Length at u's grid has cells of 2^-ulog over each segment's tau, one word a cell for both
 * tables: the piece p whose start a is the last <= the cell's start (bits 0-29), bit 30 if the
 * next piece starts inside the cell, so that the piece of tau there is p + (tau >= a_{p+1}) (the
 * table's own a; exact comparisons: the cells' edges and the starts have few bits), and bit 31
 * (search) where two pieces start inside, where the two tables' starts disagree, or p >= 2^30. */
#define TMK_ARCLEN_UCELL_NEXT 0x40000000u
#define TMK_ARCLEN_UCELL_P 0x3fffffffu
#define TMK_ARCLEN_CELL_SEARCH 0x80000000u
#define TMK_ARCLEN_CELL(S, name) typedef struct name { uint32_t p; S c1; } name
TMK_ARCLEN_CELL(float, tmk_arclen_cell_f32);
TMK_ARCLEN_CELL(double, tmk_arclen_cell_f64);
/* The layout the ISA headers' cell gathers (vf_cells, vd_cells) read. */
TMK_STATIC_ASSERT(sizeof(tmk_arclen_cell_f32) == 8 && offsetof(tmk_arclen_cell_f32, c1) == 4,
                  "f32 cells: words p, c1");
TMK_STATIC_ASSERT(sizeof(tmk_arclen_cell_f64) == 16 && offsetof(tmk_arclen_cell_f64, c1) == 8,
                  "f64 cells: p, padding, c1");
#define TMK_ARCLEN_TAB(S, CELL, name)                                                           \
    typedef struct name {                                                                      \
        const S *rows;         /* npieces rows, then a sentinel row (a = cum = +inf) */        \
        const uint32_t *first; /* nseg + 1 */                                                  \
        const CELL *grid;      /* ngrid cells, cell g from arc length g * length / ngrid */    \
        size_t npieces, ngrid;                                                                 \
        S length, grid_scale;  /* grid_scale = ngrid / length (0 for length 0) */              \
        S unit, unit_inv;      /* lengths in rows, grid and length are arc lengths times unit, \
                                  a power of 2 (float's tables of curves shorter than 1) */     \
        S grid_last;           /* ngrid - 1 rounded down to S (ngrid <= 2^30) */               \
        S nseg_down, last_down; /* nseg, nseg - 1 as TMK_CURVE_SIG takes them */               \
        const uint32_t *ugrid; /* length at u's: 2^ulog cells a segment in tau (both tables'), \
                                  cell (s, j) from tau = j 2^-ulog (TMK_ARCLEN_UCELL_*) */     \
        unsigned ulog;                                                                         \
        S ucells;              /* 2^ulog */                                                    \
    } name
TMK_ARCLEN_TAB(float, tmk_arclen_cell_f32, tmk_arclen_f32);
TMK_ARCLEN_TAB(double, tmk_arclen_cell_f64, tmk_arclen_f64);
#define TMK_ARCLEN(sfx) TMK_XCAT(tmk_arclen_, sfx)
/* s[i] = arc length at u[i]; u[i] from s[i]; and nout >= 2 samples at arc lengths i * length /
 * (nout - 1) through the curve kernel (coeffs and dim as TMK_CURVE_SIG). s may equal u exactly. */
#define TMK_ARCLEN_AT_SIG(name, S, TAB) void name(const TAB *TMK_RESTRICT tab, const S *u, S *s, size_t n)
#define TMK_ARCLEN_U_SIG(name, S, TAB) void name(const TAB *TMK_RESTRICT tab, const S *s, S *u, size_t n)
#define TMK_ARCLEN_SAMPLE_SIG(name, S, TAB)                                                    \
    void name(const TAB *TMK_RESTRICT tab, const S *TMK_RESTRICT coeffs, size_t dim, size_t nout, \
              int nderiv, S *const *out, size_t out_stride)

/* The arc-length builder's dense steps (src/curve_arclen.c decides, the kernels compute), on the
 * 21 Chebyshev-Lobatto nodes of a piece [a, a + h] of a segment whose derivative is C' = vscale
 * ((e2 t + e1) t + e0): stage 0, the speed at the even nodes and the coarse (10th-degree)
 * coefficients; stage 1, the odd nodes, the fine (20th-degree) coefficients by parity and the
 * length; stage 2, the arc length at the nodes, its polynomials, the inverse and its errors. Each
 * lane does one piece's operations in the scalar order, products and sums rounded apart (no FMA),
 * so that the tables do not depend on the ISA. Matrices by columns, padded to even lengths. */
#define TMK_ARCLEN_NODES 21 /* and the sizes below: NC = 11 even, MC = 10 odd coefficients */
typedef struct tmk_arclen_mats {
    double tev[12], tod[12];  /* the even and the odd nodes in [0, 1], padded */
    double dct_c[11][12];     /* coarse coefficients from the even speeds */
    double dct_e[11][12];     /* fine even coefficients from v_j + v_{20-j} (j < 10) and v_10 */
    double dct_o[10][10];     /* fine odd ones from v_j - v_{20-j} */
    double int_e[11][12];     /* the integrals from -1 to node j <= 10 of the even and the odd */
    double int_o[10][12];     /*   parts, from the fine coefficients */
    double conv_e[11][12];    /* the antiderivative's odd powers from the even coefficients */
    double conv_o[10][10];    /*   and its even powers (above 0) from the odd ones */
    double conv0[21];         /* its constant term from all 21 */
    double conv32[7][8];      /* float's: powers 0..7 from the first 7 coarse coefficients */
    double wint[22];          /* 1 / (1 - k^2) for even k <= 20, else 0: half the integral of T_k */
    double xn[21], gap[20], gapmin[20]; /* the nodes in x, the gaps x_{j+1} - x_j, min of j's two */
    double unit32, unit32_inv;          /* the float table's unit (a power of 2) and its inverse */
    int qn[6], ck32[15], ck64[7];       /* the inverse's nodes; the nodes float's and double's check */
} tmk_arclen_mats;
/* One try, its inputs and each stage's outputs; the arrays are padded to multiples of four (the
 * kernels move them four at a time, vd_fetch4 and vd_put4). */
typedef struct tmk_arclen_piece {
    const double *e;           /* in: e2[0..dim), e1[0..dim), e0[0..dim) */
    double in[4];              /* in: a, h, vscale (and a spare) */
    double ve[12], cc[12];     /* stage 0: the even speeds, the coarse coefficients, */
    double t0[8];              /*   their tail's numbers (TMK_ARCLEN_TAIL_*) and h half their integral */
    double v[24], ce[12], co[12], len[4]; /* stage 1: all 21 speeds, the fine ones by parity, the length, */
    double t1[8];              /*   the fine tail's numbers and float's bound over h (TMK_ARCLEN_TAIL_*) */
    double y[24];              /* stage 2: 2 L(x_j) / len - 1 at the nodes, */
    double c64[24], c32[8];    /*   the polynomials scaled (c32 also rounded to float), */
    double abs64[4], abs32[4]; /*   the sums of their |c_j| (c32's over unit32), */
    double q64[8], q32[8];     /*   the inverse through the nodes qn (q32 rounded to float), */
    double dx32[16], w32[16];  /*   at the nodes ck32 |x(e_j) - x_j| and h/2 vhi_j that (vhi: 1.5 */
                               /*   times the largest speed of j and its neighbours), */
    double dx64[8], bdx64[8], vlo64[8]; /* and at ck64 the same dx, B dx (B: the slope bound), vlo */
    double fin64[8];           /*   and h B dx^2 after the Newton steps (dx <- B / (2 vlo) dx^2) */
} tmk_arclen_piece;
/* The numbers of a tail of coefficients c_0 .. c_M (t0: M = 10, the coarse; t1: M = 20, the fine),
 * from which src/curve_arclen.c's tail_error decides: E = max(|c_M|, |c_{M-1}|), E2 the same of
 * c_{M-4}, c_{M-5}, 2^-46 (|c_0| + |c_1|), r = (E / E2)^(1/4) and 0.5 h E (r / (1 - r) + 0.05)
 * (left to right, any value where E2 = 0); then in t0 h times half the coarse integral, in t1 a
 * bound over h of the integral of the fine less the coarse truncated to float's degree (from its
 * antiderivative's Chebyshev coefficients). */
enum { TMK_ARCLEN_TAIL_E, TMK_ARCLEN_TAIL_E2, TMK_ARCLEN_TAIL_FLOOR, TMK_ARCLEN_TAIL_R, TMK_ARCLEN_TAIL_ERR,
       TMK_ARCLEN_TAIL_MORE };
/* The stages of pieces[idx[i]], i < n. */
#define TMK_ARCLEN_STAGE_SIG(name)                                                              \
    void name(const tmk_arclen_mats *TMK_RESTRICT m, size_t dim, int stage,                    \
              tmk_arclen_piece *pieces, const size_t *idx, size_t n)

/* Kernel kinds, listed once: X(ENUM, kernel, name) for each, in tmk_kind order (tmk.h spells the
 * public enum out; the assertions below keep the two in step). kernel names the kind's loops in
 * kernels/ (tmk_direct_<kernel>_f32_<isa>), name is tmk_kind_name's string. */
#define TMK_KIND_LIST(X)                                      \
    X(GENERAL, general, "general")                            \
    X(QUADRATIC, quadratic, "quadratic")                      \
    X(LINEAR, linear, "linear")                               \
    X(CARDINAL, cardinal, "cardinal")                         \
    X(CARDINAL_DERIVATIVE, dcardinal, "cardinal_derivative") \
    X(BSPLINE, bspline, "bspline")                            \
    X(BEZIER, bezier, "bezier")                               \
    X(HERMITE, hermite, "hermite")
#define TMK_NKINDS ((int)TMK_KIND_COUNT)
enum tmk_kind_position_ {
#define TMK_KIND_POS_(E, k, s) TMK_KIND_POS_##E,
    TMK_KIND_LIST(TMK_KIND_POS_)
#undef TMK_KIND_POS_
    TMK_KIND_POS_COUNT_
};
#define TMK_KIND_SAME_(E, k, s) TMK_STATIC_ASSERT((int)TMK_KIND_POS_##E == (int)TMK_KIND_##E, "TMK_KIND_LIST order differs from tmk_kind");
TMK_KIND_LIST(TMK_KIND_SAME_)
#undef TMK_KIND_SAME_
TMK_STATIC_ASSERT((int)TMK_KIND_POS_COUNT_ == (int)TMK_KIND_COUNT, "TMK_KIND_LIST misses a tmk_kind");

/* One element type's kernels; per-kind arrays are indexed by tmk_kind. */
#define TMK_KERNEL_PART(S, KNOTS, TAB, name)                                                   \
    typedef struct name {                                                                      \
        TMK_DIRECT_SIG((*direct[TMK_NKINDS]), S);                                              \
        TMK_BATCHED_SIG((*batched[TMK_NKINDS]), S, KNOTS);                                     \
        TMK_LUT_SIG((*lut), S);                                                                \
        TMK_SPLINE_SIG((*spline[TMK_NKINDS]), S);                                              \
        TMK_SPLINE_BATCHED_SIG((*spline_batched[TMK_NKINDS]), S);                              \
        TMK_SAMPLE_SIG((*sample), S);                                                          \
        TMK_CURVE_SIG((*curve), S);                                                            \
        TMK_ARCLEN_AT_SIG((*arclen_at), S, TAB);                                               \
        TMK_ARCLEN_U_SIG((*arclen_u), S, TAB);                                                 \
        TMK_ARCLEN_SAMPLE_SIG((*arclen_sample), S, TAB);                                       \
    } name
TMK_KERNEL_PART(float, tmk_knots_f32, tmk_arclen_f32, tmk_kernels_f32_part);
TMK_KERNEL_PART(double, tmk_knots_f64, tmk_arclen_f64, tmk_kernels_f64_part);

/* One ISA's kernels. fused: its multiply-adds round once (avx2, avx512, neon) or twice (scalar,
 * sse2); the ISAs of one fusedness agree bit for bit (tmk.h), and the tests check this flag. */
typedef struct tmk_kernels {
    tmk_isa isa;
    int fused;
    const tmk_kernels_f32_part *f32;
    const tmk_kernels_f64_part *f64;
    TMK_ARCLEN_STAGE_SIG((*arclen_stage));
} tmk_kernels;

/* Table layout, shared by every ISA because a table outlives ISA selection: row i is
 * w_0(t_i) .. w_3(t_i) followed by d_j = w_j(t_{i+1}) - w_j(t_i), both rounded once from long
 * double, so one 32-byte (float) or 64-byte (double) load brings everything a sample needs and the
 * lerp is one FMA a weight. The last row has d = 0 and is never the base of an interpolation. */
#define TMK_LUT_ROW_WIDTH 8
#define TMK_LUT_ALIGN 64

/* Direct calls whose output is at least this many samples stream it with non-temporal stores:
 * 24 bytes a sample, so 2^21 samples move 48 MiB, well past any last-level cache a core sees
 * (measured with bench/, see README). */
#ifndef TMK_STREAM_MIN_N /* overridable for measuring where it belongs */
#define TMK_STREAM_MIN_N ((size_t)1 << 21)
#endif

/* Vectors a pass of the steady-state loops (scripts/ divides instruction counts by them): direct,
 * direct past TMK_STREAM_MIN_N, and the table. The batched loop's is VF_BATCH_UNROLL, per ISA. */
#define TMK_UNROLL_DIRECT 4
#define TMK_UNROLL_DIRECT_STREAM 2
#define TMK_UNROLL_LUT 2

/* Kernel tables, NULL-free only for the ISAs compiled in (TMK_HAVE_<ISA>). */
extern const tmk_kernels tmk_kernels_scalar;
extern const tmk_kernels tmk_kernels_sse2;
extern const tmk_kernels tmk_kernels_avx2;
extern const tmk_kernels tmk_kernels_avx512;
extern const tmk_kernels tmk_kernels_neon;

#ifdef __cplusplus
}
#endif

#endif /* TMK_KERNEL_ABI_H */
