/* fuzz_eval.c -- libFuzzer target: every public evaluation entry point on every available ISA, checked against long double, the non-finite rules, each other and the bounds of its arrays. */
/*
 * One input decodes into one case: an entry point, an ISA to select, a basis (built-in, derived,
 * scaled or raw), n, a channel count, a table size, per-array offsets and value styles, in-place or
 * overlapping outputs, and the raw values (see decode()). Bytes past the end of the input come from
 * a generator seeded by the input, so short inputs still describe long arrays.
 *
 * Every case runs on every available ISA (and, for the reference, once) and aborts when:
 *   - a call returns another status than the one tmk.h prescribes for the case;
 *   - a result leaves the accuracy contract of tmk.h where it applies (exact value in long double);
 *   - NaN in t, or in a knot whose column of M is not all zero, does not give NaN;
 *   - anything outside out[0..n) is written: arrays sit at the end of exactly-sized heap blocks
 *     (ASan catches the first element past them) behind an ASan-poisoned, canary-filled prefix;
 *     inputs other than an in-place output must come back unchanged, and a refused call must
 *     write nothing at all;
 *   - an output element is left unwritten;
 *   - batched differs from direct on the same ISA (same kernel kind), a spline result from the
 *     direct kernel on its gathered segment, a batched spline channel from the single-channel
 *     call, a quadratic or linear kind from the general kernel (finite t), or two ISAs of one
 *     fusedness from each other (bit for bit; two NaNs count as equal, since which payload
 *     survives an operation on two NaNs is the hardware's and the compiler's choice, not part
 *     of the contract).
 * Spline cases (decode_spline) also decode the step, the segment count, shapes that must be
 * refused, u on and just below segment boundaries, and per_segment / nout for sampling.
 *
 * Adding an entry point: write an adapter with the signature of one of the fz_*_fn types and add
 * a row to fz_entries[] (a new kind of call also needs its case and runner, as the splines have);
 * a new precision needs an fz_prec (element size, contract constants, a value generator). The
 * checks work on long double and never see the element type.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sanitizer/asan_interface.h>

#include "tmk.h"
#include "testing.h" /* TMK_STREAM_MIN_N: the size from which direct kernels stream */

/* Loops over samples that tell the fuzzer nothing new: no coverage callbacks in them. */
#define FZ_HOT __attribute__((no_sanitize("coverage")))

/* ---- Input ------------------------------------------------------------------------------------ */

/* Reads the fuzzer's bytes, then an xorshift generator seeded by all of them. */
typedef struct fz_src {
    const uint8_t *p;
    size_t left;
    uint64_t s;
} fz_src;

static void src_init(fz_src *r, const uint8_t *p, size_t n)
{
    uint64_t h = 0xcbf29ce484222325u; /* FNV-1a */
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3u;
    r->p = p;
    r->left = n;
    r->s = h | 1;
}

FZ_HOT static uint8_t src_u8(fz_src *r)
{
    if (r->left) {
        r->left--;
        return *r->p++;
    }
    r->s ^= r->s << 13;
    r->s ^= r->s >> 7;
    r->s ^= r->s << 17;
    return (uint8_t)(r->s >> 29);
}

static uint32_t src_u16(fz_src *r) { return (uint32_t)src_u8(r) | (uint32_t)src_u8(r) << 8; }
static uint32_t src_u32(fz_src *r) { return src_u16(r) | src_u16(r) << 16; }
static uint64_t src_u64(fz_src *r) { return (uint64_t)src_u32(r) | (uint64_t)src_u32(r) << 32; }

/* ---- Precisions --------------------------------------------------------------------------------- */

/* How an array's values are drawn. */
enum { ST_RAW, ST_SCALED, ST_UNIT, ST_SPECIAL, ST_MIXED, ST_INT, ST_CONST, ST_COUNT };

typedef struct fz_style {
    int style, param;
    uint8_t konst[8]; /* ST_CONST: the raw element */
} fz_style;

typedef struct fz_prec {
    const char *name;
    size_t esz;
    /* The contract of tmk.h for this precision. */
    long double eps, eps_table, tiny, big;
    long double m_lo, m_hi; /* where nonzero basis entries must lie (tmk.h) */
    long double eps_sample; /* tmk_spline_sample's extra term */
    size_t max_per;         /* the largest per_segment tmk_spline_sample accepts */
    long double (*get)(const void *a, size_t i);
    /* a[i] = v rounded to the element type, or (below) the element just below that */
    void (*put)(void *a, size_t i, long double v, int below);
    void (*gen)(fz_src *r, const fz_style *st, void *dst, size_t n);
    uint8_t canary[8]; /* an unwritten output element: a NaN no generator produces */
} fz_prec;

FZ_HOT static long double get_f32(const void *a, size_t i) { return ((const float *)a)[i]; }

static float f32_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* Zeros, ones, the edges of the normal and subnormal ranges, +-FLT_MAX, +-Inf, quiet and
 * signalling NaNs with payloads and both signs, the neighbours of 1, and t whose cube under- or
 * overflows. */
static const uint32_t f32_specials[] = {
    0x00000000, 0x80000000, 0x3f800000, 0xbf800000, 0x3f000000, 0x40000000, 0x00800000,
    0x80800000, 0x00000001, 0x807fffff, 0x7f7fffff, 0xff7fffff, 0x7f800000, 0xff800000,
    0x7fc00000, 0x7f800001, 0x7fdeadbe, 0xffc00001, 0x3f7fffff, 0x3f800001, 0x1e3ce508,
    0x60ad78ec, 0x1a000000, 0x55000000, 0x0da24260, 0x7f61b1e6, 0x000116c2, 0xbf7fffff,
};
#define NSPECIAL (sizeof f32_specials / sizeof f32_specials[0])

FZ_HOT static float gen1_f32(fz_src *r, const fz_style *st)
{
    switch (st->style) {
    case ST_RAW: return f32_bits(src_u32(r));
    case ST_SCALED: {
        const uint32_t u = src_u32(r);
        const float x = ldexpf((float)(u >> 8) * 0x1p-24f, st->param);
        return (u & 1) ? -x : x;
    }
    case ST_UNIT: {
        const uint32_t u = src_u32(r);
        if ((u & 0xff) == 0) return (u & 0x100) ? 1.0f : 0.0f;
        return (float)(u >> 8) * 0x1p-24f;
    }
    case ST_SPECIAL: return f32_bits(f32_specials[src_u8(r) % NSPECIAL]);
    case ST_MIXED: {
        const uint8_t b = src_u8(r);
        if (b < 24) return f32_bits(f32_specials[b % NSPECIAL]);
        fz_style s = *st;
        s.style = ST_SCALED;
        return gen1_f32(r, &s);
    }
    case ST_INT: return (float)(int8_t)src_u8(r);
    default: {
        float f;
        memcpy(&f, st->konst, sizeof f);
        return f;
    }
    }
}

FZ_HOT static void gen_f32(fz_src *r, const fz_style *st, void *dst, size_t n)
{
    float *d = dst;
    for (size_t i = 0; i < n; i++) d[i] = gen1_f32(r, st);
}

FZ_HOT static void put_f32(void *a, size_t i, long double v, int below)
{
    const float f = (float)v;
    ((float *)a)[i] = below ? nextafterf(f, -INFINITY) : f;
}

static const fz_prec fz_f32 = {
    "f32", sizeof(float), 0x1p-20L, 0x1p-19L, 0x1p-140L, (long double)FLT_MAX / 64.0L, 0x1p-100L, 0x1p100L,
    0x1p-21L, (size_t)1 << 24, get_f32, put_f32, gen_f32, {0xa5, 0xa5, 0xe5, 0x7f},
};

FZ_HOT static long double get_f64(const void *a, size_t i) { return ((const double *)a)[i]; }

