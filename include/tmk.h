/* tmk.h -- the whole public API of tmk: cubic curves in matrix form over structure-of-arrays batches. */
#ifndef TMK_H
#define TMK_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && defined(TMK_BUILDING_DLL)
#define TMK_API __declspec(dllexport)
#elif defined(__GNUC__)
#define TMK_API __attribute__((visibility("default")))
#else
#define TMK_API
#endif

/* Marks pointer parameters that must never be NULL (by position, from 1), so that passing NULL
 * warns at compile time (-Wnonnull, in -Wall) where the compiler supports it. Only parameters
 * without a documented NULL status carry it: the others return TMK_ERR_NULL (or a documented value)
 * at run time, and calls may rely on that. */
#if defined(__GNUC__) || defined(__clang__)
#define TMK_NONNULL(...) __attribute__((nonnull(__VA_ARGS__)))
#else
#define TMK_NONNULL(...)
#endif

#define TMK_VERSION_MAJOR 0
#define TMK_VERSION_MINOR 2
#define TMK_VERSION_PATCH 0
/* The version as one number, MAJOR * 10000 + MINOR * 100 + PATCH, for compile-time checks. */
#define TMK_VERSION (TMK_VERSION_MAJOR * 10000 + TMK_VERSION_MINOR * 100 + TMK_VERSION_PATCH)

/* The version of the library actually linked, as "MAJOR.MINOR.PATCH"; never NULL.
 * 0.2.0 adds the curve layer (tmk_curve_*) and arc length; its cardinal, cardinal_derivative and
 * bspline kernels take fewer register copies and round differently in the last bits than 0.1.0
 * (every ISA together, same fusedness groups, same accuracy contract); every other result is
 * unchanged bit for bit. */
TMK_API const char *tmk_version(void);

/*
 * Overview
 * --------
 * A cubic segment is value(t) = [t^3 t^2 t 1] * M * [k0 k1 k2 k3]^T. Every curve type is just its
 * 4x4 matrix M (a tmk_basis); the knots come as four arrays (structure of arrays), so sample i
 * uses knots k[0][i] .. k[3][i] and parameter t[i].
 *
 * Argument checks (every evaluation function), in this order:
 *   1. n == 0 returns TMK_OK whatever the pointers (batched: also nchannels == 0).
 *   2. A NULL pointer that would be used returns TMK_ERR_NULL (batched: the basis, t, channels and
 *      out arrays first; the per-channel pointers after step 3, since the channel arrays can only
 *      be read once nchannels is known to be sane).
 *   3. A count whose byte size would overflow (n > PTRDIFF_MAX / sizeof(element), and for batched
 *      nchannels > PTRDIFF_MAX / sizeof(tmk_knots_f32)) returns TMK_ERR_SIZE.
 *   4. Overlaps return TMK_ERR_OVERLAP. An output may be exactly the same array as one of its own
 *      inputs (in place): for direct and table calls, out may equal t or a knot array; for batched
 *      calls, out[c] may equal one of channel c's own knot arrays. Every other overlap -- partial,
 *      or (batched) with t, with another channel's inputs, or with another output, exact or
 *      partial -- is refused.
 *   5. A dispatched call (everything but tmk_eval_reference_f32) returns TMK_ERR_UNSUPPORTED when
 *      TMK_ISA named an ISA that cannot run here and no tmk_isa_select has succeeded since.
 * A refused call writes nothing. Any alignment works; nothing is written outside out[0..n).
 * Evaluation calls never allocate, lock or print, and are safe to call from many threads at once.
 *
 * Accuracy contract (float32, every path but the table, every ISA and kernel kind), in the
 * default floating-point environment (round to nearest, no flush-to-zero), for finite inputs
 * whose knots |k_j| and terms max(1,|t|)^(3-r) |M_rj| max(1,|k_j|) all stay below FLT_MAX/64
 * (so that no intermediate -- a weight, a knot difference -- can overflow), whose nonzero basis
 * entries have magnitudes in [2^-100, 2^100] (so that rounding M to float is a relative error),
 * and, for tmk_eval_reference_f32 (which forms t^3 first, as written), |t|^3 < FLT_MAX/64, where
 * exact is the exact value for the given float inputs and the double basis entries:
 *     |out - exact| <= 2^-20 * sum_j |k_j| sum_r |t|^(3-r) |M_rj| + U,
 *     U = 2^-140 * (1 + |t|)^3 * (1 + sum_j |k_j| (1 + sum_r |M_rj|)).
 * U is the underflow term: a subnormal intermediate carries an absolute rounding error of up to
 * 2^-150 that the knots multiply (on every path, the reference included), and that the
 * coefficient-form kinds multiply by powers of t outside [0,1]. Away from subnormals U is
 * negligible and the first term is the whole bound.
 * Table, for t in [0,1] and |k_j|, max(1,|k_j|) sum_r |M_rj| < FLT_MAX/64, with
 * E = tmk_lut_weight_error(lut):
 *     |out - exact| <= E * sum_j |k_j| + 2^-19 * sum_j |k_j| sum_r |M_rj| + U.
 * Non-finite inputs: NaN in t, or in a knot whose column of M is not all zero, gives NaN on every
 * path. +-Inf inputs and inputs past the range above may give any value, +-Inf or NaN, but never a
 * crash, a trap or an access outside the arrays.
 *
 * Bit-for-bit agreement: every ISA of one fusedness runs the same operations in the same order,
 * so scalar and sse2 (separate multiply and add) agree with each other bit for bit, and avx2,
 * avx512 and neon (fused multiply-add) agree with each other bit for bit -- NaN sign and payload
 * aside (AArch64's fused multiply-subtract negates a NaN operand, x86's passes it through). Batched and spline
 * results equal direct results bit for bit on the same ISA when the call takes the same kernel
 * kind (see tmk_kind below: the kind depends on the basis, the call's size, the number of
 * channels and tmk_specialize).
 */

