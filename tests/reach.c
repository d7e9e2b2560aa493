/* reach.c -- the library's paths that ordinary calls cannot steer into: allocation failure, a lost dispatch race, refusal everywhere, a float spline's last segment, a curve's coefficients. */
/*
 * Usage: reach nomem|coefficients|select-first|unsupported|spline-end
 * Built with -Wl,--wrap for malloc, calloc, realloc, aligned_alloc, free and getenv (tests/meson.build), so that
 * the calls libtmk.a makes go through the wrappers below: a chosen allocation fails, or reading
 * TMK_ISA is the moment another thread selects an ISA. One case per process (the dispatcher
 * resolves once per process).
 */
#define _POSIX_C_SOURCE 200809L
#include <malloc.h>
#define TT_WANT_CHECK
#include "contract.h"
#include "testing.h"
#include "testutil.h"

/* ---- allocation: the fail_at-th call fails; what succeeds while armed is tracked until freed -- */

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void *__real_aligned_alloc(size_t a, size_t n);
void __real_free(void *p);
char *__real_getenv(const char *name);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
void *__wrap_aligned_alloc(size_t a, size_t n);
void __wrap_free(void *p);
char *__wrap_getenv(const char *name);

enum { MAXLIVE = 16 };
static int armed, calls, fail_at;
static int shrink_failed; /* the failed call was a realloc that does not grow its block */
static void *live[MAXLIVE];
static int nlive;

static void *tracked(void *p)
{
    if (p && armed && nlive < MAXLIVE) live[nlive++] = p;
    return p;
}

static int inject(void)
{
    return armed && ++calls == fail_at;
}

void *__wrap_malloc(size_t n) { return inject() ? NULL : tracked(__real_malloc(n)); }
void *__wrap_calloc(size_t n, size_t size) { return inject() ? NULL : tracked(__real_calloc(n, size)); }
static void untrack(void *p)
{
    for (int i = 0; i < nlive; i++)
        if (live[i] == p) live[i] = live[--nlive];
}
/* A failing realloc keeps its block; one that moves it frees the old one. */
void *__wrap_realloc(void *p, size_t n)
{
    if (inject()) {
        shrink_failed = p && n <= malloc_usable_size(p);
        return NULL;
    }
    void *q = __real_realloc(p, n);
    if (q) untrack(p), tracked(q);
    return q;
}
void *__wrap_aligned_alloc(size_t a, size_t n) { return inject() ? NULL : tracked(__real_aligned_alloc(a, n)); }
void __wrap_free(void *p)
{
    untrack(p);
    __real_free(p);
}

/* One object the library allocates: make it (status, and the object or NULL in *obj), check a
 * working one, free it. */
typedef struct maker {
    const char *what;
    int min_allocs; /* allocations it makes: fewer seen means the wrappers miss the allocator */
    tmk_status (*make)(void **obj);
    int (*works)(const void *obj);
    void (*destroy)(void *obj);
} maker;

static const tmk_basis *cr(void)
{
    static tmk_basis m;
    m = tmk_basis_catmull_rom();
    return &m;
}
static tmk_status make_lut(void **o) { return tmk_lut_create(cr(), 1000, (tmk_lut **)o); }
static int lut_works(const void *o) { return tmk_lut_entries(o) == 1000; }
static void lut_destroy(void *o) { tmk_lut_destroy(o); }

static const double bz_points[7][2] = {{0, 0}, {1, 3}, {4, 3}, {5, 0}, {7, -2}, {8, 1}, {9, 0}};
static const tmk_curve_spec bz_spec = {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0.0, NULL, 0, 2, 0u};
static tmk_status make_curve(void **o) { return tmk_curve_create_f64(&bz_spec, &bz_points[0][0], 7, 2, (tmk_curve **)o); }
static int curve_works(const void *o) { return tmk_curve_segments(o) == 2; }
static int plain_curve_works(const void *o) { return curve_works(o) && tmk_curve_arclen_pieces(o) == 0 && tmk_curve_arclen_bytes(o) == 0; }
/* The same curve with its arc-length tables: its length is positive, its tables hold a piece or
 * more a segment (src/testing.h's counts, which a curve without them gives as 0). */
static const tmk_curve_spec bz_arclen_spec = {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0.0, NULL, 0, 2, TMK_CURVE_ARC_LENGTH};
static tmk_status make_arclen(void **o) { return tmk_curve_create_f64(&bz_arclen_spec, &bz_points[0][0], 7, 2, (tmk_curve **)o); }
static int arclen_works(const void *o)
{
    return curve_works(o) && tmk_curve_length(o) > 0 && tmk_curve_arclen_pieces(o) >= 2 && tmk_curve_arclen_bytes(o) > 0;
}
static void curve_destroy(void *o) { tmk_curve_destroy(o); }