static double f64_bits(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* As for f32, at double's edges, plus float's edges (a double input may well hold one). */
static const uint64_t f64_specials[] = {
    0x0000000000000000, 0x8000000000000000, 0x3ff0000000000000, 0xbff0000000000000,
    0x3fe0000000000000, 0x4000000000000000, 0x0010000000000000, 0x8010000000000000,
    0x0000000000000001, 0x800fffffffffffff, 0x7fefffffffffffff, 0xffefffffffffffff,
    0x7ff0000000000000, 0xfff0000000000000, 0x7ff8000000000000, 0x7ff0000000000001,
    0x7ffdeadbeefdead0, 0xfff8000000000001, 0x3fefffffffffffff, 0x3ff0000000000001,
    0x3bc79ca10c924223, 0x4415af1d78b58c40, 0x2a50000000000000, 0x5550000000000000,
    0x3810000000000000, 0x47efffffe0000000, 0x36a0000000000000, 0xbfefffffffffffff,
};
#define NSPECIAL64 (sizeof f64_specials / sizeof f64_specials[0])

FZ_HOT static double gen1_f64(fz_src *r, const fz_style *st)
{
    switch (st->style) {
    case ST_RAW: return f64_bits(src_u64(r));
    case ST_SCALED: {
        const uint64_t u = src_u64(r);
        const double x = ldexp((double)(u >> 11) * 0x1p-53, st->param * 8);
        return (u & 1) ? -x : x;
    }
    case ST_UNIT: {
        const uint64_t u = src_u64(r);
        if ((u & 0xff) == 0) return (u & 0x100) ? 1.0 : 0.0;
        return (double)(u >> 11) * 0x1p-53;
    }
    case ST_SPECIAL: return f64_bits(f64_specials[src_u8(r) % NSPECIAL64]);
    case ST_MIXED: {
        const uint8_t b = src_u8(r);
        if (b < 24) return f64_bits(f64_specials[b % NSPECIAL64]);
        fz_style s = *st;
        s.style = ST_SCALED;
        return gen1_f64(r, &s);
    }
    case ST_INT: return (double)(int8_t)src_u8(r);
    default: {
        double d;
        memcpy(&d, st->konst, sizeof d);
        return d;
    }
    }
}

FZ_HOT static void gen_f64(fz_src *r, const fz_style *st, void *dst, size_t n)
{
    double *d = dst;
    for (size_t i = 0; i < n; i++) d[i] = gen1_f64(r, st);
}

static void konst_f64(fz_src *r, fz_style *st)
{
    fz_style s = {ST_MIXED, st->param / 8, {0}};
    const double d = gen1_f64(r, &s);
    memcpy(st->konst, &d, sizeof d);
}

FZ_HOT static void put_f64(void *a, size_t i, long double v, int below)
{
    const double d = (double)v;
    ((double *)a)[i] = below ? nextafter(d, -INFINITY) : d;
}

static const fz_prec fz_f64 = {
    "f64", sizeof(double), 0x1p-49L, 0x1p-48L, 0x1p-1060L, (long double)DBL_MAX / 64.0L, 0.0L, INFINITY,
    0x1p-50L, (size_t)1 << 53, get_f64, put_f64, gen_f64, {0xa5, 0xa5, 0xa5, 0xa5, 0xa5, 0xa5, 0xfc, 0x7f},
};

/* ---- Entry points --------------------------------------------------------------------------- */

enum { FZ_REFERENCE, FZ_DIRECT, FZ_BATCHED, FZ_TABLE, FZ_SPLINE, FZ_SPLINE_BATCHED, FZ_SAMPLE };
#define IS_SPLINE(kind) ((kind) >= FZ_SPLINE)

/* head: the basis, or (FZ_TABLE) the table. */
typedef tmk_status (*fz_single_fn)(const void *head, const void *t, const void *const k[4],
                                   void *out, size_t n);
typedef tmk_status (*fz_batched_fn)(const tmk_basis *m, const void *t,
                                    const void *const (*k)[4], void *const *out, size_t nch,
                                    size_t n);

typedef tmk_status (*fz_spline_fn)(const tmk_basis *m, size_t step, const void *points,
                                   size_t npoints, const void *u, void *out, size_t n);
typedef tmk_status (*fz_spline_batched_fn)(const tmk_basis *m, size_t step,
                                           const void *const *points, size_t npoints,
                                           const void *u, void *const *out, size_t nch, size_t n);
typedef tmk_status (*fz_sample_fn)(const tmk_basis *m, size_t step, const void *points,
                                   size_t npoints, size_t per_segment, void *out, size_t nout);

typedef struct fz_entry {
    const char *name;
    const fz_prec *prec;
    int kind;
    /* FZ_BATCHED and splines: the direct twin they must equal bit for bit (same kernel kind) */
    fz_single_fn single;
    fz_batched_fn batched;               /* FZ_BATCHED */
    fz_spline_fn spline;                 /* FZ_SPLINE, and FZ_SPLINE_BATCHED's single twin */
    fz_spline_batched_fn spline_batched; /* FZ_SPLINE_BATCHED */
    fz_sample_fn sample;                 /* FZ_SAMPLE */
} fz_entry;

static tmk_knots_f32 knots_f32(const void *const k[4])
{
    tmk_knots_f32 kn = {{k[0], k[1], k[2], k[3]}};
    return kn;
}

static tmk_status ad_reference_f32(const void *head, const void *t, const void *const k[4],
                                   void *out, size_t n)
{
    return tmk_eval_reference_f32(head, t, knots_f32(k), out, n);
}

static tmk_status ad_direct_f32(const void *head, const void *t, const void *const k[4],
                                void *out, size_t n)
{
    return tmk_eval_f32(head, t, knots_f32(k), out, n);
}

static tmk_status ad_lut_f32(const void *head, const void *t, const void *const k[4], void *out,
                             size_t n)
{
    return tmk_eval_lut_f32(head, t, knots_f32(k), out, n);
}

#define FZ_MAX_CH 6

static tmk_status ad_batched_f32(const tmk_basis *m, const void *t, const void *const (*k)[4],
                                 void *const *out, size_t nch, size_t n)
{
    tmk_knots_f32 ch[FZ_MAX_CH];
    float *o[FZ_MAX_CH];
    if (!k || !out || nch > FZ_MAX_CH) return tmk_eval_batched_f32(m, t, NULL, NULL, nch, n);
    for (size_t c = 0; c < nch; c++) {
        ch[c] = knots_f32(k[c]);
        o[c] = out[c];
    }
    return tmk_eval_batched_f32(m, t, ch, o, nch, n);
}

static tmk_knots_f64 knots_f64(const void *const k[4])
{
    tmk_knots_f64 kn = {{k[0], k[1], k[2], k[3]}};
    return kn;
}

static tmk_status ad_reference_f64(const void *head, const void *t, const void *const k[4],
                                   void *out, size_t n)
{
    return tmk_eval_reference_f64(head, t, knots_f64(k), out, n);
}

static tmk_status ad_direct_f64(const void *head, const void *t, const void *const k[4],
                                void *out, size_t n)
{
    return tmk_eval_f64(head, t, knots_f64(k), out, n);
}

static tmk_status ad_lut_f64(const void *head, const void *t, const void *const k[4], void *out,
                             size_t n)
{
    return tmk_eval_lut_f64(head, t, knots_f64(k), out, n);
}

static tmk_status ad_batched_f64(const tmk_basis *m, const void *t, const void *const (*k)[4],
                                 void *const *out, size_t nch, size_t n)
{
    tmk_knots_f64 ch[FZ_MAX_CH];
    double *o[FZ_MAX_CH];
    if (!k || !out || nch > FZ_MAX_CH) return tmk_eval_batched_f64(m, t, NULL, NULL, nch, n);
    for (size_t c = 0; c < nch; c++) {
        ch[c] = knots_f64(k[c]);
        o[c] = out[c];
    }
    return tmk_eval_batched_f64(m, t, ch, o, nch, n);
}

static tmk_status ad_spline_f32(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, const void *u, void *out, size_t n)
{
    return tmk_spline_eval_f32(m, step, points, npoints, u, out, n);
}

static tmk_status ad_spline_f64(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, const void *u, void *out, size_t n)
{
    return tmk_spline_eval_f64(m, step, points, npoints, u, out, n);
}

static tmk_status ad_spline_batched_f32(const tmk_basis *m, size_t step, const void *const *points,
                                        size_t npoints, const void *u, void *const *out,
                                        size_t nch, size_t n)
{
    return tmk_spline_eval_batched_f32(m, step, (const float *const *)points, npoints, u,
                                       (float *const *)out, nch, n);
}

static tmk_status ad_spline_batched_f64(const tmk_basis *m, size_t step, const void *const *points,
                                        size_t npoints, const void *u, void *const *out,
                                        size_t nch, size_t n)
{
    return tmk_spline_eval_batched_f64(m, step, (const double *const *)points, npoints, u,
                                       (double *const *)out, nch, n);
}

static tmk_status ad_sample_f32(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, size_t per, void *out, size_t nout)
{
    return tmk_spline_sample_f32(m, step, points, npoints, per, out, nout);
}

static tmk_status ad_sample_f64(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, size_t per, void *out, size_t nout)
{
    return tmk_spline_sample_f64(m, step, points, npoints, per, out, nout);
}

static const fz_entry fz_entries[] = {
    {.name = "tmk_eval_reference_f32", .prec = &fz_f32, .kind = FZ_REFERENCE, .single = ad_reference_f32},
    {.name = "tmk_eval_f32", .prec = &fz_f32, .kind = FZ_DIRECT, .single = ad_direct_f32},
    {.name = "tmk_eval_batched_f32", .prec = &fz_f32, .kind = FZ_BATCHED, .single = ad_direct_f32,
     .batched = ad_batched_f32},
    {.name = "tmk_eval_lut_f32", .prec = &fz_f32, .kind = FZ_TABLE, .single = ad_lut_f32},
    {.name = "tmk_eval_reference_f64", .prec = &fz_f64, .kind = FZ_REFERENCE, .single = ad_reference_f64},
    {.name = "tmk_eval_f64", .prec = &fz_f64, .kind = FZ_DIRECT, .single = ad_direct_f64},
    {.name = "tmk_eval_batched_f64", .prec = &fz_f64, .kind = FZ_BATCHED, .single = ad_direct_f64,
     .batched = ad_batched_f64},
    {.name = "tmk_eval_lut_f64", .prec = &fz_f64, .kind = FZ_TABLE, .single = ad_lut_f64},
    {.name = "tmk_spline_eval_f32", .prec = &fz_f32, .kind = FZ_SPLINE, .single = ad_direct_f32,
     .spline = ad_spline_f32},
    {.name = "tmk_spline_eval_batched_f32", .prec = &fz_f32, .kind = FZ_SPLINE_BATCHED,
     .single = ad_direct_f32, .spline = ad_spline_f32, .spline_batched = ad_spline_batched_f32},
    {.name = "tmk_spline_sample_f32", .prec = &fz_f32, .kind = FZ_SAMPLE, .sample = ad_sample_f32},
    {.name = "tmk_spline_eval_f64", .prec = &fz_f64, .kind = FZ_SPLINE, .single = ad_direct_f64,
     .spline = ad_spline_f64},
    {.name = "tmk_spline_eval_batched_f64", .prec = &fz_f64, .kind = FZ_SPLINE_BATCHED,
     .single = ad_direct_f64, .spline = ad_spline_f64, .spline_batched = ad_spline_batched_f64},
    {.name = "tmk_spline_sample_f64", .prec = &fz_f64, .kind = FZ_SAMPLE, .sample = ad_sample_f64},
};
#define NENTRIES (sizeof fz_entries / sizeof fz_entries[0])

/* The fusedness groups within which tmk.h promises bit-for-bit agreement. */
static const int fz_fused[TMK_ISA_COUNT] = {0, 0, 1, 1, 1};

/* ---- The case ------------------------------------------------------------------------------- */

#define FZ_MAX_N 8192

typedef struct fz_case {
    const fz_entry *e;
    int isa_req;
    int spec;                /* the tmk_specialize setting the case runs with */
    tmk_basis m;
    char mdesc[48];
    size_t n, nch, entries;
    size_t period; /* inputs repeat with this period (n, except on the streaming path) */
    fz_style st_t, st_k[FZ_MAX_CH][4];
    void *t;                 /* the pristine inputs, n elements each */
    void *k[FZ_MAX_CH][4];
    unsigned off_t, off_k[FZ_MAX_CH][4], off_out[FZ_MAX_CH];
    int inplace[FZ_MAX_CH];  /* -1: its own output array; 0: out is t; 1 + j: out is knot j */
    int overlap;             /* 0: a valid call; else the overlap shape it must refuse */
    int ov_c, ov_d, ov_j;    /* channels and knot the overlap involves */
    long ov_shift;           /* partial overlaps: out = target + ov_shift, 0 < |ov_shift| < n */
    /* Splines: t holds u; points per channel (npts elements allocated, npoints claimed). */
    size_t step, npoints, npts, nseg, per, nout;
    int shape_ok;            /* npoints and step make a spline (else TMK_ERR_SIZE) */
    int umode;               /* how u is drawn (decode_spline_values) */
    tmk_status want;         /* the status the spline call must return */
    void *pts[FZ_MAX_CH];
    unsigned off_pts[FZ_MAX_CH];
} fz_case;

static const fz_case *fz_cur;
static const char *fz_cur_isa = "-";

static void print_case(const fz_case *c)
{
    fprintf(stderr,
            "case: %s on %s, n=%zu nch=%zu entries=%zu basis=%s overlap=%d (shift %ld) "
            "inplace=%d, styles t %d/%d k0 %d/%d, offsets t %u out %u\n",
            c->e->name, fz_cur_isa, c->n, c->nch, c->entries, c->mdesc, c->overlap, c->ov_shift,
            c->inplace[0], c->st_t.style, c->st_t.param, c->st_k[0][0].style,
            c->st_k[0][0].param, c->off_t, c->off_out[0]);
    if (IS_SPLINE(c->e->kind))
        fprintf(stderr, "  spline: step %zu, npoints %zu, nseg %zu, per_segment %zu, nout %zu, "
                "u mode %d, want status %d\n", c->step, c->npoints, c->nseg, c->per, c->nout,
                c->umode, (int)c->want);
    for (int r = 0; r < 4; r++)
        fprintf(stderr, "  M[%d] = %a %a %a %a\n", r, c->m.m[r][0], c->m.m[r][1], c->m.m[r][2],
                c->m.m[r][3]);
}

static void fz_fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "\ntmk fuzz FAILURE: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    if (fz_cur) print_case(fz_cur);
    abort();
}

