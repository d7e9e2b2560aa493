/* stream.c -- every kernel kind, float and double, direct and batched past TMK_STREAM_MIN_N: each output layout the streaming paths branch on. */
/*
 * Usage: stream --isa NAME [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE)
 * The large-n test in check.c runs one basis in float; the streaming branches of the kernels exist
 * once per kind and element type (kernels/body_kind.h), each its own machine code. Here every kind
 * runs direct and single-channel batched (which keeps the basis's kind) past the threshold, into
 * an output one element off a vector boundary (a head is peeled before the non-temporal stores),
 * and for the first kind also vector-aligned (no head). Inputs repeat a pattern of P samples; every large output must
 * repeat, bit for bit, the pattern's own output (tmk.h: same kind, and batched equals direct),
 * which is held to tmk.h's contract (contract.h), and nothing around an output may change.
 */
#define _POSIX_C_SOURCE 200809L
#define TT_WANT_CHECK
#include "contract.h"
#include "testing.h"
#include "testutil.h"

enum { P = 1000, PAD = 256 };                     /* pattern length; bytes around each output */
static const size_t N = TMK_STREAM_MIN_N + 37;    /* not a whole number of vectors: a tail too */

/* The kind each basis must take, and how it is built. */
typedef struct kind_case { tmk_kind kind; tmk_basis b; } kind_case;

static void make_kinds(tt_rng *r, kind_case kc[TMK_KIND_COUNT])
{
    tmk_basis g;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) g.m[i][j] = (double)tt_mag(r, -2, 1);
    const tmk_basis card = tmk_basis_cardinal(0.3);
    kc[0] = (kind_case){TMK_KIND_GENERAL, g};
    kc[1] = (kind_case){TMK_KIND_QUADRATIC, tmk_basis_derivative(&g)};
    kc[2] = (kind_case){TMK_KIND_LINEAR, tmk_basis_derivative(&kc[1].b)};
    kc[3] = (kind_case){TMK_KIND_CARDINAL, card};
    kc[4] = (kind_case){TMK_KIND_CARDINAL_DERIVATIVE, tmk_basis_derivative(&card)};
    kc[5] = (kind_case){TMK_KIND_BSPLINE, tmk_basis_bspline()};
    kc[6] = (kind_case){TMK_KIND_BEZIER, tmk_basis_bezier()};
    kc[7] = (kind_case){TMK_KIND_HERMITE, tmk_basis_hermite()};
}

/* One element type's inputs: the pattern, and N samples repeating it. Elements are handled as
 * bytes (size es) so that one body serves float and double. */
typedef struct inputs {
    int f64;
    size_t es;
    unsigned char *pt, *pk[4]; /* P samples */
    unsigned char *t, *k[4];   /* N samples */
} inputs;

static long double get(const inputs *in, const unsigned char *p, size_t i)
{
    if (in->f64) {
        double d;
        memcpy(&d, p + i * 8, 8);
        return d;
    }
    float f;
    memcpy(&f, p + i * 4, 4);
    return f;
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n);
    if (!p) {
        fprintf(stderr, "stream: out of memory (%zu bytes)\n", n);
        exit(1);
    }
    return p;
}

static void make_inputs(tt_rng *r, int f64, inputs *in)
{
    in->f64 = f64;
    in->es = f64 ? sizeof(double) : sizeof(float);
    in->pt = xmalloc(P * in->es);
    in->t = xmalloc(N * in->es);
    for (int j = 0; j < 4; j++) {
        in->pk[j] = xmalloc(P * in->es);
        in->k[j] = xmalloc(N * in->es);
    }
    for (size_t i = 0; i < P; i++) {
        /* t mostly in [0,1], some outside (the cubic extrapolates); knots in [-1,1]. */
        const double t = i % 10 == 0 ? 2.5 * tt_unit(r) - 0.75 : tt_unit(r);
        double k[4];
        for (int j = 0; j < 4; j++) k[j] = tt_sign(r) * tt_unit(r);
        if (f64) {
            memcpy(in->pt + i * 8, &t, 8);
            for (int j = 0; j < 4; j++) memcpy(in->pk[j] + i * 8, &k[j], 8);
        } else {
            const float tf = (float)t;
            memcpy(in->pt + i * 4, &tf, 4);
            for (int j = 0; j < 4; j++) {
                const float kf = (float)k[j];
                memcpy(in->pk[j] + i * 4, &kf, 4);
            }
        }
    }
    for (size_t i = 0; i < N; i += P) {
        const size_t len = (N - i < P ? N - i : P) * in->es;
        memcpy(in->t + i * in->es, in->pt, len);
        for (int j = 0; j < 4; j++) memcpy(in->k[j] + i * in->es, in->pk[j], len);
    }
}