/* tmk.h: TMK_ERR_NOMEM and a NULL object when an allocation fails, whichever it is, with nothing
 * left allocated; with every allocation granted, a working object. A realloc that shrinks may
 * fail either way: the object keeps the larger block and works, or the call is refused as above. */
static void nomem_of(const maker *mk)
{
    int failed_calls = 0;
    for (fail_at = 1;; fail_at++) {
        void *obj = &obj; /* not NULL: the call must clear it */
        calls = 0, nlive = 0, armed = 1, shrink_failed = 0;
        const tmk_status s = mk->make(&obj);
        armed = 0;
        if (calls < fail_at || (shrink_failed && s == TMK_OK)) { /* granted, or a shrink kept the block */
            CHECK(s == TMK_OK && obj && mk->works(obj), "%s, no failure injected: status %d", mk->what, (int)s);
            if (s == TMK_OK) mk->destroy(obj);
            CHECK(nlive == 0, "%s: destroy left %d blocks allocated", mk->what, nlive);
            if (calls < fail_at) break;
            continue;
        }
        failed_calls++;
        CHECK(s == TMK_ERR_NOMEM, "%s with allocation %d failing: status %d, want TMK_ERR_NOMEM", mk->what, fail_at, (int)s);
        CHECK(obj == NULL, "%s with allocation %d failing: the object not set to NULL", mk->what, fail_at);
        CHECK(nlive == 0, "%s with allocation %d failing: %d blocks left allocated", mk->what, fail_at, nlive);
        for (int i = 0; i < nlive; i++) __real_free(live[i]);
    }
    CHECK(failed_calls >= mk->min_allocs, "%s: only %d allocations seen", mk->what, failed_calls);
}

static void nomem(void)
{
    /* A table is its struct and two row arrays; a curve one block (six with arc-length tables,
     * and temporary ones). */
    const maker makers[] = {{"tmk_lut_create", 3, make_lut, lut_works, lut_destroy},
                            {"tmk_curve_create_f64", 1, make_curve, plain_curve_works, curve_destroy},
                            {"tmk_curve_create_f64 (TMK_CURVE_ARC_LENGTH)", 6, make_arclen, arclen_works, curve_destroy}};
    for (size_t i = 0; i < sizeof makers / sizeof makers[0]; i++) nomem_of(&makers[i]);
}

/* ---- a curve's coefficients (src/testing.h), as bench/ reads them ------------------------------ */

/* The Bezier segment on p0..p3 in power form, by hand: a3 = -p0 + 3p1 - 3p2 + p3,
 * a2 = 3p0 - 6p1 + 3p2, a1 = 3(p1 - p0), a0 = p0 (exact for these small integers), in rows of
 * TMK_CURVE_PAD(2) = 4 elements, coordinates then zeros, in double and rounded to float. */
static void coefficients(void)
{
    tmk_curve *c = NULL;
    CHECK(tmk_curve_create_f64(&bz_spec, &bz_points[0][0], 7, 2, &c) == TMK_OK, "create");
    size_t pad = 99, pad32 = 99;
    const double *cd = tmk_curve_coefficients_f64(c, &pad);
    const float *cf = tmk_curve_coefficients_f32(c, &pad32);
    CHECK(cd && cf && pad == 4 && pad32 == 4, "pads %zu and %zu, want 4", pad, pad32);
    for (size_t s = 0; cd && cf && pad == 4 && s < 2; s++)
        for (size_t d = 0; d < 4; d++) {
            const double *p[4];
            for (int j = 0; j < 4; j++) p[j] = &bz_points[3 * s + (size_t)j][0];
            const double want[4] = {d < 2 ? -p[0][d] + 3 * p[1][d] - 3 * p[2][d] + p[3][d] : 0.0,
                                    d < 2 ? 3 * p[0][d] - 6 * p[1][d] + 3 * p[2][d] : 0.0,
                                    d < 2 ? 3 * (p[1][d] - p[0][d]) : 0.0, d < 2 ? p[0][d] : 0.0};
            for (int r = 0; r < 4; r++) {
                const size_t at = (4 * s + (size_t)r) * pad + d;
                CHECK(cd[at] == want[r] && cf[at] == (float)want[r], "segment %zu row a%d coordinate %zu: %g and %g, want %g",
                      s, 3 - r, d, cd[at], (double)cf[at], want[r]);
            }
        }
    tmk_curve_destroy(c);
    pad = 99;
    CHECK(tmk_curve_coefficients_f64(NULL, &pad) == NULL && pad == 0, "NULL curve: f64 coefficients");
    pad = 99;
    CHECK(tmk_curve_coefficients_f32(NULL, &pad) == NULL && pad == 0, "NULL curve: f32 coefficients");
    CHECK(tmk_curve_coefficients_f64(NULL, NULL) == NULL, "NULL curve and pad");
    CHECK(tmk_curve_arclen_pieces(NULL) == 0 && tmk_curve_arclen_bytes(NULL) == 0, "NULL curve: arc-length table counts");
}