/* ---- Decoding ------------------------------------------------------------------------------- */

static tmk_basis builtin(int which, double c)
{
    switch (which % 5) {
    case 0: return tmk_basis_bezier();
    case 1: return tmk_basis_catmull_rom();
    case 2: return tmk_basis_bspline();
    case 3: return tmk_basis_hermite();
    default: return tmk_basis_cardinal(c);
    }
}

static void decode_basis(fz_src *r, fz_case *c)
{
    const uint8_t sel = src_u8(r) % 10, which = src_u8(r);
    fz_style st = {ST_MIXED, (int)(int8_t)src_u8(r) / 8, {0}};
    const double cc = gen1_f32(r, &st);
    static const char *const names[5] = {"bezier", "catmull-rom", "bspline", "hermite", "cardinal"};
    c->m = builtin(which, cc);
    snprintf(c->mdesc, sizeof c->mdesc, "%s", names[which % 5]);
    if (sel <= 4) return;
    if (sel == 5 || sel == 6) {
        c->m = tmk_basis_derivative(&c->m);
        if (sel == 6) c->m = tmk_basis_derivative(&c->m);
        snprintf(c->mdesc, sizeof c->mdesc, "d%s/dt %s", sel == 6 ? "2" : "", names[which % 5]);
        return;
    }
    if (sel == 7) { /* a built-in scaled by a power of two, far into or past float's range */
        const int e = (int)(int8_t)src_u8(r) * 2;
        for (int i = 0; i < 16; i++) c->m.m[i / 4][i % 4] = ldexp(c->m.m[i / 4][i % 4], e);
        snprintf(c->mdesc, sizeof c->mdesc, "%s * 2^%d", names[which % 5], e);
        return;
    }
    /* Raw entries, some forced to zero so that zero rows and columns occur. */
    const uint8_t mstyle = src_u8(r) % 4;
    const int param = (int)(int8_t)src_u8(r) * 4;
    const uint32_t zero = sel == 8 ? src_u16(r) : 0;
    for (int i = 0; i < 16; i++) {
        double v;
        switch (mstyle) {
        case 0: v = (int8_t)src_u8(r) / 4.0; break;
        case 1: {
            fz_style s = {ST_MIXED, param / 8, {0}};
            v = gen1_f32(r, &s);
            break;
        }
        case 2: {
            const uint64_t u = src_u64(r);
            memcpy(&v, &u, sizeof v);
            break;
        }
        default: {
            const uint32_t u = src_u32(r);
            v = ldexp((double)(u >> 1) * 0x1p-31, param);
            if (u & 1) v = -v;
        }
        }
        c->m.m[i / 4][i % 4] = ((zero >> i) & 1) ? 0.0 : v;
    }
    snprintf(c->mdesc, sizeof c->mdesc, "raw style %d param %d zero %#x", mstyle, param, zero);
}

static void decode_style(fz_src *r, const fz_prec *p, fz_style *st)
{
    st->style = src_u8(r) % ST_COUNT;
    st->param = (int)(int8_t)src_u8(r);
    /* ST_CONST: a mixed value, so specials are common */
    if (p->esz == sizeof(double)) {
        konst_f64(r, st);
    } else {
        fz_style raw = {ST_MIXED, st->param / 4, {0}};
        const float f = gen1_f32(r, &raw);
        memcpy(st->konst, &f, sizeof f);
    }
}

FZ_HOT static void tile(void *a, size_t esz, size_t period, size_t n)
{
    for (size_t done = period; done < n;) {
        const size_t chunk = done < n - done ? done : n - done;
        memcpy((unsigned char *)a + done * esz, a, chunk * esz);
        done += chunk;
    }
}

static void decode_spline(fz_src *r, fz_case *c);
static void decode_spline_values(fz_src *r, fz_case *c);

static void decode(fz_src *r, fz_case *c)
{
    memset(c, 0, sizeof *c);
    c->e = &fz_entries[src_u8(r) % NENTRIES];
    const fz_prec *p = c->e->prec;
    c->isa_req = (int)(src_u8(r) % 8) - 1; /* -1 .. 6: also out-of-range values */
    c->spec = src_u8(r) >= 64;
    decode_basis(r, c);

    const uint8_t nb = src_u8(r);
    if (nb == 255 && c->e->kind == FZ_DIRECT)
        c->n = TMK_STREAM_MIN_N + src_u8(r); /* the streaming path, with every head length */
    else if (nb >= 224)
        c->n = src_u16(r) % FZ_MAX_N;
    else
        c->n = nb;
    if (IS_SPLINE(c->e->kind) && c->n > FZ_MAX_N) c->n = FZ_MAX_N;
    c->nch = c->e->kind == FZ_BATCHED || c->e->kind == FZ_SPLINE_BATCHED
                 ? 1 + src_u8(r) % FZ_MAX_CH
                 : 1;
    /* Batched calls stream past TMK_STREAM_MIN_N channel-samples (when the outputs share their
     * distance from a vector boundary): just past it, with every head length. One such case costs
     * about a second, so only an eighth of the nb == 255 batched inputs take it (the mutants of a
     * big seed would otherwise crowd the test command's fixed run). */
    if (nb == 255 && c->e->kind == FZ_BATCHED && src_u8(r) < 32)
        c->n = (TMK_STREAM_MIN_N + c->nch - 1) / c->nch + c->n % 64;

    const uint8_t eb = src_u8(r);
    static const size_t odd_entries[] = {0, 1, 2, 3, 4, 5, TMK_LUT_MAX_ENTRIES,
                                         TMK_LUT_MAX_ENTRIES + 1, SIZE_MAX};
    if (eb < 240)
        c->entries = 2 + src_u16(r) % 4096;
    else
        c->entries = odd_entries[eb % (sizeof odd_entries / sizeof odd_entries[0])];

    const uint8_t ob = src_u8(r);
    c->overlap = (ob < 40 && c->n >= 2 && c->n <= FZ_MAX_N) ? 1 + ob % 7 : 0;
    c->ov_c = (int)(src_u8(r) % c->nch);
    c->ov_d = (int)((c->ov_c + 1 + src_u8(r) % (c->nch > 1 ? c->nch - 1 : 1)) % c->nch);
    c->ov_j = src_u8(r) % 5; /* 0: t, 1 + j: knot j */
    if (c->n >= 2) {
        const long mag = 1 + (long)(src_u16(r) % (c->n - 1));
        c->ov_shift = (src_u8(r) & 1) ? -mag : mag;
    }
    for (size_t ch = 0; ch < c->nch; ch++) {
        const uint8_t b = src_u8(r);
        c->inplace[ch] = b < 48 ? (int)(b % 5) : -1;
        if (c->e->kind == FZ_BATCHED && c->inplace[ch] == 0) c->inplace[ch] = -1; /* t: refused */
    }

    c->off_t = src_u8(r) & 15;
    for (size_t ch = 0; ch < c->nch; ch++) {
        c->off_out[ch] = src_u8(r) & 15;
        for (int j = 0; j < 4; j++) c->off_k[ch][j] = src_u8(r) & 15;
    }
    decode_style(r, p, &c->st_t);
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++) decode_style(r, p, &c->st_k[ch][j]);

    if (IS_SPLINE(c->e->kind)) decode_spline(r, c); /* may change n (samples: nout) */
    const size_t bytes = (c->n ? c->n : 1) * p->esz;
    c->t = malloc(bytes);
    /* Past the cache-sized cases, tile a prime period: every sample still sits in every lane and
     * alignment, and the long double work stays that of one period. */
    c->period = c->n > FZ_MAX_N ? 4099 : c->n;
    p->gen(r, &c->st_t, c->t, c->period);
    tile(c->t, p->esz, c->period, c->n);
    if (IS_SPLINE(c->e->kind)) {
        decode_spline_values(r, c);
        return;
    }
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++) {
            c->k[ch][j] = malloc(bytes);
            p->gen(r, &c->st_k[ch][j], c->k[ch][j], c->period);
            tile(c->k[ch][j], p->esz, c->period, c->n);
        }
}

static void free_case(fz_case *c)
{
    free(c->t);
    for (size_t ch = 0; ch < c->nch; ch++) free(c->pts[ch]);
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++) free(c->k[ch][j]);
}

/* ---- Guarded arrays ------------------------------------------------------------------------- */

/* An array of n elements after pre poisoned, canary-filled elements and before post spare ones
 * (post is 0 except where an overlap needs room), in a block of exactly that size, so that ASan
 * reports the first access past the end and the poisoned prefix reports the first before it. */
typedef struct gbuf {
    unsigned char *block;
    void *data;
    size_t pre, n, post, esz;
} gbuf;

#define GUARD_BYTE 0x5b