typedef enum tmk_status {
    TMK_OK = 0,
    TMK_ERR_NULL = 1,        /* a required pointer is NULL while there is work to do */
    TMK_ERR_SIZE = 2,        /* a count or table size is out of range */
    TMK_ERR_OVERLAP = 3,     /* an output partially overlaps an input or another output */
    TMK_ERR_UNSUPPORTED = 4, /* ISA not built in, not supported by this CPU, or unknown */
    TMK_ERR_NOMEM = 5,
    TMK_ERR_DOMAIN = 6,      /* a basis entry or curve point is NaN or infinite where a finite one is required */
    TMK_ERR_INVALID = 7      /* an argument is outside its documented set of values */
} tmk_status;

/* A short English description of status; never NULL, also for unknown values. */
TMK_API const char *tmk_status_string(tmk_status status);

/* ---- Bases ----------------------------------------------------------------------------------- */

/* value = [t^3 t^2 t 1] * m * [k0 k1 k2 k3]^T ; row r multiplies t^(3-r), column j knot j */
typedef struct tmk_basis { double m[4][4]; } tmk_basis;

/* Cubic Bezier: knots are the four control points; the curve runs from k0 (t=0) to k3 (t=1). */
TMK_API tmk_basis tmk_basis_bezier(void);
/* Catmull-Rom: the curve runs from k1 to k2; identical, bit for bit, to tmk_basis_cardinal(0.5). */
TMK_API tmk_basis tmk_basis_catmull_rom(void);
/* Cardinal spline with tension c in Tom Duff's convention (c = 0: straight line from k1 to k2,
 * c = 0.5: Catmull-Rom): [[-c,2-c,c-2,c],[2c,c-3,3-2c,-c],[-c,0,c,0],[0,1,0,0]]. Any c is accepted;
 * a non-finite c gives a non-finite basis. */
TMK_API tmk_basis tmk_basis_cardinal(double c);
/* Uniform cubic B-spline, 1/6 [[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]]. */
TMK_API tmk_basis tmk_basis_bspline(void);
/* Cubic Hermite, knots (p0, p1, m0, m1): [[2,-2,1,1],[-3,3,-2,-1],[0,0,1,0],[1,0,0,0]]. */
TMK_API tmk_basis tmk_basis_hermite(void);
/* The basis of d/dt of m's curve (a quadratic: its first row is zero); applied twice it gives the
 * second derivative. m must not be NULL. */
TMK_API tmk_basis tmk_basis_derivative(const tmk_basis *m) TMK_NONNULL(1);

/* ---- Kernel kinds ------------------------------------------------------------------------- */
/* A general 4x4 basis costs 16 multiply-adds a sample. The evaluation calls recognise structure in
 * the basis once per call and, where they find it, run a kernel that needs fewer operations, with
 * the same accuracy contract (stated with the basis's entries): */
typedef enum tmk_kind {
    TMK_KIND_GENERAL = 0,          /* any matrix: weights by Horner, then the dot */
    TMK_KIND_QUADRATIC,            /* first row zero (every derivative basis); equals general bit for bit for finite t */
    TMK_KIND_LINEAR,               /* first two rows zero (second derivatives); likewise */
    TMK_KIND_CARDINAL,             /* exactly tmk_basis_cardinal(c) with |c| <= 1, Catmull-Rom included */
    TMK_KIND_CARDINAL_DERIVATIVE,  /* exactly tmk_basis_derivative(&cardinal(c)) with |c| <= 1 */
    TMK_KIND_BSPLINE,              /* exactly tmk_basis_bspline() */
    TMK_KIND_BEZIER,               /* exactly tmk_basis_bezier() */
    TMK_KIND_HERMITE,              /* exactly tmk_basis_hermite() */
    TMK_KIND_COUNT
} tmk_kind;

/* The kind the evaluation calls use for m (entries compared by value, so a matrix one ulp away
 * from a built-in basis is general). TMK_KIND_GENERAL for NULL. */
TMK_API tmk_kind tmk_basis_kind(const tmk_basis *m);
/* "general" "quadratic" "linear" "cardinal" "cardinal_derivative" "bspline" "bezier" "hermite";
 * "unknown" for other values; never NULL. */