static void free_inputs(inputs *in)
{
    free(in->pt);
    free(in->t);
    for (int j = 0; j < 4; j++) {
        free(in->pk[j]);
        free(in->k[j]);
    }
}

/* The direct and single-channel batched calls of either element type. */
static tmk_status direct(const inputs *in, const tmk_basis *m, const void *t, void *const k[4], void *out, size_t n)
{
    if (in->f64) return tmk_eval_f64(m, t, (tmk_knots_f64){{k[0], k[1], k[2], k[3]}}, out, n);
    return tmk_eval_f32(m, t, (tmk_knots_f32){{k[0], k[1], k[2], k[3]}}, out, n);
}

static tmk_status batched1(const inputs *in, const tmk_basis *m, const void *t, void *const k[4], void *out, size_t n)
{
    if (in->f64) {
        const tmk_knots_f64 ch = {{k[0], k[1], k[2], k[3]}};
        double *const o[1] = {out};
        return tmk_eval_batched_f64(m, t, &ch, o, 1, n);
    }
    const tmk_knots_f32 ch = {{k[0], k[1], k[2], k[3]}};
    float *const o[1] = {out};
    return tmk_eval_batched_f32(m, t, &ch, o, 1, n);
}

#define CANARY 0xA5

/* buf holds PAD bytes, N elements at out, PAD bytes: the output must repeat want (P elements) bit
 * for bit, and the bytes around it keep their canary. */
static void check_large(const char *what, const inputs *in, const unsigned char *buf, size_t at,
                        const unsigned char *want)
{
    const unsigned char *out = buf + at;
    for (size_t i = 0; i < N; i += P) {
        const size_t len = (N - i < P ? N - i : P) * in->es;
        if (memcmp(out + i * in->es, want, len) != 0) {
            size_t e = 0;
            while (memcmp(out + (i + e) * in->es, want + e * in->es, in->es) == 0) e++;
            CHECK(0, "%s: sample %zu is %La, the same sample of the pattern gave %La", what, i + e,
                  get(in, out, i + e), get(in, want, e));
            return;
        }
    }
    int intact = 1;
    for (size_t b = 0; b < at; b++) intact &= buf[b] == CANARY;
    for (size_t b = at + N * in->es; b < at + N * in->es + PAD; b++) intact &= buf[b] == CANARY;
    CHECK(intact, "%s: a byte around the output changed", what);
}

/* One large call into buf + at (buf is 64-byte aligned; at is PAD plus the output's offset from a boundary). */
static void run_large(const char *what, const inputs *in, const kind_case *kc, int batched,
                      unsigned char *buf, size_t at, const unsigned char *want)
{
    memset(buf, CANARY, N * in->es + 2 * PAD + 64);
    void *const k[4] = {in->k[0], in->k[1], in->k[2], in->k[3]};
    const tmk_status s = batched ? batched1(in, &kc->b, in->t, k, buf + at, N)
                                 : direct(in, &kc->b, in->t, k, buf + at, N);
    CHECK(s == TMK_OK, "%s: status %d", what, (int)s);
    if (s == TMK_OK) check_large(what, in, buf, at, want);
}