FZ_HOT static void *gbuf_make(gbuf *g, size_t esz, size_t pre, size_t n, size_t post, const void *init,
                       const uint8_t *canary)
{
    g->esz = esz;
    g->pre = pre;
    g->n = n;
    g->post = post;
    const size_t total = (pre + n + post) * esz;
    g->block = malloc(total ? total : 1);
    if (!g->block) fz_fail("out of memory for %zu bytes", total);
    memset(g->block, GUARD_BYTE, pre * esz);
    memset(g->block + (pre + n) * esz, GUARD_BYTE, post * esz);
    g->data = g->block + pre * esz;
    if (init)
        memcpy(g->data, init, n * esz);
    else
        for (size_t i = 0; i < n; i++) memcpy((unsigned char *)g->data + i * esz, canary, esz);
    ASAN_POISON_MEMORY_REGION(g->block, pre * esz);
    return g->data;
}

FZ_HOT static void gbuf_free(gbuf *g, const char *what)
{
    ASAN_UNPOISON_MEMORY_REGION(g->block, g->pre * g->esz);
    for (size_t i = 0; i < g->pre * g->esz; i++)
        if (g->block[i] != GUARD_BYTE)
            fz_fail("%s: the guard %zu bytes before the array was written", what,
                    g->pre * g->esz - i);
    for (size_t i = (g->pre + g->n) * g->esz; i < (g->pre + g->n + g->post) * g->esz; i++)
        if (g->block[i] != GUARD_BYTE) fz_fail("%s: the spare byte %zu after the array was written", what, i - (g->pre + g->n) * g->esz);
    free(g->block);
    g->block = NULL;
}

/* ---- Expected values ------------------------------------------------------------------------ */

/* What one sample must give: the exact value, the contract's bound where it applies, and whether
 * the non-finite rules demand NaN. */
typedef struct fz_expect {
    long double v, bound;
    unsigned char applies, nan;
} fz_expect;

static int column_nonzero(const tmk_basis *m, int j)
{
    for (int r = 0; r < 4; r++)
        if (m->m[r][j] != 0.0) return 1; /* NaN counts as nonzero */
    return 0;
}

/* The slack for the long double arithmetic itself: a few dozen roundings at 2^-64 relative to
 * the sum of magnitudes, far below any bound in tmk.h. */
#define LD_SLACK 0x1p-56L

/* The conditions of tmk.h: finite inputs, every term |t|^(3-r) |M_rj| |k_j| below big, nonzero
 * basis entries within [m_lo, m_hi] (f32: [2^-100, 2^100]); the table instead t in [0,1] and
 * |k_j| sum_r |M_rj| below big; the bound with U = tiny (1 + |t|)^3 (1 + sum_j |k_j| (1 + sum_r
 * |M_rj|)). Where that still promises more than the arithmetic gives -- found by this target and
 * reported -- the case is excused here until tmk.h states it. TMK_FUZZ_LITERAL lists the ones to
 * NOT excuse ("all", or letters), to show each gap again:
 *   w  a weight |t|^(3-r) |M_rj| (table: a row, up to sum_r |M_rj|) past the element type's
 *      range overflows however small its knot (Catmull-Rom at t = 2^43 with knots near 2^-50:
 *      terms near 2^81, weights Inf, Inf - Inf = NaN; Inf * 0 = NaN for a zero knot), so the
 *      terms must be bounded with max(1, |k_j|) in place of |k_j|;
 *   c  the coefficient-form kinds (bezier, bspline, hermite, cardinal and its derivative) and
 *      tmk_spline_sample (per-segment coefficients sum_j M_rj k_j, any basis) first combine the
 *      knots, which overflows for |M_rj| |k_j| near FLT_MAX even at t = 0, where every term but
 *      |M_3j| |k_j| is 0 (Inf * 0 = NaN), and even in a column of M that is all zero
 *      (cardinal(0) still reads k0 and k3), so every |k_j| and every |M_rj| |k_j| must stay
 *      below big too (the terms at max(1, |t|));
 *   r  the reference forms t^2 and t^3 before it multiplies by M, so it overflows (Inf * M =
 *      Inf, and Inf - Inf = NaN) for |t|^3 >= FLT_MAX even where every term is small: it needs
 *      |t|^3 < big;
 *   m  (f64, where tmk.h allows any finite basis) Horner's first step M_0j t + M_1j overflows for
 *      entries near DBL_MAX though every term is small (t ~ 0.12, M ~ 0.9 DBL_MAX, k ~ 1), so
 *      the entries must stay below DBL_MAX/64. */
static int fz_strict[128]; /* by letter, from TMK_FUZZ_LITERAL */
static int fz_verbose;     /* TMK_FUZZ_VERBOSE=1: print what each input decodes to */
#define STRICT(letter) fz_strict[(unsigned char)(letter)]

static fz_expect expect_point(const fz_prec *p, int kind, const tmk_basis *m, long double t,
                              const long double k[4], double E)
{
    const int table = kind == FZ_TABLE;
    fz_expect x = {0.0L, 0.0L, 1, 0};
    const long double pw[4] = {t * t * t, t * t, t, 1.0L};
    long double v = 0.0L, s = 0.0L, sk = 0.0L, skm = 0.0L;
    int finite = isfinite(t);
    x.nan = isnan(t);
    for (int j = 0; j < 4; j++) {
        finite &= isfinite(k[j]) != 0;
        if (isnan(k[j]) && column_nonzero(m, j)) x.nan = 1;
        const long double ak = fabsl(k[j]);
        if (!STRICT('c') && !(ak < p->big)) x.applies = 0;
        long double w = 0.0L, aw = 0.0L, am = 0.0L;
        for (int r = 0; r < 4; r++) {
            const long double M = m->m[r][j], aM = fabsl(M);
            finite &= isfinite(M) != 0;
            w += pw[r] * M;
            aw += fabsl(pw[r]) * aM;
            am += aM;
            if (!table && !(fabsl(pw[r]) * aM * ak < p->big)) x.applies = 0;
            if (!table && !STRICT('w') && !(fabsl(pw[r]) * aM * fmaxl(1.0L, ak) < p->big))
                x.applies = 0;
            if (!table && !STRICT('c') && !(aM * ak < p->big)) x.applies = 0;
            if (!table && aM != 0.0L && !(aM >= p->m_lo && aM <= p->m_hi)) x.applies = 0;
            if (p->esz == sizeof(double) && !STRICT('m') && !(aM < p->big)) x.applies = 0;
        }
        if (table && !(ak * am < p->big)) x.applies = 0;
        if (table && !STRICT('w') && !(fmaxl(1.0L, ak) * am < p->big)) x.applies = 0;
        v += w * k[j];
        s += aw * ak;
        sk += ak;
        skm += am * ak;
    }
    if (!finite) x.applies = 0;
    if (table && !(t >= 0.0L && t <= 1.0L)) x.applies = 0;
    if (kind == FZ_REFERENCE && !STRICT('r') && !(fabsl(pw[0]) < p->big)) x.applies = 0;
    x.v = v;
    const long double t1 = 1.0L + fabsl(t);
    const long double U = p->tiny * t1 * t1 * t1 * (1.0L + sk + skm);
    if (table)
        x.bound = (long double)E * sk + p->eps_table * skm + U + LD_SLACK * (skm + sk);
    else
        x.bound = p->eps * s + U + LD_SLACK * s;
    return x;
}

static void spline_locate(const struct fz_case *c, long double u, size_t *s, long double *t);

/* ---- Checks --------------------------------------------------------------------------------- */

/* Element i of a as raw bits (esz <= 8), without a call per element. */
FZ_HOT static uint64_t bits_at(const fz_prec *p, const void *a, size_t i)
{
    uint64_t u = 0;
    if (p->esz == 4) {
        uint32_t v;
        memcpy(&v, (const unsigned char *)a + i * 4, 4);
        u = v;
    } else {
        memcpy(&u, (const unsigned char *)a + i * 8, 8);
    }
    return u;
}

static uint64_t canary_bits(const fz_prec *p) { return bits_at(p, p->canary, 0); }

FZ_HOT static int same_elem(const fz_prec *p, const void *a, const void *b, size_t i)
{
    if (bits_at(p, a, i) == bits_at(p, b, i)) return 1;
    return isnan(p->get(a, i)) && isnan(p->get(b, i));
}

/* The first element where a and b differ (two NaNs are equal), or n. */
FZ_HOT static size_t first_difference(const fz_prec *p, const void *a, const void *b, size_t n)
{
    if (memcmp(a, b, n * p->esz) == 0) return n;
    for (size_t i = 0; i < n; i++)
        if (!same_elem(p, a, b, i)) return i;
    return n;
}

/* As first_difference, over the samples whose t is finite. */
FZ_HOT static size_t first_difference_finite_t(const fz_case *c, const void *a, const void *b)
{
    const fz_prec *p = c->e->prec;
    if (memcmp(a, b, c->n * p->esz) == 0) return c->n;
    for (size_t i = 0; i < c->n; i++)
        if (isfinite(p->get(c->t, i)) && !same_elem(p, a, b, i)) return i;
    return c->n;
}

FZ_HOT static int input_has_canary(const fz_case *c)
{
    const fz_prec *p = c->e->prec;
    const uint64_t cb = canary_bits(p);
    for (size_t i = 0; i < c->n; i++) {
        if (bits_at(p, c->t, i) == cb) return 1;
        for (size_t ch = 0; ch < c->nch; ch++)
            for (int j = 0; j < 4; j++)
                if (bits_at(p, c->k[ch][j], i) == cb) return 1;
    }
    return 0;
}