TMK_API const char *tmk_kind_name(tmk_kind kind);
/* Calls with fewer samples (batched: channel-samples) than this take the general kernel: below it,
 * recognising the basis costs more than the specialised kernel saves. Batched calls with two or
 * more channels share the per-sample weights among the channels, so for the coefficient-form
 * kinds (cardinal, bspline, bezier, hermite) they take the general kernel, and for
 * cardinal_derivative the quadratic one: 4 multiply-adds a channel-sample beat a formula per
 * channel. Single-channel batched calls and every direct and spline call take the basis's kind. */
#define TMK_SPECIALIZE_MIN_N 128
/* Process-wide switch, for tests and benchmarks: 0 makes every call take the general kernel, 1
 * (the default) lets calls specialise, any other value only asks. Returns the previous setting.
 * Thread-safe (an atomic); calls already running finish as they started. Results may change in
 * the last bits with the kind, never beyond the accuracy contract. */
TMK_API int tmk_specialize(int enable);

/* ---- Evaluation ------------------------------------------------------------------------------ */

typedef struct tmk_knots_f32 { const float *k[4]; } tmk_knots_f32; /* k[j][i]: knot j of sample i */

/* The literal formula, as a yardstick: [t^3 t^2 t 1] built in float, multiplied by M rounded to
 * float, dotted with the knots, in plain scalar code that is never vectorized nor dispatched.
 * Arguments and statuses as in the overview (steps 1-4). */
TMK_API tmk_status tmk_eval_reference_f32(const tmk_basis *m, const float *t, tmk_knots_f32 knots,
                                          float *out, size_t n);

/* Direct strategy: out[i] = value at t[i] with knots knots.k[j][i], computed by the active ISA's
 * kernel. Any t is accepted (outside [0,1] the cubic extrapolates). Statuses as in the overview. */
TMK_API tmk_status tmk_eval_f32(const tmk_basis *m, const float *t, tmk_knots_f32 knots, float *out,
                                size_t n);

/* Batched strategy: nchannels knot sets share the t array; the weights t*M are computed once per
 * sample and applied to every channel; out[c][i] receives channel c at t[i]. channels and out are
 * arrays of nchannels entries. Statuses as in the overview. */
TMK_API tmk_status tmk_eval_batched_f32(const tmk_basis *m, const float *t,
                                        const tmk_knots_f32 *channels, float *const *out,
                                        size_t nchannels, size_t n);

/* ---- Double precision ------------------------------------------------------------------------ */
/* Every float32 entry point has a float64 twin with the same semantics and the accuracy contract
 * with 2^-49 in place of 2^-20, 2^-48 in place of 2^-19 and 2^-1060 in place of 2^-140 (DBL_MAX/64
 * in place of FLT_MAX/64, any finite basis entries: they are used as given); the size limit is
 * n <= PTRDIFF_MAX / sizeof(double). */

typedef struct tmk_knots_f64 { const double *k[4]; } tmk_knots_f64; /* k[j][i]: knot j of sample i */

TMK_API tmk_status tmk_eval_reference_f64(const tmk_basis *m, const double *t, tmk_knots_f64 knots,
                                          double *out, size_t n);
TMK_API tmk_status tmk_eval_f64(const tmk_basis *m, const double *t, tmk_knots_f64 knots,
                                double *out, size_t n);
TMK_API tmk_status tmk_eval_batched_f64(const tmk_basis *m, const double *t,
                                        const tmk_knots_f64 *channels, double *const *out,
                                        size_t nchannels, size_t n);

/* ---- Whole splines -------------------------------------------------------------------------- */
/* A spline of npoints control values (one channel, or one array per channel) and nseg segments:
 * segment s (0 <= s < nseg) uses points[s*step + j], j = 0..3, so nseg = (npoints - 4)/step + 1.
 * step 1: Catmull-Rom, cardinal, B-spline chains; step 3: Bezier chains sharing end points.
 * A parameter u is clamped to [0, nseg]; s = min(floor(u), nseg - 1) and t = u - s, so u = nseg is
 * the end of the last segment (t = 1). NaN u gives NaN and never indexes outside points; +-Inf
 * clamp. u need not be sorted. Accuracy: the segment contract above, applied to segment s at t.
 * A float u resolves a segment only to ulp(u): splines beyond about 2^16 segments want the f64
 * functions. Shape errors (TMK_ERR_SIZE, checked after NULL as in the overview): npoints < 4,
 * step == 0, (npoints - 4) not a multiple of step, or nseg >= 2^31. Overlaps: out may be exactly u
 * (in place, single-channel call only) but must not overlap points at all; in the batched call
 * out[c] must not overlap u, any channel's points or another output. */
TMK_API tmk_status tmk_spline_eval_f32(const tmk_basis *m, size_t step, const float *points, size_t npoints,
                                       const float *u, float *out, size_t n);
/* channel c's control values are points[c][0..npoints); callers hold them as `const float *pts[C]` */
TMK_API tmk_status tmk_spline_eval_batched_f32(const tmk_basis *m, size_t step, const float *const *points,
                                               size_t npoints, const float *u, float *const *out,
                                               size_t nchannels, size_t n);