/* TMK_TEST_SCALE below 1 (valgrind, emulators) runs that share of the kinds, from one the seed picks. */
static void run_type(tmk_isa isa, const inputs *in, const kind_case kc[TMK_KIND_COUNT], int first, int nkinds)
{
    const char *type = in->f64 ? "f64" : "f32";
    unsigned char *want = xmalloc(P * in->es), *buf = NULL;
    if (posix_memalign((void **)&buf, 64, N * in->es + 2 * PAD + 64)) exit(1); /* at <= PAD + 64 */
    void *const pk[4] = {in->pk[0], in->pk[1], in->pk[2], in->pk[3]};
    const tc_prec prec = in->f64 ? TC_F64 : TC_F32;
    for (int ci = 0; ci < nkinds; ci++) {
        const int c = (first + ci) % TMK_KIND_COUNT;
        char what[128];
        const char *kname = tmk_kind_name(kc[c].kind);
        /* The kinds the calls below take: the test is about those kernels. */
        CHECK(tmk_call_kind(&kc[c].b, P, 1) == kc[c].kind && tmk_call_kind(&kc[c].b, N, 1) == kc[c].kind,
              "%s %s: the calls take kind %s and %s", tt_isa_names[isa], kname,
              tmk_kind_name(tmk_call_kind(&kc[c].b, P, 1)), tmk_kind_name(tmk_call_kind(&kc[c].b, N, 1)));
        /* The pattern's output, held to the contract: what every large output must repeat. */
        CHECK(direct(in, &kc[c].b, in->pt, pk, want, P) == TMK_OK, "%s %s: pattern", tt_isa_names[isa], kname);
        for (size_t i = 0; i < P; i++) {
            const long double kk[4] = {get(in, in->pk[0], i), get(in, in->pk[1], i), get(in, in->pk[2], i),
                                       get(in, in->pk[3], i)};
            const tc_expect x = tc_point(prec, TC_DIRECT, &kc[c].b, get(in, in->pt, i), kk, 0.0);
            if (!tc_ok(get(in, want, i), &x)) {
                CHECK(0, "%s %s %s: pattern sample %zu is %La, exact %La, bound %La", tt_isa_names[isa], type,
                      kname, i, get(in, want, i), x.exact, x.bound);
                break;
            }
        }
        const size_t head = PAD + in->es; /* one element past a 64-byte boundary */
        for (int b = 0; b < 2; b++) {
            snprintf(what, sizeof what, "%s %s %s %s n=%zu, out one element off a vector", tt_isa_names[isa],
                     type, kname, b ? "batched 1 ch" : "direct", N);
            run_large(what, in, &kc[c], b, buf, head, want);
            if (ci != 0) continue;
            snprintf(what, sizeof what, "%s %s %s %s n=%zu, out vector-aligned", tt_isa_names[isa], type, kname,
                     b ? "batched 1 ch" : "direct", N);
            run_large(what, in, &kc[c], b, buf, PAD, want);
        }
    }
    free(buf);
    free(want);
}

int main(int argc, char **argv)
{
    const char *want = NULL;
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--isa") == 0) want = argv[i + 1];
    const tmk_isa isa = want ? tt_isa_parse(want) : TMK_ISA_COUNT;
    if (isa == TMK_ISA_COUNT) {
        fprintf(stderr, "usage: stream --isa NAME [--seed N]\n");
        return 2;
    }
    /* A wrong "unavailable" must fail, never turn into a skip. */
    if (!tmk_isa_available(isa)) {
        if (isa == TMK_ISA_SCALAR || (tt_in_list(TMK_TEST_BUILT, isa) && tt_cpu_has(isa))) {
            fprintf(stderr, "stream: %s is not available although built in (%s) and this CPU has it: FAIL\n",
                    want, TMK_TEST_BUILT);
            return 1;
        }
        printf("stream: %s is not built in or cannot run on this machine: SKIP\n", want);
        return 77;
    }
    const uint64_t seed = tt_seed(argc, argv);
    printf("stream: %s, seed %llu (repeat with --seed %llu), n = %zu\n", want, (unsigned long long)seed,
           (unsigned long long)seed, N);
    tt_rng r;
    tt_rng_seed(&r, seed);
    kind_case kc[TMK_KIND_COUNT];
    make_kinds(&r, kc);
    const double share = tt_scale() * TMK_KIND_COUNT;
    const int nkinds = share >= TMK_KIND_COUNT ? TMK_KIND_COUNT : share < 1.5 ? 1 : (int)(share + 0.5);
    const int first = nkinds == TMK_KIND_COUNT ? 0 : (int)(seed % TMK_KIND_COUNT);
    if (nkinds < TMK_KIND_COUNT)
        printf("stream: TMK_TEST_SCALE %g: %d of the %d kinds, from %s\n", tt_scale(), nkinds, TMK_KIND_COUNT,
               tmk_kind_name(kc[first].kind));
    CHECK(tmk_isa_select(isa) == TMK_OK, "tmk_isa_select(%s)", want);
    for (int f64 = 0; f64 < 2; f64++) {
        inputs in;
        make_inputs(&r, f64, &in);
        run_type(isa, &in, kc, first, nkinds);
        free_inputs(&in);
    }
    printf("stream: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