FZ_HOT static void check_results(const fz_case *c, size_t ch, const fz_expect *ex, const void *res,
                          int canary_possible)
{
    const fz_prec *p = c->e->prec;
    for (size_t i = 0; i < c->n; i++) {
        const long double out = p->get(res, i);
        const fz_expect *x = &ex[i % c->period];
        if (!canary_possible && bits_at(p, res, i) == canary_bits(p))
            fz_fail("channel %zu sample %zu was never written", ch, i);
        if ((x->nan && !isnan(out)) || (x->applies && !(fabsl(out - x->v) <= x->bound))) {
            /* t (splines: u) and the knots (splines: the segment's points; see the case) */
            if (c->k[ch][0])
                fprintf(stderr, "  t %La k %La %La %La %La\n", p->get(c->t, i),
                        p->get(c->k[ch][0], i), p->get(c->k[ch][1], i), p->get(c->k[ch][2], i),
                        p->get(c->k[ch][3], i));
            else if (c->e->kind == FZ_SAMPLE) {
                const size_t s = i == c->nseg * c->per ? c->nseg - 1 : i / c->per;
                fprintf(stderr, "  sample %zu: segment %zu, j %zu (step %zu, nseg %zu, per %zu), "
                        "points %La %La %La %La\n", i, s, i - s * c->per, c->step, c->nseg, c->per,
                        p->get(c->pts[ch], s * c->step), p->get(c->pts[ch], s * c->step + 1),
                        p->get(c->pts[ch], s * c->step + 2), p->get(c->pts[ch], s * c->step + 3));
            } else {
                size_t s = 0;
                long double t = 0.0L;
                spline_locate(c, p->get(c->t, i), &s, &t);
                fprintf(stderr, "  u %La: segment %zu t %La (step %zu, nseg %zu), points %La %La "
                        "%La %La\n", p->get(c->t, i), s, t, c->step, c->nseg,
                        p->get(c->pts[ch], s * c->step), p->get(c->pts[ch], s * c->step + 1),
                        p->get(c->pts[ch], s * c->step + 2), p->get(c->pts[ch], s * c->step + 3));
            }
            if (x->nan && !isnan(out))
                fz_fail("channel %zu sample %zu: a NaN input gave %La, not NaN", ch, i, out);
            fz_fail("channel %zu sample %zu: out %La exact %La error %La > bound %La", ch, i, out,
                    x->v, fabsl(out - x->v), x->bound);
        }
    }
}

/* ---- Calls ---------------------------------------------------------------------------------- */

/* Every array of one call, laid out afresh. */
typedef struct fz_layout {
    gbuf t, k[FZ_MAX_CH][4], out[FZ_MAX_CH];
    const void *tp, *kp[FZ_MAX_CH][4];
    void *op[FZ_MAX_CH];
    int own_out[FZ_MAX_CH]; /* out[ch] lives in its own gbuf */
} fz_layout;

/* The array an overlapping output slides over: it gets n spare elements on each side. */
enum { TG_NONE, TG_T, TG_KNOT, TG_OUT };
typedef struct fz_target {
    int what;
    size_t ch;
    int j;
} fz_target;

static void lay_out(const fz_case *c, fz_layout *L, const fz_target *tg)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->n;
    size_t spare = tg->what == TG_T ? n : 0;
    L->tp = gbuf_make(&L->t, p->esz, c->off_t + spare, n, spare, c->t, NULL);
    for (size_t ch = 0; ch < c->nch; ch++) {
        for (int j = 0; j < 4; j++) {
            spare = tg->what == TG_KNOT && tg->ch == ch && tg->j == j ? n : 0;
            L->kp[ch][j] = gbuf_make(&L->k[ch][j], p->esz, c->off_k[ch][j] + spare, n, spare,
                                     c->k[ch][j], NULL);
        }
        const int in = tg->what != TG_NONE ? -1 : c->inplace[ch];
        L->own_out[ch] = in < 0;
        if (in < 0) {
            spare = tg->what == TG_OUT && tg->ch == ch ? n : 0;
            L->op[ch] = gbuf_make(&L->out[ch], p->esz, c->off_out[ch] + spare, n, spare, NULL,
                                  p->canary);
        } else {
            L->op[ch] = in == 0 ? (void *)L->tp : (void *)L->kp[ch][in - 1];
        }
    }
}

/* Frees the layout, checking every guard, and that every input came back unchanged unless it
 * is an output too (in place). */
static void tear_down(const fz_case *c, fz_layout *L)
{
    const fz_prec *p = c->e->prec;
    const size_t bytes = c->n * p->esz;
    int t_out = 0;
    for (size_t ch = 0; ch < c->nch; ch++) t_out |= L->op[ch] == L->tp;
    if (!t_out && memcmp(L->tp, c->t, bytes)) fz_fail("t was written");
    gbuf_free(&L->t, "t");
    for (size_t ch = 0; ch < c->nch; ch++) {
        for (int j = 0; j < 4; j++) {
            if (L->op[ch] != L->kp[ch][j] && memcmp(L->kp[ch][j], c->k[ch][j], bytes))
                fz_fail("channel %zu knot %d was written", ch, j);
            gbuf_free(&L->k[ch][j], "knot");
        }
        if (L->own_out[ch]) gbuf_free(&L->out[ch], "out");
    }
}

static tmk_status invoke(const fz_case *c, const void *head, fz_layout *L)
{
    if (c->e->kind == FZ_BATCHED)
        return c->e->batched(head, L->tp, (const void *const(*)[4])L->kp, L->op, c->nch, c->n);
    return c->e->single(head, L->tp, L->kp[0], L->op[0], c->n);
}

/* Makes a reused layout fresh: canaries in every output, the pristine values in every input. */
FZ_HOT static void refresh(const fz_case *c, fz_layout *L)
{
    const fz_prec *p = c->e->prec;
    const size_t bytes = c->n * p->esz;
    memcpy((void *)L->tp, c->t, bytes);
    for (size_t ch = 0; ch < c->nch; ch++) {
        for (int j = 0; j < 4; j++) memcpy((void *)L->kp[ch][j], c->k[ch][j], bytes);
        if (L->own_out[ch])
            for (size_t i = 0; i < c->n; i++)
                memcpy((unsigned char *)L->op[ch] + i * p->esz, p->canary, p->esz);
    }
}

/* A valid call on a layout (NULL: a fresh one): status TMK_OK, inputs other than an in-place
 * output unchanged, results copied to res[ch]. Reusing one layout across ISAs keeps the big
 * (streaming) cases from paying for fresh pages on every call. */
static void run_valid(const fz_case *c, const void *head, fz_layout *reuse, void *const *res)
{
    static const fz_target none = {TG_NONE, 0, 0};
    fz_layout own, *L = reuse ? reuse : &own;
    if (reuse)
        refresh(c, L);
    else
        lay_out(c, L, &none);
    const tmk_status s = invoke(c, head, L);
    if (s != TMK_OK) fz_fail("a valid call returned %d (%s)", (int)s, tmk_status_string(s));
    const fz_prec *p = c->e->prec;
    const size_t bytes = c->n * p->esz;
    for (size_t ch = 0; ch < c->nch; ch++) memcpy(res[ch], L->op[ch], bytes);
    if (reuse) {
        int t_out = 0;
        for (size_t ch = 0; ch < c->nch; ch++) t_out |= L->op[ch] == L->tp;
        if (!t_out && memcmp(L->tp, c->t, bytes)) fz_fail("t was written");
        for (size_t ch = 0; ch < c->nch; ch++)
            for (int j = 0; j < 4; j++)
                if (L->op[ch] != L->kp[ch][j] && memcmp(L->kp[ch][j], c->k[ch][j], bytes))
                    fz_fail("channel %zu knot %d was written", ch, j);
    } else {
        tear_down(c, L);
    }
}

/* Channel ch of a batched case as a call of its direct twin on the same arrays. */
static void run_twin(const fz_case *c, const void *head, size_t ch, void *res)
{
    fz_entry twin = *c->e;
    twin.kind = FZ_DIRECT;
    fz_case d = *c;
    d.e = &twin;
    d.nch = 1;
    d.inplace[0] = c->inplace[ch];
    d.off_out[0] = c->off_out[ch];
    for (int j = 0; j < 4; j++) {
        d.k[0][j] = c->k[ch][j];
        d.off_k[0][j] = c->off_k[ch][j];
    }
    run_valid(&d, head, NULL, &res);
}

/* An overlap the entry must refuse with TMK_ERR_OVERLAP, writing nothing. out[v] is moved onto
 * a target array, shifted by a partial amount (0 < |shift| < n) or exactly (shift 0).
 *   single:  1 partially over t;  2 partially over a knot.
 *   batched: 1 partially over its own knot;  2 exactly t;  3 partially over t;
 *            4 exactly another channel's knot;  5 partially over it;
 *            6 exactly another channel's output;  7 partially over it. */
static void run_overlap(const fz_case *c, const void *head)
{
    const int batched = c->e->kind == FZ_BATCHED;
    const size_t v = batched ? (size_t)c->ov_c : 0, w = (size_t)c->ov_d;
    const int j = c->ov_j % 4;
    int shape = c->overlap;
    long shift = c->ov_shift;
    fz_target tg = {TG_T, 0, 0};
    if (!batched) {
        if (shape % 2) tg = (fz_target){TG_KNOT, 0, j};
    } else {
        if (c->nch < 2 && shape >= 4) shape = 1 + shape % 3;
        switch (shape) {
        case 1: tg = (fz_target){TG_KNOT, v, j}; break;
        case 2: shift = 0; break;
        case 3: break;
        case 4: shift = 0; /* fall through */
        case 5: tg = (fz_target){TG_KNOT, w, j}; break;
        case 6: shift = 0; /* fall through */
        default: tg = (fz_target){TG_OUT, w, 0}; break;
        }
    }
    fz_layout L;
    lay_out(c, &L, &tg);
    const unsigned char *target = tg.what == TG_T      ? L.tp
                                  : tg.what == TG_KNOT ? L.kp[tg.ch][tg.j]
                                                       : L.op[tg.ch];
    void *own = L.op[v];
    L.op[v] = (void *)(target + shift * (long)c->e->prec->esz);
    const tmk_status s = invoke(c, head, &L);
    L.op[v] = own;
    if (s != TMK_ERR_OVERLAP)
        fz_fail("overlap shape %d (target %d, shift %ld) returned %d (%s), not TMK_ERR_OVERLAP",
                shape, tg.what, shift, (int)s, tmk_status_string(s));
    /* Nothing may have been written: every output still holds its canary. */
    const fz_prec *p = c->e->prec;
    for (size_t ch = 0; ch < c->nch; ch++)
        for (size_t i = 0; i < c->n; i++)
            if (bits_at(p, L.op[ch], i) != canary_bits(p))
                fz_fail("a refused call wrote out[%zu][%zu]", ch, i);
    tear_down(c, &L);
}

/* The kernel kind a call takes (tmk.h: the basis, the size -- batched: channel-samples --, the
 * number of channels and tmk_specialize). Batched calls with two or more channels share the
 * weights: coefficient-form kinds take the general kernel there, cardinal_derivative the
 * quadratic one. */