/* per_segment samples per segment at t = j/per_segment, then the end point: nout = nseg*per_segment + 1.
 * Sample s*per_segment + j is segment s at t = j * (1/per_segment) (Horner on per-segment power-
 * basis coefficients); the last is the curve's end. Accuracy: the segment contract plus
 * 2^-21 * sum_j |k_j| sum_r |M_rj| (f64: 2^-50) of the exact value at the real t = j/per_segment.
 * TMK_ERR_SIZE also when per_segment == 0, per_segment > 2^24 (f64: 2^53), or nout differs from
 * nseg*per_segment + 1 (computed without overflow). out must not overlap points. nout == 0 is
 * TMK_OK, writing nothing. */
TMK_API tmk_status tmk_spline_sample_f32(const tmk_basis *m, size_t step, const float *points, size_t npoints,
                                         size_t per_segment, float *out, size_t nout);
TMK_API tmk_status tmk_spline_eval_f64(const tmk_basis *m, size_t step, const double *points, size_t npoints,
                                       const double *u, double *out, size_t n);
TMK_API tmk_status tmk_spline_eval_batched_f64(const tmk_basis *m, size_t step, const double *const *points,
                                               size_t npoints, const double *u, double *const *out,
                                               size_t nchannels, size_t n);
TMK_API tmk_status tmk_spline_sample_f64(const tmk_basis *m, size_t step, const double *points, size_t npoints,
                                         size_t per_segment, double *out, size_t nout);

/* ---- Lookup table ---------------------------------------------------------------------------- */

/* An immutable table of the weights t*M at t_i = i/(entries-1), i = 0 .. entries-1, computed in
 * long double and stored once, in float and in double, in a layout every ISA's kernel reads. Safe
 * to share between threads. */
typedef struct tmk_lut tmk_lut;

/* Builds a table for m with 2 <= entries <= TMK_LUT_MAX_ENTRIES.
 * Returns TMK_ERR_NULL (m or lut NULL), TMK_ERR_SIZE (entries out of range), TMK_ERR_DOMAIN (an
 * entry of m is NaN or infinite), TMK_ERR_NOMEM, or TMK_OK. *lut = NULL on failure (when lut is
 * not NULL). */
#define TMK_LUT_MAX_ENTRIES ((size_t)1 << 20)
TMK_API tmk_status tmk_lut_create(const tmk_basis *m, size_t entries, tmk_lut **lut); /* *lut = NULL on failure */
TMK_API void tmk_lut_destroy(tmk_lut *lut);               /* NULL is fine */
/* An upper bound E on |w_j(t) - w^_j(t)| over t in [0,1] and every j, where w^_j is the exact
 * linear interpolation between exact rows: the interpolation error alone (rounding is covered by
 * the accuracy contract): the classical h^2/8 * max_j max_t |w_j''(t)| with h = 1/(entries-1),
 * rounded up, so E <= 1.5 * h^2/8 * max_j max_t |w_j''(t)|. NaN for NULL. */
TMK_API double tmk_lut_weight_error(const tmk_lut *lut);  /* NaN for NULL */
/* The number of entries lut was built with; 0 for NULL. */
TMK_API size_t tmk_lut_entries(const tmk_lut *lut);
/* Table strategy: t is clamped to [0,1] (+-Inf and huge values clamp; NaN gives NaN), the two rows
 * around it are interpolated linearly and dotted with the knots. No t can index outside the table.
 * Statuses as in the overview (lut counts as a required pointer). */
TMK_API tmk_status tmk_eval_lut_f32(const tmk_lut *lut, const float *t, tmk_knots_f32 knots,
                                    float *out, size_t n);
/* The same from the table's double rows (stored beside the float rows; E bounds both). */
TMK_API tmk_status tmk_eval_lut_f64(const tmk_lut *lut, const double *t, tmk_knots_f64 knots,
                                    double *out, size_t n);

/* ---- Curves ------------------------------------------------------------------------------------ */
/* A curve object holds a whole curve as users hold it: points interleaved (x0 y0 z0 x1 ...) or in
 * an array of structs, open, through its end points or closed, Catmull-Rom with uniform,
 * centripetal or chordal parameterisation, B-spline, Bezier chain, Hermite or any basis. create
 * computes every segment's power-basis coefficients once, in double (kept in float and in
 * double), so evaluation is Horner on four coefficients a coordinate: value, and the first and
 * second derivatives d/du for 2 and 2 more multiply-adds, in one pass, interleaved out. */