/* ---- dispatch: another thread's tmk_isa_select lands while first use resolves --------------- */

static int select_in_getenv;

char *__wrap_getenv(const char *name)
{
    if (select_in_getenv && strcmp(name, "TMK_ISA") == 0) {
        select_in_getenv = 0;
        CHECK(tmk_isa_select(TMK_ISA_SCALAR) == TMK_OK, "tmk_isa_select(scalar) during resolution");
    }
    return __real_getenv(name);
}

/* dispatch.c: resolution only replaces NULL, so a select that comes before its store wins, and the
 * first use returns the selected ISA, not the one resolution picked. */
static void select_first(void)
{
    select_in_getenv = 1;
    const tmk_isa first = tmk_isa_active();
    CHECK(first == TMK_ISA_SCALAR, "first use with a racing select returned %s, want scalar", tmk_isa_name(first));
    CHECK(tmk_isa_active() == TMK_ISA_SCALAR, "then active: %s, want scalar", tmk_isa_name(tmk_isa_active()));
    CHECK(select_in_getenv == 0, "first use did not read TMK_ISA");
}

/* ---- refusal: TMK_ISA names no ISA, so every dispatched entry point refuses and writes nothing - */

enum { NU = 40 };

static int untouched(const void *p, size_t bytes)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < bytes; i++)
        if (b[i] != 0xA5) return 0;
    return 1;
}