static tmk_kind kind_for(const fz_case *c, size_t size, size_t nch)
{
    if (!c->spec || size < TMK_SPECIALIZE_MIN_N) return TMK_KIND_GENERAL;
    const tmk_kind k = tmk_basis_kind(&c->m);
    if (nch < 2) return k;
    switch (k) {
    case TMK_KIND_CARDINAL:
    case TMK_KIND_BSPLINE:
    case TMK_KIND_BEZIER:
    case TMK_KIND_HERMITE: return TMK_KIND_GENERAL;
    case TMK_KIND_CARDINAL_DERIVATIVE: return TMK_KIND_QUADRATIC;
    default: return k;
    }
}

static size_t call_size(const fz_case *c)
{
    return c->e->kind == FZ_BATCHED ? c->n * c->nch : c->n;
}

static int isas[TMK_ISA_COUNT], nisas;

/* ---- Splines -------------------------------------------------------------------------------- */

/* Shape of a spline case (decoded before its u values). */
static void decode_spline(fz_src *r, fz_case *c)
{
    const fz_prec *p = c->e->prec;
    const uint8_t sb = src_u8(r), nb = src_u8(r), ob = src_u8(r);
    static const size_t odd_steps[] = {0, 4, 7, SIZE_MAX};
    c->step = sb < 240 ? 1 + sb % 3 : odd_steps[sb % 4];
    c->nseg = nb < 200 ? 1 + nb % 64 : 1 + src_u16(r) % 5000;
    const size_t st = c->step >= 1 && c->step <= 7 ? c->step : 1;
    c->npoints = 4 + (c->nseg - 1) * st;
    if (ob >= 236) { /* shapes that must be refused, and a few odd valid ones */
        switch (ob % 5) {
        case 0: c->npoints = ob % 4; break;                               /* fewer than 4 */
        case 1: c->npoints += 1; break;                                   /* off the step grid */
        case 2: c->npoints = 4 + ((size_t)1 << 31) * st; break;           /* nseg = 2^31 + 1 */
        case 3: c->npoints = 4 + (((size_t)1 << 31) - 2) * st; break;     /* nseg = 2^31 - 1 */
        default: c->npoints = SIZE_MAX; break;
        }
    }
    /* tmk.h: npoints >= 4, step >= 1, (npoints - 4) a multiple of step, nseg < 2^31. */
    c->shape_ok = c->npoints >= 4 && c->step >= 1 && (c->npoints - 4) % c->step == 0 &&
                  (c->npoints - 4) / c->step + 1 < ((size_t)1 << 31);
    if (c->shape_ok) c->nseg = (c->npoints - 4) / c->step + 1;
    /* A valid shape gets exactly its points; a refused one a few (it must read none of them),
     * and so does a valid one too large to hold, which then only runs its empty call. */
    c->npts = c->shape_ok && c->npoints <= 4 + 5000 * 7 ? c->npoints : 8;

    c->want = c->shape_ok ? TMK_OK : TMK_ERR_SIZE;
    if (c->e->kind == FZ_SAMPLE) {
        const uint8_t pb = src_u8(r), nb2 = src_u8(r);
        const size_t odd_per[] = {0, p->max_per, p->max_per + 1, SIZE_MAX};
        c->per = pb < 240 ? 1 + src_u16(r) % 512 : odd_per[pb % 4];
        int exact = 0;
        size_t right = 0;
        if (c->shape_ok && c->per && c->nseg <= (SIZE_MAX - 1) / c->per) {
            right = c->nseg * c->per + 1;
            exact = 1;
        }
        c->nout = right;
        if (nb2 >= 230) c->nout = nb2 & 1 ? right + 1 : right - 1; /* one off: refused */
        if (nb2 == 255 || (exact && right > ((size_t)1 << 17))) c->nout = nb2 & 1 ? 0 : right - 1;
        if (!exact) c->nout = nb2 & 1 ? 0 : 1 + nb2;
        const int per_ok = c->per >= 1 && c->per <= p->max_per;
        c->want = c->nout == 0 ? TMK_OK
                  : !c->shape_ok || !per_ok || !exact || c->nout != right ? TMK_ERR_SIZE
                                                                        : TMK_OK;
        /* The outputs held and checked: all of them for a valid call, a few for a refused one
         * (which must write none). */
        c->n = c->want == TMK_OK || c->nout < 256 ? c->nout : 256;
    }
    if (c->npts != c->npoints && c->want == TMK_OK) c->n = 0, c->nout = 0; /* too large to hold */
    c->umode = src_u8(r) % 6;
}

/* u (once generated in the style of t) and the points of a spline case. */
static void decode_spline_values(fz_src *r, fz_case *c)
{
    const fz_prec *p = c->e->prec;
    /* u: the style's values, or uniform over [-0.5, nseg + 0.5], integers, the float just below
     * an integer, a sorted grid, or a mixture. */
    const int um = c->umode;
    const size_t n = c->e->kind == FZ_SAMPLE ? 0 : c->n;
    for (size_t i = 0; i < n; i++) {
        int mode = um == 5 ? 1 + src_u8(r) % 4 : um;
        const long double ns = (long double)c->nseg;
        switch (mode) {
        case 1: p->put(c->t, i, (long double)src_u32(r) * 0x1p-32L * (ns + 1.0L) - 0.5L, 0); break;
        case 2: p->put(c->t, i, (long double)(src_u16(r) % (c->nseg + 1)), 0); break;
        case 3: p->put(c->t, i, (long double)(1 + src_u16(r) % c->nseg), 1); break;
        case 4: p->put(c->t, i, n > 1 ? ns * (long double)i / (long double)(n - 1) : 0.0L, 0); break;
        default: break;
        }
    }
    c->off_t = c->off_t & 15;
    for (size_t ch = 0; ch < c->nch; ch++) {
        c->off_pts[ch] = src_u8(r) & 15;
        c->pts[ch] = malloc(c->npts * p->esz);
        p->gen(r, &c->st_k[ch][0], c->pts[ch], c->npts);
    }
    c->period = c->n; /* no tiling here */
    if (c->n == 0) c->want = TMK_OK; /* tmk.h step 1: nothing to do is never an error */
    if (c->e->kind != FZ_SPLINE || c->inplace[0] != 0) c->inplace[0] = -1; /* only out == u */
    for (size_t ch = 1; ch < c->nch; ch++) c->inplace[ch] = -1;
    if (c->want != TMK_OK || c->n < 2) c->overlap = 0;
}

/* The segment and parameter u gives (tmk.h: clamp to [0, nseg], s = min(floor(u), nseg - 1)). */
static void spline_locate(const struct fz_case *c, long double u, size_t *s, long double *t)
{
    const long double ns = (long double)c->nseg;
    const long double uc = u < 0.0L ? 0.0L : u > ns ? ns : u;
    long double fl = floorl(uc);
    if (fl > ns - 1.0L) fl = ns - 1.0L;
    *s = (size_t)fl;
    /* s is an index, so u = -0 gives t = -0 - 0 = -0 (not -0 - floor(-0) = +0). */
    *t = uc - (long double)*s;
}

static fz_expect expect_spline(const fz_case *c, size_t ch, size_t i)
{
    const fz_prec *p = c->e->prec;
    size_t s;
    long double t, k[4];
    fz_expect x;
    if (c->e->kind == FZ_SAMPLE) {
        const size_t last = c->nseg * c->per;
        s = i == last ? c->nseg - 1 : i / c->per;
        t = i == last ? 1.0L : (long double)(i % c->per) / (long double)c->per;
        for (int j = 0; j < 4; j++) k[j] = p->get(c->pts[ch], s * c->step + (size_t)j);
        x = expect_point(p, FZ_DIRECT, &c->m, t, k, 0.0);
        long double skm = 0.0L;
        for (int j = 0; j < 4; j++) {
            long double am = 0.0L;
            for (int r = 0; r < 4; r++) am += fabsl(c->m.m[r][j]);
            skm += am * fabsl(k[j]);
        }
        x.bound += p->eps_sample * skm;
        return x;
    }
    const long double u = p->get(c->t, i);
    if (isnan(u)) {
        x = (fz_expect){0.0L, 0.0L, 0, 1};
        return x;
    }
    spline_locate(c, u, &s, &t);
    for (int j = 0; j < 4; j++) k[j] = p->get(c->pts[ch], s * c->step + (size_t)j);
    x = expect_point(p, FZ_DIRECT, &c->m, t, k, 0.0);
    if (!isfinite(u)) x.applies = 0; /* clamped, but an infinite input all the same */
    return x;
}

typedef struct sp_layout {
    gbuf u, pts[FZ_MAX_CH], out[FZ_MAX_CH];
    const void *up, *pp[FZ_MAX_CH];
    void *op[FZ_MAX_CH];
    int own_out[FZ_MAX_CH];
} sp_layout;

static void sp_lay_out(const fz_case *c, sp_layout *L, const fz_target *tg)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->e->kind == FZ_SAMPLE ? 0 : c->n, nout = c->n;
    size_t spare = tg->what == TG_T ? n : 0;
    L->up = gbuf_make(&L->u, p->esz, c->off_t + spare, n, spare, c->t, NULL);
    for (size_t ch = 0; ch < c->nch; ch++) {
        spare = tg->what == TG_KNOT && tg->ch == ch ? c->npts : 0;
        L->pp[ch] = gbuf_make(&L->pts[ch], p->esz, c->off_pts[ch] + spare, c->npts, spare,
                              c->pts[ch], NULL);
        L->own_out[ch] = tg->what != TG_NONE || c->inplace[ch] != 0;
        if (L->own_out[ch]) {
            spare = tg->what == TG_OUT && tg->ch == ch ? nout : 0;
            L->op[ch] = gbuf_make(&L->out[ch], p->esz, c->off_out[ch] + spare, nout, spare, NULL,
                                  p->canary);
        } else {
            L->op[ch] = (void *)L->up;
        }
    }
}

static void sp_tear_down(const fz_case *c, sp_layout *L)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->e->kind == FZ_SAMPLE ? 0 : c->n;
    if (L->op[0] != L->up && memcmp(L->up, c->t, n * p->esz)) fz_fail("u was written");
    gbuf_free(&L->u, "u");
    for (size_t ch = 0; ch < c->nch; ch++) {
        if (memcmp(L->pp[ch], c->pts[ch], c->npts * p->esz)) fz_fail("points %zu were written", ch);
        gbuf_free(&L->pts[ch], "points");
        if (L->own_out[ch]) gbuf_free(&L->out[ch], "out");
    }
}