typedef struct tmk_curve tmk_curve;   /* immutable after create; safe to share between threads */
typedef enum tmk_curve_kind {
    TMK_CURVE_CATMULL_ROM = 0, /* interpolating; spec.alpha picks the parameterisation */
    TMK_CURVE_BSPLINE,         /* cubic B-spline (approximating) */
    TMK_CURVE_BEZIER,          /* cubic Bezier chain */
    TMK_CURVE_HERMITE,         /* points alternate value and tangent: p0 m0 p1 m1 ... */
    TMK_CURVE_BASIS            /* spec.basis with spec.step */
} tmk_curve_kind;
typedef enum tmk_curve_ends {
    TMK_ENDS_OPEN = 0,  /* no points added */
    TMK_ENDS_THROUGH,   /* the curve starts at the first point and ends at the last (see below) */
    TMK_ENDS_CLOSED     /* periodic: point indices wrap modulo N */
} tmk_curve_ends;
#define TMK_CURVE_MAX_DIM 16
#define TMK_CURVE_ARC_LENGTH 1u   /* spec.flags: also build the arc-length tables */
typedef struct tmk_curve_spec {
    tmk_curve_kind kind;
    tmk_curve_ends ends;
    double alpha;            /* Catmull-Rom only (not read otherwise): 0 uniform, 0.5 centripetal,
                                1 chordal; any value in [0, 1] */
    const tmk_basis *basis;  /* TMK_CURVE_BASIS only (not read otherwise) */
    size_t step;             /* TMK_CURVE_BASIS only */
    size_t dim;              /* coordinates a point: 1 .. TMK_CURVE_MAX_DIM */
    unsigned flags;          /* 0 or TMK_CURVE_ARC_LENGTH */
} tmk_curve_spec;

/*
 * Segments, for N = npoints points p_0 .. p_{N-1} (indices modulo N for CLOSED); a count that does
 * not fit its kind's rule is TMK_ERR_SIZE, as is nseg >= 2^31:
 *   Catmull-Rom  OPEN: nseg = N-3 (N >= 4), segment s from p_{s+1} to p_{s+2}, neighbours p_s and
 *                p_{s+3}. THROUGH: nseg = N-1 (N >= 2), with reflected end points p_{-1} = 2p_0 - p_1
 *                and p_N = 2p_{N-1} - p_{N-2}; segment s from p_s to p_{s+1}. CLOSED: nseg = N
 *                (N >= 3), segment s from p_s to p_{s+1}, neighbours p_{s-1}, p_{s+2}; u = 0 at p_0.
 *   B-spline     OPEN: uniform, nseg = N-3 (N >= 4), segment s on p_s .. p_{s+3}. THROUGH: clamped
 *                (open-uniform knots 0,0,0,0,1,...,N-3,N-3,N-3,N-3), nseg = N-3 (N >= 4): passes
 *                through p_0 and p_{N-1} with d/du = 3(p_1 - p_0) and 3(p_{N-1} - p_{N-2}) there;
 *                N = 4 is the Bezier curve. CLOSED: uniform, nseg = N (N >= 3), segment s on
 *                p_{s-1} .. p_{s+2}.
 *   Bezier       OPEN: nseg = (N-1)/3 (N = 1 mod 3, N >= 4), segment s on p_{3s} .. p_{3s+3}.
 *                CLOSED: nseg = N/3 (N = 0 mod 3, N >= 3), the last segment's fourth point is p_0.
 *                THROUGH: TMK_ERR_INVALID.
 *   Hermite      OPEN: N even, N >= 4, nseg = N/2 - 1; segment s is the Hermite cubic from p_{2s} to
 *                p_{2s+2} with tangents (per unit u) p_{2s+1} and p_{2s+3}. CLOSED: N even, N >= 4,
 *                nseg = N/2, indices modulo N. THROUGH: TMK_ERR_INVALID.
 *   basis        OPEN: nseg = (N-4)/step + 1 as tmk_spline_eval (step >= 1, N >= 4, N-4 a multiple
 *                of step), segment s on p_{s*step + j}, j = 0..3. CLOSED: N >= 4, N a multiple of
 *                step, nseg = N/step, indices modulo N. THROUGH: TMK_ERR_INVALID.
 * Catmull-Rom with alpha, on the segment from P1 to P2 with neighbours P0, P3 (after the rules
 * above): D_i = |P_{i+1} - P_i|^alpha, |.| the Euclidean norm over the dim coordinates (D_i = 1 for
 * alpha = 0, also for coincident points), per-unit-knot tangents
 *     m1 = (P1-P0)/D0 - (P2-P0)/(D0+D1) + (P2-P1)/D1,  m2 = (P2-P1)/D1 - (P3-P1)/(D1+D2) + (P3-P2)/D2,
 * and the segment is the cubic Hermite from P1 to P2 with tangents D1*m1 and D1*m2 over tau in
 * [0, 1] (the Barry-Goldman pyramid on the knots 0, D0, D0+D1, D0+D1+D2, mapped linearly onto
 * tau). alpha = 0 is tmk_basis_catmull_rom on P0..P3 (in exact arithmetic; the coefficients are
 * computed as m1 = (P1-P0) D1/(D0(D0+D1)) + (P2-P1) D0/(D1(D0+D1)), the same tangent without its
 * cancellation, and likewise m2). With alpha > 0, a D_i that a segment uses being 0 (coincident
 * consecutive points) is TMK_ERR_INVALID at create.
 *
 * Accuracy. With a_r the exact power-basis coefficients of a segment (value = sum_r a_r tau^r, in
 * real arithmetic from the given points) and tau in [0, 1], the built-in kinds (coefficients
 * formed from point differences, in double) give
 *     f32: |err| <= 2^-19 sum_r |a_r| (value), 2^-19 sum_r r |a_r| (d/du),
 *          2^-19 sum_r r^2 |a_r| (d2/du2);   f64: the same with 2^-44
 * (d2/du2 keeps the first derivative's terms: a_2 and a_3 can cancel to 0 -- a chordal
 * Catmull-Rom through collinear keys is a straight line -- while the differences and tangents
 * they are computed from do not, so rounding leaves d2/du2 a residue of the size of a_1's),
 * and the basis kind tmk.h's segment form at tau in [0, 1]: 2^-19 sum_j |k_j| sum_r |M_rj| (f32),
 * 2^-47 (f64), with tmk_basis_derivative's bases for the derivatives, k_j the segment's points.
 * Conditions: |P_{i+1} - P_i|^2 and D_i stay normal and finite, as do the coefficients (and, for
 * the basis kind, the terms of the segment contract above). Either precision evaluates a curve
 * made by either create; f32 evaluation of an f64 curve rounds its coefficients to float first
 * (the bound above holds against the f64 points' exact coefficients). Results agree bit for bit
 * within each fusedness group of ISAs (scalar = sse2, avx2 = avx512 = neon), whatever the dim.
 */

