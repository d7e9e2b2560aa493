/* fuzz.h -- what the files of the libFuzzer target share: the input reader, precisions, entries and drivers, the case, guards and the oracle's interface. */
/*
 * The target (fuzz_eval.c has the overview) is split by what each part does:
 *   input.c         the input reader, the value generators of each precision, the common decoding
 *   oracle.c        what a result must be (tests/contract.h), and how results are compared
 *   guard.c         guard-page-like arrays: poisoned, canary-filled prefixes, exact-size blocks
 *   drive_eval.c    the driver of reference, direct, batched and table entries
 *   drive_spline.c  the driver of spline eval, batched spline eval and spline sampling
 *   drive_curve.c   the driver of curve objects (create, eval); curve_create.c its create
 *                   calls, curve_model.c its model of tmk.h, curve_layout.c an evaluation's
 *                   memory (curve.h between them)
 *   drive_arclen.c  the driver of the arc-length calls; arclen_model.c the exact arc length
 *   fuzz_eval.c     the libFuzzer entry and the dispatcher (the list of drivers)
 * A driver owns its entries (the functions it calls) and everything specific to them: the rest of
 * their decoding, the arrays they are called on, and the checks. The checks work on long double and
 * never see the element type.
 */
#ifndef TMK_FUZZ_H
#define TMK_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "tmk.h"
#include "contract.h"

/* Loops over samples that tell the fuzzer nothing new: no coverage callbacks in them. */
#define FZ_HOT __attribute__((no_sanitize("coverage")))

/* ---- Input (input.c) ------------------------------------------------------------------------ */

/* Reads the fuzzer's bytes, then an xorshift generator seeded by all of them, so short inputs still
 * describe long arrays. */
typedef struct fz_src {
    const uint8_t *p;
    size_t left;
    uint64_t s;
} fz_src;

void src_init(fz_src *r, const uint8_t *p, size_t n);
uint8_t src_u8(fz_src *r);
uint32_t src_u16(fz_src *r);
uint32_t src_u32(fz_src *r);
uint64_t src_u64(fz_src *r);

/* How an array's values are drawn. */
enum { ST_RAW, ST_SCALED, ST_UNIT, ST_SPECIAL, ST_MIXED, ST_INT, ST_CONST, ST_COUNT };

typedef struct fz_style {
    int style, param;
    uint8_t konst[8]; /* ST_CONST: the raw element */
} fz_style;

/* One element type. A new precision needs one of these (and contract.h's constants for it). */
typedef struct fz_prec {
    const char *name;
    size_t esz;
    tc_prec tc;     /* its contract */
    size_t max_per; /* the largest per_segment tmk_spline_sample accepts (tmk.h) */
    long double (*get)(const void *a, size_t i);
    /* a[i] = v rounded to the element type, or (below) the element just below that */
    void (*put)(void *a, size_t i, long double v, int below);
    void (*gen)(fz_src *r, const fz_style *st, void *dst, size_t n);
    uint8_t canary[8]; /* an unwritten output element: a NaN no generator produces */
} fz_prec;

extern const fz_prec fz_f32, fz_f64;

/* Element i of a as raw bits (esz <= 8), without a call per element. */
FZ_HOT static inline uint64_t fz_bits(const fz_prec *p, const void *a, size_t i)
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

/* ---- Entries and drivers -------------------------------------------------------------------- */

/* What the common decoding (fz_decode_layout) reads for an entry. */
enum {
    FZ_F_CHANNELS = 1,      /* a channel count, 1 .. FZ_MAX_CH */
    FZ_F_STREAM = 2,        /* n past TMK_STREAM_MIN_N (the direct kernels' streaming path) */
    FZ_F_STREAM_CH = 4,     /* channel-samples past TMK_STREAM_MIN_N (the batched streaming path) */
};

struct fz_case;
typedef struct fz_driver fz_driver;

/* drive_eval.c: tmk_eval_f32 / _f64 through one signature (head: the basis), for the drivers whose
 * results must equal the direct kernel's. */
typedef tmk_status (*fz_direct_fn)(const void *head, const void *t, const void *const k[4],
                                   void *out, size_t n);
tmk_status fz_direct_f32(const void *head, const void *t, const void *const k[4], void *out,
                         size_t n);
tmk_status fz_direct_f64(const void *head, const void *t, const void *const k[4], void *out,
                         size_t n);

/* One public entry point: kind and fns are its driver's (the kind of call, the functions it calls
 * through adapters of the driver's own signatures). */
typedef struct fz_entry {
    const char *name;
    const fz_prec *prec;
    int kind;
    unsigned flags; /* FZ_F_ */
    const void *fns;
} fz_entry;

struct fz_driver {
    const char *name;
    const fz_entry *entries;
    size_t nentries;
    /* Decodes the rest of a case after the common head (entry, ISA, tmk_specialize, basis). */
    void (*decode)(fz_src *r, struct fz_case *c);
    /* Runs every check of the case, on every available ISA. */
    void (*run)(struct fz_case *c);
    /* Optional: prints what is specific to the driver's cases, and the inputs of output i of
     * channel ch (when a result fails). */
    void (*describe)(const struct fz_case *c);
    void (*explain)(const struct fz_case *c, size_t ch, size_t i);
};

/* ---- The case ------------------------------------------------------------------------------- */

#define FZ_MAX_CH 6
#define FZ_MAX_N 8192