static tmk_status sp_invoke(const fz_case *c, const sp_layout *L, int single)
{
    const fz_entry *e = c->e;
    if (e->kind == FZ_SAMPLE)
        return e->sample(&c->m, c->step, L->pp[0], c->npoints, c->per, L->op[0], c->nout);
    if (e->kind == FZ_SPLINE || single)
        return e->spline(&c->m, c->step, L->pp[0], c->npoints, L->up, L->op[0], c->n);
    return e->spline_batched(&c->m, c->step, L->pp, c->npoints, L->up, L->op, c->nch, c->n);
}

/* One spline call on fresh arrays, res[ch] (when not NULL) getting the outputs: checks the
 * status, the guards, the inputs, and (when refused) that nothing was written. */
static void sp_run(const fz_case *c, void *const *res)
{
    static const fz_target none = {TG_NONE, 0, 0};
    sp_layout L;
    sp_lay_out(c, &L, &none);
    const tmk_status s = sp_invoke(c, &L, 0);
    if (s != c->want)
        fz_fail("%s (step %zu, npoints %zu, per %zu, n %zu) returned %d, want %d", c->e->name,
                c->step, c->npoints, c->per, c->n, (int)s, (int)c->want);
    const fz_prec *p = c->e->prec;
    for (size_t ch = 0; ch < c->nch; ch++) {
        if (s != TMK_OK && L.own_out[ch])
            for (size_t i = 0; i < c->n; i++)
                if (bits_at(p, L.op[ch], i) != canary_bits(p))
                    fz_fail("a refused spline call wrote out[%zu][%zu]", ch, i);
        if (res) memcpy(res[ch], L.op[ch], c->n * p->esz);
    }
    sp_tear_down(c, &L);
}

/* Overlaps a spline call must refuse: out over u (partial; batched: exact too), out over points
 * (exact or partial), batched out over another channel's output. */
static void sp_run_overlap(const fz_case *c)
{
    const int batched = c->e->kind == FZ_SPLINE_BATCHED;
    const size_t v = batched ? (size_t)c->ov_c : 0, w = (size_t)c->ov_d;
    int shape = c->overlap % (batched && c->nch > 1 ? 4 : 2);
    long shift = c->ov_shift;
    fz_target tg = {TG_T, 0, 0};
    if (c->e->kind == FZ_SAMPLE) shape = 1;
    switch (shape) {
    case 0: if (batched && (c->ov_j & 1)) shift = 0; break;         /* u */
    case 1: tg = (fz_target){TG_KNOT, batched ? w : 0, 0};          /* points */
            if (c->ov_j & 1) shift = 0;
            break;
    case 2: tg = (fz_target){TG_OUT, w, 0}; shift = 0; break;       /* out[w] exactly */
    default: tg = (fz_target){TG_OUT, w, 0}; break;                 /* out[w] partially */
    }
    /* ov_shift was drawn against the n decoded before decode_spline, which may shrink n (a sample
     * call's n is its nout): keep |shift| below both the output's and the target's length, or the
     * "overlap" misses and the accepted call writes into the guard region before the target. */
    const long lim = (long)(tg.what == TG_KNOT && c->npts < c->n ? c->npts : c->n);
    if (shift >= lim) shift = lim - 1;
    if (-shift >= lim) shift = 1 - lim;
    sp_layout L;
    sp_lay_out(c, &L, &tg);
    const unsigned char *target = tg.what == TG_T      ? L.up
                                  : tg.what == TG_KNOT ? L.pp[tg.ch]
                                                       : L.op[tg.ch];
    void *own = L.op[v];
    L.op[v] = (void *)(target + shift * (long)c->e->prec->esz);
    const tmk_status s = sp_invoke(c, &L, 0);
    L.op[v] = own;
    if (s != TMK_ERR_OVERLAP)
        fz_fail("spline overlap shape %d (target %d, shift %ld) returned %d, not TMK_ERR_OVERLAP",
                shape, tg.what, shift, (int)s);
    const fz_prec *p = c->e->prec;
    for (size_t ch = 0; ch < c->nch; ch++)
        for (size_t i = 0; i < c->n; i++)
            if (bits_at(p, L.op[ch], i) != canary_bits(p))
                fz_fail("a refused spline call wrote out[%zu][%zu]", ch, i);
    sp_tear_down(c, &L);
}

/* The direct twin of channel ch: t = u - s and the segment's points gathered, through the
 * entry's direct function on the same ISA; tmk.h promises the same bits (same kernel kind). */
static void sp_twin(const fz_case *c, size_t ch, void *res)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->n;
    void *t = malloc(n * p->esz), *k[4];
    for (int j = 0; j < 4; j++) k[j] = malloc(n * p->esz);
    for (size_t i = 0; i < n; i++) {
        const long double u = p->get(c->t, i);
        size_t s = 0;
        long double tt = u;
        if (!isnan(u)) spline_locate(c, u, &s, &tt);
        p->put(t, i, tt, 0);
        for (int j = 0; j < 4; j++)
            memcpy((unsigned char *)k[j] + i * p->esz,
                   (const unsigned char *)c->pts[ch] + (s * c->step + (size_t)j) * p->esz, p->esz);
    }
    const void *const kc[4] = {k[0], k[1], k[2], k[3]};
    const tmk_status st = c->e->single(&c->m, t, kc, res, n);
    if (st != TMK_OK) fz_fail("the direct twin returned %d", (int)st);
    free(t);
    for (int j = 0; j < 4; j++) free(k[j]);
}

static void run_spline_case(const fz_case *c)
{
    const fz_prec *p = c->e->prec;
    if (c->n == 0 || c->want != TMK_OK || c->overlap) {
        /* Empty, refused or overlapping: the same on every ISA, so once each. */
        for (int a = 0; a < nisas; a++) {
            tmk_isa_select((tmk_isa)isas[a]);
            fz_cur_isa = tmk_isa_name((tmk_isa)isas[a]);
            if (c->overlap)
                sp_run_overlap(c);
            else
                sp_run(c, NULL);
        }
        return;
    }
    fz_expect *ex[FZ_MAX_CH];
    for (size_t ch = 0; ch < c->nch; ch++) {
        ex[ch] = malloc(c->n * sizeof(fz_expect));
        for (size_t i = 0; i < c->n; i++) ex[ch][i] = expect_spline(c, ch, i);
    }
    const size_t bytes = c->n * p->esz;
    void *res[TMK_ISA_COUNT][FZ_MAX_CH] = {{0}};
    void *twin = malloc(bytes);
    int first_of_group[2] = {-1, -1};
    const int batched = c->e->kind == FZ_SPLINE_BATCHED;
    for (int a = 0; a < nisas; a++) {
        const int isa = isas[a];
        tmk_isa_select((tmk_isa)isa);
        fz_cur_isa = tmk_isa_name((tmk_isa)isa);
        for (size_t ch = 0; ch < c->nch; ch++) res[isa][ch] = malloc(bytes);
        sp_run(c, res[isa]);
        for (size_t ch = 0; ch < c->nch; ch++) {
            check_results(c, ch, ex[ch], res[isa][ch], 1);
            if (c->e->kind == FZ_SAMPLE) continue;
            /* Batched channel = single-channel spline call; spline = direct on the gathered
             * segments: bit for bit, when the kernel kinds agree. */
            const size_t size = batched ? c->n * c->nch : c->n;
            if (batched && kind_for(c, size, c->nch) == kind_for(c, c->n, 1)) {
                fz_case d = *c;
                d.nch = 1;
                d.pts[0] = c->pts[ch];
                d.off_pts[0] = c->off_pts[ch];
                d.off_out[0] = c->off_out[ch];
                fz_entry single = *c->e;
                single.kind = FZ_SPLINE;
                d.e = &single;
                sp_run(&d, &twin);
                const size_t i = first_difference(p, res[isa][ch], twin, c->n);
                if (i < c->n)
                    fz_fail("batched spline channel %zu sample %zu = %La, single-channel %La", ch,
                            i, p->get(res[isa][ch], i), p->get(twin, i));
            }
            if (kind_for(c, size, batched ? c->nch : 1) == kind_for(c, c->n, 1)) {
                sp_twin(c, ch, twin);
                const size_t i = first_difference(p, res[isa][ch], twin, c->n);
                if (i < c->n)
                    fz_fail("spline channel %zu sample %zu (u %La) = %La, direct on its segment "
                            "%La", ch, i, p->get(c->t, i), p->get(res[isa][ch], i),
                            p->get(twin, i));
            }
        }
        const int g = fz_fused[isa];
        if (first_of_group[g] < 0) {
            first_of_group[g] = isa;
            continue;
        }
        for (size_t ch = 0; ch < c->nch; ch++) {
            const size_t i = first_difference(p, res[isa][ch], res[first_of_group[g]][ch], c->n);
            if (i < c->n)
                fz_fail("spline channel %zu sample %zu: %s and %s differ (same fusedness)", ch, i,
                        tmk_isa_name((tmk_isa)isa), tmk_isa_name((tmk_isa)first_of_group[g]));
        }
    }
    free(twin);
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        for (size_t ch = 0; ch < c->nch; ch++) free(res[i][ch]);
    for (size_t ch = 0; ch < c->nch; ch++) free(ex[ch]);
}

/* ---- One input ------------------------------------------------------------------------------ */

static void check_isa_select(int req)
{
    const tmk_isa before = tmk_isa_active();
    const tmk_status s = tmk_isa_select((tmk_isa)req);
    const int avail = req >= 0 && req < TMK_ISA_COUNT && tmk_isa_available((tmk_isa)req);
    if (avail ? s != TMK_OK : s != TMK_ERR_UNSUPPORTED)
        fz_fail("tmk_isa_select(%d) returned %d", req, (int)s);
    const tmk_isa after = tmk_isa_active();
    if (after != (avail ? (tmk_isa)req : before))
        fz_fail("tmk_isa_select(%d) left %s active (was %s)", req, tmk_isa_name(after),
                tmk_isa_name(before));
}