/* N = npoints points; coordinate d of point i is points[i*stride + d], stride >= dim (interleaved
 * xyz: stride = dim = 3; a point struct with padding: its size in elements). Only those elements
 * (d < dim) are read. The points are copied: the caller may free them after the call.
 * Checks, in this order: NULL spec, points or curve -> TMK_ERR_NULL; kind or ends outside the
 * enums -> TMK_ERR_INVALID; (basis kind) NULL spec->basis -> TMK_ERR_NULL; dim outside 1..16,
 * stride < dim, flags other than 0 or TMK_CURVE_ARC_LENGTH, (Catmull-Rom) alpha NaN or outside
 * [0, 1], THROUGH for Bezier/Hermite/basis -> TMK_ERR_INVALID; the point count, step == 0,
 * nseg >= 2^31, (N-1)*stride + dim elements overflowing (their bytes above PTRDIFF_MAX) ->
 * TMK_ERR_SIZE; a non-finite point coordinate or
 * basis entry -> TMK_ERR_DOMAIN; coincident points with alpha > 0 -> TMK_ERR_INVALID; then
 * TMK_ERR_NOMEM. *curve = NULL on failure (when curve is not NULL). create allocates one block
 * (six with TMK_CURVE_ARC_LENGTH, and temporary ones it frees), freed by destroy. */
TMK_API tmk_status tmk_curve_create_f32(const tmk_curve_spec *spec, const float *points,
                                        size_t npoints, size_t stride, tmk_curve **curve);
TMK_API tmk_status tmk_curve_create_f64(const tmk_curve_spec *spec, const double *points,
                                        size_t npoints, size_t stride, tmk_curve **curve);
TMK_API void tmk_curve_destroy(tmk_curve *curve);              /* NULL is fine */
TMK_API size_t tmk_curve_segments(const tmk_curve *curve);      /* nseg; 0 for NULL */
TMK_API size_t tmk_curve_dim(const tmk_curve *curve);           /* 0 for NULL */
/* Values and derivatives d/du of orders 0..nderiv (nderiv 0, 1 or 2) at n parameters u:
 * out[o] (an array of nderiv + 1 pointers) receives order o, point i's coordinate d at
 * out[o][i*out_stride + d], out_stride >= dim; only those elements (d < dim) are written, so
 * several orders may interleave in one array of structs (out[1] = out[0] + 3, out_stride 6).
 * u is clamped to [0, nseg]; s = min(floor(u), nseg - 1), tau = u - s; NaN u gives NaN in every
 * coordinate of every order of that point and never indexes outside the curve. Either precision
 * evaluates a curve made by either create (it keeps its coefficients in float and double).
 * Checks, in this order: n == 0 -> TMK_OK whatever else; NULL curve, u or out -> TMK_ERR_NULL;
 * nderiv outside 0..2 or out_stride < dim -> TMK_ERR_INVALID; NULL out[o] for o <= nderiv ->
 * TMK_ERR_NULL; (n-1)*out_stride + dim elements, or n of u, overflowing (their bytes above
 * PTRDIFF_MAX) -> TMK_ERR_SIZE; an output element overlapping
 * u or another output element -> TMK_ERR_OVERLAP (no in-place for curves); TMK_ERR_UNSUPPORTED as
 * the other dispatched calls. A refused call writes nothing. Evaluation never allocates, locks or
 * prints. */
TMK_API tmk_status tmk_curve_eval_f32(const tmk_curve *curve, const float *u, size_t n,
                                      int nderiv, float *const *out, size_t out_stride);
TMK_API tmk_status tmk_curve_eval_f64(const tmk_curve *curve, const double *u, size_t n,
                                      int nderiv, double *const *out, size_t out_stride);