static void unsupported(void)
{
    CHECK(tmk_isa_active() == TMK_ISA_COUNT, "TMK_ISA=%s: active %s, want none", getenv("TMK_ISA"),
          tmk_isa_name(tmk_isa_active()));
    const tmk_basis m = tmk_basis_catmull_rom();
    static float tf[NU], of[NU], of2[NU];
    static double td[NU], od[NU], od2[NU];
    for (int i = 0; i < NU; i++) tf[i] = (float)i / NU, td[i] = (double)i / NU;
    const tmk_knots_f32 kf = {{tf, tf, tf, tf}};
    const tmk_knots_f64 kd = {{td, td, td, td}};
    float *const outf[2] = {of, of2};
    double *const outd[2] = {od, od2};
    const float *const pf[2] = {tf, tf};
    const double *const pd[2] = {td, td};
    tmk_lut *lut = NULL;
    CHECK(tmk_lut_create(&m, 16, &lut) == TMK_OK, "tmk_lut_create is not dispatched");
    /* Each call refuses, and the outputs keep their canary. */
#define REFUSES(call)                                                                              \
    do {                                                                                           \
        memset(of, 0xA5, sizeof of), memset(of2, 0xA5, sizeof of2);                                \
        memset(od, 0xA5, sizeof od), memset(od2, 0xA5, sizeof od2);                                \
        const tmk_status s_ = (call);                                                              \
        CHECK(s_ == TMK_ERR_UNSUPPORTED, "%s = %d, want TMK_ERR_UNSUPPORTED", #call, (int)s_);     \
        CHECK(untouched(of, sizeof of) && untouched(of2, sizeof of2) && untouched(od, sizeof od) && \
                  untouched(od2, sizeof od2), "%s wrote", #call);                                  \
    } while (0)
    REFUSES(tmk_eval_f32(&m, tf, kf, of, NU));
    REFUSES(tmk_eval_f64(&m, td, kd, od, NU));
    REFUSES(tmk_eval_batched_f32(&m, tf, (tmk_knots_f32[2]){kf, kf}, outf, 2, NU));
    REFUSES(tmk_eval_batched_f64(&m, td, (tmk_knots_f64[2]){kd, kd}, outd, 2, NU));
    REFUSES(tmk_eval_lut_f32(lut, tf, kf, of, NU));
    REFUSES(tmk_eval_lut_f64(lut, td, kd, od, NU));
    REFUSES(tmk_spline_eval_f32(&m, 1, tf, NU, tf, of, NU));
    REFUSES(tmk_spline_eval_f64(&m, 1, td, NU, td, od, NU));
    REFUSES(tmk_spline_eval_batched_f32(&m, 1, pf, NU, tf, outf, 2, NU));
    REFUSES(tmk_spline_eval_batched_f64(&m, 1, pd, NU, td, outd, 2, NU));
    REFUSES(tmk_spline_sample_f32(&m, 1, tf, NU, 1, of, NU - 3 + 1));
    REFUSES(tmk_spline_sample_f64(&m, 1, td, NU, 1, od, NU - 3 + 1));
    tmk_curve *c = NULL;
    CHECK(tmk_curve_create_f64(&bz_arclen_spec, &bz_points[0][0], 7, 2, &c) == TMK_OK, "tmk_curve_create is not dispatched");
    REFUSES(tmk_curve_length_at_f32(c, tf, of, NU));
    REFUSES(tmk_curve_length_at_f64(c, td, od, NU));
    REFUSES(tmk_curve_u_at_length_f32(c, tf, of, NU));
    REFUSES(tmk_curve_u_at_length_f64(c, td, od, NU));
    REFUSES(tmk_curve_sample_by_length_f32(c, NU / 2, 0, outf, 2));
    REFUSES(tmk_curve_sample_by_length_f64(c, NU / 2, 0, outd, 2));
    tmk_curve_destroy(c);
#undef REFUSES
    /* The literal reference is never dispatched. */
    CHECK(tmk_eval_reference_f32(&m, tf, kf, of, NU) == TMK_OK, "tmk_eval_reference_f32 refused");
    tmk_lut_destroy(lut);
}

/* ---- a float spline with more segments than float resolves ------------------------------------ */

/* nseg = 2^24 + 3 rounds up to 2^24 + 4 in float: clamping u at that would put a parameter past the
 * last segment's end (t = 2), extrapolating. tmk.h: a float u resolves a segment only to ulp(u)
 * (2 here), and u is clamped to [0, nseg], so u at or past the end must land on the last segment,
 * between its ends. Points 4, 5, 6, 7 end the chain (the rest 0): Catmull-Rom on them is the line
 * 5 + t, so the last segment spans exactly [5, 6]. */
static void spline_end(void)
{
    const size_t nseg = ((size_t)1 << 24) + 3, npoints = nseg + 3;
    float *p = calloc(npoints, sizeof *p);
    if (!p) {
        fprintf(stderr, "reach: out of memory\n");
        exit(1);
    }
    for (int j = 0; j < 4; j++) p[npoints - 4 + (size_t)j] = (float)(4 + j);
    const tmk_basis m = tmk_basis_catmull_rom();
    const float u[] = {(float)nseg, INFINITY, FLT_MAX, 0x1p25f, (float)(nseg - 1), NAN};
    const size_t nu = sizeof u / sizeof u[0];
    float out[sizeof u / sizeof u[0]];
    for (size_t n = 1; n <= nu; n++) { /* every u as the first lane of a vector and in a tail */
        for (size_t i = 0; i + n <= nu; i++) {
            CHECK(tmk_spline_eval_f32(&m, 1, p, npoints, u + i, out, n) == TMK_OK, "spline eval");
            for (size_t j = 0; j < n; j++) {
                if (u[i + j] != u[i + j])
                    CHECK(out[j] != out[j], "u = NaN gave %a", (double)out[j]);
                else
                    CHECK(out[j] >= 5.0f && out[j] <= 6.0f, "u = %a (of %zu in a call) gave %a, not on the last segment [5, 6]",
                          (double)u[i + j], n, (double)out[j]);
            }
        }
    }
    free(p);
}

int main(int argc, char **argv)
{
    const char *mode = argc == 2 ? argv[1] : "";
    if (strcmp(mode, "nomem") == 0) nomem();
    else if (strcmp(mode, "coefficients") == 0) coefficients();
    else if (strcmp(mode, "select-first") == 0) select_first();
    else if (strcmp(mode, "unsupported") == 0) unsupported();
    else if (strcmp(mode, "spline-end") == 0) spline_end();
    else {
        fprintf(stderr, "usage: reach nomem|coefficients|select-first|unsupported|spline-end\n");
        return 2;
    }
    printf("reach %s: %d checks, %d failures\n", mode, checks, failures);
    return failures ? 1 : 0;
}