/* Zero samples: TMK_OK whatever the pointers, on every entry. */
static void check_empty(const fz_case *c)
{
    const void *const nk[4] = {NULL, NULL, NULL, NULL};
    tmk_status s;
    if (c->e->kind == FZ_BATCHED) {
        s = c->e->batched(NULL, NULL, NULL, NULL, c->nch, 0);
        if (s == TMK_OK) s = c->e->batched(NULL, NULL, NULL, NULL, 0, 1);
    } else if (c->e->kind == FZ_SPLINE_BATCHED) {
        s = c->e->spline_batched(NULL, 1, NULL, 4, NULL, NULL, c->nch, 0);
        if (s == TMK_OK) s = c->e->spline_batched(NULL, 1, NULL, 4, NULL, NULL, 0, 1);
    } else if (c->e->kind == FZ_SPLINE) {
        s = c->e->spline(NULL, 1, NULL, 4, NULL, NULL, 0);
    } else if (c->e->kind == FZ_SAMPLE) {
        s = c->e->sample(NULL, 1, NULL, 4, 1, NULL, 0);
    } else {
        s = c->e->single(NULL, NULL, nk, NULL, 0);
    }
    if (s != TMK_OK) fz_fail("an empty call returned %d", (int)s);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    const char *lit = getenv("TMK_FUZZ_LITERAL");
    const char *verb = getenv("TMK_FUZZ_VERBOSE");
    fz_verbose = verb && *verb == '1';
    for (const char *q = lit ? lit : ""; *q; q++) fz_strict[*q & 127] = 1;
    if (lit && strstr(lit, "all")) fz_strict['w'] = fz_strict['c'] = fz_strict['m'] = fz_strict['r'] = 1;
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (tmk_isa_available((tmk_isa)i)) isas[nisas++] = i;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_src r;
    src_init(&r, data, size);
    fz_case c;
    decode(&r, &c);
    fz_cur = &c;
    fz_cur_isa = "-";
    if (fz_verbose) print_case(&c);
    const fz_prec *p = c.e->prec;
    check_isa_select(c.isa_req);
    tmk_specialize(c.spec);

    tmk_lut *lut = NULL;
    if (IS_SPLINE(c.e->kind)) {
        check_empty(&c);
        run_spline_case(&c);
        goto done;
    }

    /* The table, when the entry needs one: its status is fixed by the size and the basis. */
    const void *head = &c.m;
    if (c.e->kind == FZ_TABLE) {
        int finite = 1;
        for (int i = 0; i < 16; i++) finite &= isfinite(c.m.m[i / 4][i % 4]) != 0;
        const tmk_status want = (c.entries < 2 || c.entries > TMK_LUT_MAX_ENTRIES) ? TMK_ERR_SIZE
                                : finite ? TMK_OK : TMK_ERR_DOMAIN;
        lut = (tmk_lut *)(uintptr_t)1;
        const tmk_status s = tmk_lut_create(&c.m, c.entries, &lut);
        if (s != want || (s == TMK_OK) != (lut != NULL))
            fz_fail("tmk_lut_create(%zu entries) returned %d, want %d (lut %p)", c.entries,
                    (int)s, (int)want, (void *)lut);
        if (!lut) {
            check_empty(&c);
            goto done;
        }
        if (tmk_lut_entries(lut) != c.entries) fz_fail("tmk_lut_entries disagrees");
        head = lut;
    }
    check_empty(&c);
    if (c.n == 0) goto done;

    if (c.overlap) {
        for (int a = 0; a < nisas; a++) {
            tmk_isa_select((tmk_isa)isas[a]);
            fz_cur_isa = tmk_isa_name((tmk_isa)isas[a]);
            run_overlap(&c, head);
            if (c.e->kind == FZ_REFERENCE) break;
        }
        goto done;
    }

    /* What every channel's samples must give, computed once. */
    const double E = lut ? tmk_lut_weight_error(lut) : 0.0;
    if (lut) {
        if (!(E >= 0.0)) fz_fail("tmk_lut_weight_error = %a", E);
    }
    fz_expect *ex[FZ_MAX_CH];
    for (size_t ch = 0; ch < c.nch; ch++) {
        ex[ch] = malloc(c.period * sizeof(fz_expect));
        for (size_t i = 0; i < c.period; i++) {
            long double k[4];
            for (int j = 0; j < 4; j++) k[j] = p->get(c.k[ch][j], i);
            ex[ch][i] = expect_point(p, c.e->kind, &c.m, p->get(c.t, i), k, E);
        }
    }
    if (lut) {
        /* E must bound the interpolation error of the exact weights at every t the case has,
         * and stay within the h^2/8 max|w''| that tmk.h names (rounded up by a hair). */
        const long double last = (long double)(c.entries - 1), h = 1.0L / last;
        long double wpp = 0.0L;
        for (int j = 0; j < 4; j++) {
            const long double a0 = fabsl(2.0L * c.m.m[1][j]);
            const long double a1 = fabsl(6.0L * c.m.m[0][j] + 2.0L * c.m.m[1][j]);
            wpp = fmaxl(wpp, fmaxl(a0, a1));
        }
        const long double cap = h * h / 8.0L * wpp;
        if (cap <= DBL_MAX && !((long double)E <= cap * (1.0L + 0x1p-30L)))
            fz_fail("tmk_lut_weight_error %a exceeds h^2/8 max|w''| = %La", E, h * h / 8.0L * wpp);
        for (size_t i = 0; i < c.period; i++) {
            const long double t = p->get(c.t, i);
            if (!(t >= 0.0L && t <= 1.0L)) continue;
            long double x = t * last, fl = floorl(x);
            if (fl > last - 1.0L) fl = last - 1.0L;
            const long double f = x - fl, t0 = fl / last, t1 = (fl + 1.0L) / last;
            for (int j = 0; j < 4; j++) {
                long double w = 0.0L, w0 = 0.0L, w1 = 0.0L, mag = 0.0L;
                for (int rr = 0; rr < 4; rr++) {
                    const int pw = 3 - rr;
                    w += powl(t, pw) * c.m.m[rr][j];
                    w0 += powl(t0, pw) * c.m.m[rr][j];
                    w1 += powl(t1, pw) * c.m.m[rr][j];
                    mag += fabsl(c.m.m[rr][j]);
                }
                const long double err = fabsl(w - (w0 + f * (w1 - w0)));
                if (!(err <= (long double)E + LD_SLACK * 4.0L * mag))
                    fz_fail("table interpolation error %La at t=%La (weight %d) > E = %a", err, t,
                            j, E);
            }
        }
    }

    const int canary_possible = input_has_canary(&c);
    const size_t bytes = c.n * p->esz;
    void *res[TMK_ISA_COUNT][FZ_MAX_CH] = {{0}};
    int first_of_group[2] = {-1, -1};
    static const fz_target none = {TG_NONE, 0, 0};
    fz_layout L;
    lay_out(&c, &L, &none);
    const int big = c.n > FZ_MAX_N;
    for (int a = 0; a < nisas; a++) {
        const int isa = isas[a];
        /* The streaming sizes cost seconds a run: spend them on the ISAs that stream (the
         * scalar kernels have no streaming path; sse2 runs the same operations). */
        if (big && isa == TMK_ISA_SCALAR && nisas > 1) continue;
        if (c.e->kind != FZ_REFERENCE) {
            if (tmk_isa_select((tmk_isa)isa) != TMK_OK) fz_fail("cannot select %d", isa);
            fz_cur_isa = tmk_isa_name((tmk_isa)isa);
        }
        for (size_t ch = 0; ch < c.nch; ch++) res[isa][ch] = malloc(bytes);
        run_valid(&c, head, &L, res[isa]);
        for (size_t ch = 0; ch < c.nch; ch++) check_results(&c, ch, ex[ch], res[isa][ch], canary_possible);
        /* Batched equals direct bit for bit when both calls take the same kernel kind. */
        if (c.e->kind == FZ_BATCHED && kind_for(&c, call_size(&c), c.nch) == kind_for(&c, c.n, 1)) {
            void *twin = malloc(bytes);
            for (size_t ch = 0; ch < c.nch; ch++) {
                run_twin(&c, head, ch, twin);
                const size_t i = first_difference(p, res[isa][ch], twin, c.n);
                if (i < c.n)
                    fz_fail("batched channel %zu sample %zu = %La, direct gives %La (t %La, knots "
                            "%La %La %La %La)", ch, i, p->get(res[isa][ch], i), p->get(twin, i),
                            p->get(c.t, i), p->get(c.k[ch][0], i), p->get(c.k[ch][1], i),
                            p->get(c.k[ch][2], i), p->get(c.k[ch][3], i));
            }
            free(twin);
        }
        /* The quadratic and linear kinds equal the general kernel bit for bit for finite t. */
        const tmk_kind kind =
            c.e->kind == FZ_TABLE ? TMK_KIND_GENERAL : kind_for(&c, call_size(&c), c.nch);
        if (c.e->kind != FZ_REFERENCE && !big &&
            (kind == TMK_KIND_QUADRATIC || kind == TMK_KIND_LINEAR)) {
            void *gen[FZ_MAX_CH];
            for (size_t ch = 0; ch < c.nch; ch++) gen[ch] = malloc(bytes);
            tmk_specialize(0);
            run_valid(&c, head, &L, gen);
            tmk_specialize(1);
            for (size_t ch = 0; ch < c.nch; ch++) {
                const size_t i = first_difference_finite_t(&c, res[isa][ch], gen[ch]);
                if (i < c.n)
                    fz_fail("%s kind gives %La at channel %zu sample %zu, general %La",
                            tmk_kind_name(kind), p->get(res[isa][ch], i), ch, i,
                            p->get(gen[ch], i));
                free(gen[ch]);
            }
        }
        if (c.e->kind == FZ_REFERENCE) break; /* not dispatched: one run is all there is */
        const int g = fz_fused[isa];
        if (first_of_group[g] < 0) {
            first_of_group[g] = isa;
        } else {
            const int o = first_of_group[g];
            for (size_t ch = 0; ch < c.nch; ch++) {
                const size_t i = first_difference(p, res[isa][ch], res[o][ch], c.n);
                if (i < c.n)
                        fz_fail("channel %zu sample %zu: %s gives %La, %s gives %La (same "
                                "fusedness)",
                                ch, i, tmk_isa_name((tmk_isa)isa), p->get(res[isa][ch], i),
                                tmk_isa_name((tmk_isa)o), p->get(res[o][ch], i));
            }
        }
    }
    tear_down(&c, &L);
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        for (size_t ch = 0; ch < c.nch; ch++) free(res[i][ch]);
    for (size_t ch = 0; ch < c.nch; ch++) free(ex[ch]);
done:
    tmk_specialize(1);
    tmk_lut_destroy(lut);
    free_case(&c);
    fz_cur = NULL;
    return 0;
}