typedef struct fz_case {
    const fz_entry *e;
    const fz_driver *drv;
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
    /* Control points (splines: t holds u; points per channel, npts elements allocated, npoints
     * claimed). */
    size_t step, npoints, npts, nseg, per, nout;
    int shape_ok;            /* npoints and step make a spline (else TMK_ERR_SIZE) */
    int umode;               /* how u is drawn */
    tmk_status want;         /* the status the call must return */
    void *pts[FZ_MAX_CH];
    unsigned off_pts[FZ_MAX_CH];
    void *ext;               /* a driver's own fields (one malloc block, freed with the case) */
} fz_case;

/* input.c: the common head, then the driver's decode. */
void fz_decode(fz_src *r, fz_case *c);
/* input.c, for drivers: n, channels, table size, overlap, in-place outputs, offsets and value
 * styles, as the entry's flags ask. */
void fz_decode_layout(fz_src *r, fz_case *c);
/* input.c: t (n elements, drawn in its style for one period and tiled). */
void fz_decode_t(fz_src *r, fz_case *c);
/* input.c: an array of n elements drawn in style st for period elements, then tiled. */
void *fz_draw(fz_src *r, const fz_prec *p, const fz_style *st, size_t period, size_t n);
void fz_free_case(fz_case *c);
void fz_print_case(const fz_case *c);

/* fuzz_eval.c: the entry the first byte selects (drivers in the dispatcher's order), the run's
 * state, and the failure report. */
const fz_entry *fz_entry_at(uint8_t b, const fz_driver **drv);
extern const fz_case *fz_cur;
extern const char *fz_cur_isa;
extern int fz_isas[TMK_ISA_COUNT], fz_nisas; /* the available ISAs */
extern int fz_verbose;                       /* TMK_FUZZ_VERBOSE=1: print each decoded case */
/* Selects isa (it must be available) and names it in failure reports. */
void fz_select(int isa);
__attribute__((noreturn, format(printf, 1, 2))) void fz_fail(const char *fmt, ...);

/* ---- Guarded arrays (guard.c) --------------------------------------------------------------- */

/* An array of n elements after pre poisoned, canary-filled elements and before post spare ones
 * (post is 0 except where an overlap needs room), in a block of exactly that size, so that ASan
 * reports the first access past the end and the poisoned prefix reports the first before it. */
typedef struct gbuf {
    unsigned char *block;
    void *data;
    size_t pre, n, post, esz;
} gbuf;

/* init: the n elements to copy in, or NULL for canaries. */
void *gbuf_make(gbuf *g, size_t esz, size_t pre, size_t n, size_t post, const void *init,
                const uint8_t *canary);
/* Checks the guards (what names the array) and frees the block. */
void gbuf_free(gbuf *g, const char *what);
/* Fills n elements with p's canary. */
void fz_fill_canary(const fz_prec *p, void *a, size_t n);
/* Aborts unless each of nch outputs of n elements still holds its canary (a refused call writes
 * nothing). */
void fz_check_unwritten(const fz_case *c, void *const *op, size_t nch, size_t n, const char *what);

/* The array an overlapping output slides over: it gets n spare elements on each side. */
enum { TG_NONE, TG_T, TG_KNOT, TG_OUT };
typedef struct fz_target {
    int what;
    size_t ch;
    int j;
} fz_target;

/* ---- The oracle (oracle.c) ------------------------------------------------------------------ */

/* The TC_COND_ bits TMK_FUZZ_LITERAL drops (see oracle.c), and the curve driver's own. */
enum {
    FZ_COND_H = 1u << 8, /* curve coefficients below big (tmk.h's curve conditions lack it) */
    FZ_COND_S = 1u << 9, /* arc length: the coefficients' squares normal in double (nor this) */
    FZ_COND_B = 1u << 10, /* arc length: bounds on built-in kinds only (nor this) */
};
extern unsigned fz_drop;
void fz_literal_parse(const char *lit);

/* What one sample of the case must give (contract.h), on path, at t with knots k; E the table's
 * weight error (table path). */
tc_expect fz_expect(const fz_case *c, tc_path path, long double t, const long double k[4], double E);
/* Checks channel ch's n results against ex (ex[i % period]); canary_possible: an input holds the
 * canary's bits, so an output equal to it may have been written. */
void fz_check_results(const fz_case *c, size_t ch, const tc_expect *ex, const void *res,
                      int canary_possible);
/* tmk_lut_weight_error E of the case's table: within tmk.h's cap, and bounding the interpolation
 * error of the exact weights at every t of the case. */
void fz_check_table_error(const fz_case *c, double E);

/* The first element where a and b differ (two NaNs are equal), or n; _finite_t: over the samples
 * whose t is finite. */
size_t fz_first_difference(const fz_prec *p, const void *a, const void *b, size_t n);
size_t fz_first_difference_finite_t(const fz_case *c, const void *a, const void *b);

/* The kernel kind a call takes (tmk.h's rules: the basis, size -- batched: channel-samples --, the
 * number of channels and tmk_specialize). */
tmk_kind fz_kind_for(const fz_case *c, size_t size, size_t nch);

/* Bit-for-bit agreement of the ISAs of one fusedness (tmk.h): the first ISA of each group run is
 * remembered, every later one compared with it. */
typedef struct fz_groups {
    int first[2];
} fz_groups;
void fz_groups_init(fz_groups *g);
/* res[isa][ch]: nch outputs of n elements per ISA run so far. */
void fz_groups_check(fz_groups *g, const fz_case *c, int isa, void *const res[TMK_ISA_COUNT][FZ_MAX_CH]);

#endif /* TMK_FUZZ_H */