/* ---- Arc length ---------------------------------------------------------------------------- */
/*
 * For curves created with spec.flags = TMK_CURVE_ARC_LENGTH (create then also builds the tables
 * below; without the flag create costs what it did, the calls below return TMK_ERR_INVALID and
 * tmk_curve_length NaN). L(u) is the arc length from u = 0: the integral over [0, u] of the
 * Euclidean norm (over the dim coordinates) of d/du.
 *
 * Method. At create, from the double coefficients whatever the create's precision, each segment
 * is split into pieces of tau (halved, or cut a quarter of the way towards an end where the speed
 * falls steeply, as it does before a sharp turn); on each the speed |C'| is sampled at 21
 * Chebyshev-Lobatto points, and the arc length over the piece stored as a polynomial in the
 * piece's variable (degree 21 for f64, from the interpolant through all 21 points; degree 7 for
 * f32, from the one through every other point, truncated), with a polynomial of its inverse
 * (degree 5 for both, through 6 of the points). A piece is split until its error estimate (f32:
 * the difference to the 21-point interpolant, integrated; f64: the Chebyshev tail, extrapolated
 * from its decay) is within a quarter of the bound, its coefficients are small enough for their
 * rounding, and the inverse, checked at the other 15 points, is within a quarter of the f32
 * u_at_length bound there by itself (f32), or close enough that the Newton steps below converge
 * to the f64 bound (f64). Where
 * the speed's square root is not smooth (cusps, isolated zeros) pieces shrink there only, until a
 * piece's whole length is within the bound. The tolerances are relative to a lower bound of the
 * length (three chords a segment, from the coefficients' differences), and never finer than
 * those for 2^-8 m, m = sum over the coordinates of |3 a_3| + |2 a_2| + |a_1| of the segment
 * (C' = 3 a_3 tau^2 + 2 a_2 tau + a_1): every segment is at least that long, so this floor costs
 * no accuracy, and it keeps the work bounded where the speed is at the coefficients' own rounding
 * (all points equal up to a basis's rounding: about 15 pieces a segment). A budget of 4096 pieces
 * tried a segment ends the work on inputs outside these conditions. The speed is computed from
 * C' scaled by a power of two, so curves of any size within double's range (coefficients of
 * 2^-1000 or 2^900) get their tables; the f32 calls cannot express lengths past FLT_MAX, and
 * their table is then linear. Piece lengths (21-point Clenshaw-Curtis) are summed
 * with Neumaier's compensation into the prefix sums, so 10^6 segments lose nothing visible.
 * The pieces of a few segments are tried a level of their trees at a time, one try a vector lane
 * of the active ISA (the speeds, coefficients, polynomials and inverse), each product and sum
 * rounded on its own: the tables are the same bits whichever ISA runs create.
 * Evaluation is a table look-up and a polynomial: length_at finds the piece in segment floor(u)
 * from a grid over the segment's u whose cells know their pieces (a power of 2 cells a segment, at
 * least its pieces on average) and evaluates its polynomial at the exactly computed piece
 * variable; u_at_length finds the
 * piece from a uniform grid over the arc length whose cells know their pieces (8 cells a piece
 * for f32, 4 for f64; sorted and random s alike) and evaluates the inverse polynomial: for f32
 * that is u (stored in u, clamped to [0, nseg]); for f64 it starts two Newton steps on the
 * arc-length polynomial, clamped to the piece. Evaluation allocates nothing and is thread-safe.
 *
 * Accuracy (against the exact arc length of the curve from the given points; length = the exact
 * total length), under tmk_curve_eval's conditions:
 *   tmk_curve_length:  relative error <= 1e-11.
 *   length_at:         |s - L(u)| <= 2^-21 length + ulp(s) (f32), 2^-40 length (f64).
 *   u_at_length:       |L(u) - s| <= 2^-18 length + ulp(u) v (f32), 2^-38 length + ulp(u) v (f64),
 *                      v the larger one-sided speed |C'| over [u - ulp(u), u + ulp(u)] (the speed
 *                      jumps at the joints of alpha > 0 curves): u is as good as its precision.
 *   sample_by_length:  point i is the curve at a u that meets the u_at_length bound for its target
 *                      length i * length / (nout - 1) (the first at u = 0, the last at u = nseg),
 *                      within tmk_curve_eval's bound there.
 * Degenerate curves the kinds accept (all points equal with alpha = 0, or a B-spline): length 0,
 * any u may be returned, sampling repeats the point. Cusps and isolated zero speed are fine.
 * The tables are those of the curve the double coefficients describe. TMK_CURVE_BASIS rounds its
 * coefficients relative to the points (tmk_curve_eval's bound for that kind): the bounds above hold
 * for the coefficients' curve, and against the points' exact curve only up to the arc length of
 * the difference: a segment's at most the norm over the coordinates of tmk_curve_eval's f64 bound
 * for d/du there (2^-47 sum_j |k_j| sum_r |M'_rj|, M' = tmk_basis_derivative of the basis). All
 * points p equal under tmk_basis_bspline()'s rounded entries, closed, give about 2^-55 |p| a
 * segment instead of 0.
 * Results agree bit for bit within each fusedness group of ISAs (scalar = sse2, avx2 = avx512 =
 * neon), whatever the order or position of the samples.
 *
 * Cost (measured on the development VM, see README): the pieces a segment, and so create's added
 * time and memory, depend on how smooth the curve is: Catmull-Rom alpha 0.5, dim 3, 10^3 points
 * on a smooth path one piece a segment, about 0.6-1.2 us and 500 bytes a point; points uniform in
 * a cube 4.1 pieces, about 1.5-2.3 us (AVX-512, Zen 5, by the VM's hour) to 3-4 us (AVX2, Zen 3)
 * and 2.1 KB a point, plus the first touch of the tables' pages. Without the flag create costs what it did.
 *
 * Checks, in tmk_curve_eval's order: n == 0 (nout == 0) -> TMK_OK whatever else; NULL curve, u,
 * s or out -> TMK_ERR_NULL; a curve without the flag -> TMK_ERR_INVALID; (sample_by_length)
 * nderiv outside 0..2 or out_stride < dim -> TMK_ERR_INVALID, NULL out[o] -> TMK_ERR_NULL; sizes
 * overflowing, and nout == 1 -> TMK_ERR_SIZE; s and u the same array exactly is allowed (in
 * place), any other overlap (and, for sampling, between the orders' outputs) -> TMK_ERR_OVERLAP;
 * TMK_ERR_UNSUPPORTED as the other dispatched calls. A refused call writes nothing. */
/* Total arc length: the integral over u in [0, nseg] of the Euclidean norm (over the dim
 * coordinates) of d/du; relative error <= 1e-11. NaN for NULL or a curve without the flag. */
TMK_API double tmk_curve_length(const tmk_curve *curve);
/* s[i] = arc length from u = 0 to u[i] (u clamped as tmk_curve_eval; NaN gives NaN). */
TMK_API tmk_status tmk_curve_length_at_f32(const tmk_curve *curve, const float *u, float *s, size_t n);
TMK_API tmk_status tmk_curve_length_at_f64(const tmk_curve *curve, const double *u, double *s, size_t n);
/* The inverse: u[i] with length_at(u[i]) = s[i]; s clamped to [0, length], NaN gives NaN. Where
 * the curve stands still over an interval of u, any u of that interval may be returned. */
TMK_API tmk_status tmk_curve_u_at_length_f32(const tmk_curve *curve, const float *s, float *u, size_t n);
TMK_API tmk_status tmk_curve_u_at_length_f64(const tmk_curve *curve, const double *s, double *u, size_t n);
/* Constant-speed sampling: nout points at arc lengths i * length / (nout - 1), i = 0 .. nout-1,
 * the first at u = 0 and the last at u = nseg exactly, values and derivatives d/du of orders
 * 0..nderiv laid out as tmk_curve_eval's out. nout == 0: TMK_OK, nothing written; nout == 1:
 * TMK_ERR_SIZE. */
TMK_API tmk_status tmk_curve_sample_by_length_f32(const tmk_curve *curve, size_t nout, int nderiv,
                                                  float *const *out, size_t out_stride);
TMK_API tmk_status tmk_curve_sample_by_length_f64(const tmk_curve *curve, size_t nout, int nderiv,
                                                  double *const *out, size_t out_stride);

/* ---- Instruction sets -------------------------------------------------------------------------- */

typedef enum tmk_isa { TMK_ISA_SCALAR = 0, TMK_ISA_SSE2, TMK_ISA_AVX2, TMK_ISA_AVX512, TMK_ISA_NEON, TMK_ISA_COUNT } tmk_isa;

/* The ISA that dispatched calls use now. On first use tmk picks the best available ISA, or the one
 * the environment variable TMK_ISA names (spelled as tmk_isa_name prints it). When TMK_ISA names an
 * unknown or unavailable ISA, this returns TMK_ISA_COUNT and every dispatched call returns
 * TMK_ERR_UNSUPPORTED until tmk_isa_select succeeds: loud, never a silent fallback. */
TMK_API tmk_isa tmk_isa_active(void);
/* 1 if isa is built in AND supported by this CPU and OS, else 0 (also for out-of-range values).
 * The scalar ISA is always available. */
TMK_API int tmk_isa_available(tmk_isa isa);               /* built in AND supported by this CPU and OS */
/* Makes isa the active ISA for the whole process. TMK_ERR_UNSUPPORTED (and no change) for an
 * unavailable or out-of-range value, else TMK_OK. Thread-safe; calls already running finish on the
 * ISA they started with. */
TMK_API tmk_status tmk_isa_select(tmk_isa isa);
/* "scalar" "sse2" "avx2" "avx512" "neon"; "unknown" for other values; never NULL. */
TMK_API const char *tmk_isa_name(tmk_isa isa);            /* "scalar" "sse2" "avx2" "avx512" "neon"; never NULL */

#ifdef __cplusplus
}
#endif

#endif /* TMK_H */
