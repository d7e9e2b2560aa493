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
#include "harness.h"
#include "testing.h"

enum { P = 1000, PAD = 256 };                     /* pattern length; bytes around each output */
static const size_t N = TMK_STREAM_MIN_N + 37;    /* not a whole number of vectors: a tail too */

/* The kind each basis must take, and how it is built. */
typedef struct kind_case { tmk_kind kind; tmk_basis b; } kind_case;

static void make_kinds(th_rng *r, kind_case kc[TMK_KIND_COUNT])
{
    tmk_basis g;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) g.m[i][j] = (double)th_mag(r, -2, 1);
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

static void make_inputs(th_rng *r, int f64, inputs *in)
{
    in->f64 = f64;
    in->es = f64 ? sizeof(double) : sizeof(float);
    in->pt = th_calloc(P, in->es);
    in->t = th_calloc(N, in->es);
    for (int j = 0; j < 4; j++) {
        in->pk[j] = th_calloc(P, in->es);
        in->k[j] = th_calloc(N, in->es);
    }
    for (size_t i = 0; i < P; i++) {
        /* t mostly in [0,1], some outside (the cubic extrapolates); knots in [-1,1]. */
        const double t = i % 10 == 0 ? 2.5 * th_unit(r) - 0.75 : th_unit(r);
        double k[4];
        for (int j = 0; j < 4; j++) k[j] = th_sign(r) * th_unit(r);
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

/* The output's size in bytes, and what the buffer around it holds: PAD bytes of canaries on
 * either side, and up to 64 more for the offset from a vector boundary. */
static size_t buf_bytes(const inputs *in) { return N * in->es + 2 * PAD + 64; }

/* buf + at holds N elements between canaries: the output must repeat want (P elements) bit for
 * bit, and every byte around it keep its canary. */
static void check_large(const inputs *in, const unsigned char *buf, size_t at, const unsigned char *want)
{
    const unsigned char *out = buf + at;
    for (size_t i = 0; i < N; i += P) {
        const size_t n = N - i < P ? N - i : P;
        if (!th_same_at(__FILE__, __LINE__, out + i * in->es, want, n, in->es, 0,
                        "samples %zu.. against the pattern's own output", i))
            break;
    }
    TH_CANARY(buf, buf_bytes(in), at, at + N * in->es, in->es, "around the output");
}

/* One large call into buf + at (buf is page-aligned; at is PAD plus the output's offset from a boundary). */
static void run_large(const inputs *in, const kind_case *kc, int batched, unsigned char *buf, size_t at,
                      const unsigned char *want)
{
    th_canary_fill(buf, buf_bytes(in));
    void *const k[4] = {in->k[0], in->k[1], in->k[2], in->k[3]};
    const tmk_status s = batched ? batched1(in, &kc->b, in->t, k, buf + at, N)
                                 : direct(in, &kc->b, in->t, k, buf + at, N);
    if (TH_OK(s)) check_large(in, buf, at, want);
}

/* TMK_TEST_SCALE below 1 (valgrind, emulators) runs that share of the kinds, from one the seed picks. */
static void run_type(const inputs *in, const kind_case kc[TMK_KIND_COUNT], int first, int nkinds, th_stat *st)
{
    const char *type = in->f64 ? "f64" : "f32";
    unsigned char *want = th_calloc(P, in->es);
    th_guard g; /* page-aligned, so offsets from a vector boundary are the ones given */
    th_guard_init(&g, buf_bytes(in));
    unsigned char *buf = (unsigned char *)g.begin;
    void *const pk[4] = {in->pk[0], in->pk[1], in->pk[2], in->pk[3]};
    const tc_prec prec = in->f64 ? TC_F64 : TC_F32;
    for (int ci = 0; ci < nkinds; ci++) {
        const int c = (first + ci) % TMK_KIND_COUNT;
        const char *kname = tmk_kind_name(kc[c].kind);
        th_set_case("%s %s", type, kname);
        /* The kinds the calls below take: the test is about those kernels. */
        TH_CHECK(tmk_call_kind(&kc[c].b, P, 1) == kc[c].kind && tmk_call_kind(&kc[c].b, N, 1) == kc[c].kind,
                 "the calls take kind %s and %s", tmk_kind_name(tmk_call_kind(&kc[c].b, P, 1)),
                 tmk_kind_name(tmk_call_kind(&kc[c].b, N, 1)));
        /* The pattern's output, held to the contract: what every large output must repeat. */
        TH_OK(direct(in, &kc[c].b, in->pt, pk, want, P));
        for (size_t i = 0; i < P; i++) {
            const long double kk[4] = {get(in, in->pk[0], i), get(in, in->pk[1], i), get(in, in->pk[2], i),
                                       get(in, in->pk[3], i)};
            const tc_expect x = tc_point(prec, TC_DIRECT, &kc[c].b, get(in, in->pt, i), kk, 0.0);
            if (!TH_VALUE(st, prec, get(in, want, i), &x, "pattern sample %zu", i)) break;
        }
        const size_t head = PAD + in->es; /* one element past a 64-byte boundary */
        for (int b = 0; b < 2; b++) {
            th_set_case("%s %s %s n=%zu, out one element off a vector", type, kname, b ? "batched 1 ch" : "direct", N);
            run_large(in, &kc[c], b, buf, head, want);
            if (ci != 0) continue;
            th_set_case("%s %s %s n=%zu, out vector-aligned", type, kname, b ? "batched 1 ch" : "direct", N);
            run_large(in, &kc[c], b, buf, PAD, want);
        }
    }
    th_guard_free(&g);
    free(want);
}

int main(int argc, char **argv)
{
    th_start("stream");
    const char *want;
    if (th_args(argc, argv, &want)) return 2;
    if (!want) {
        fprintf(stderr, "usage: stream --isa NAME [--seed N]\n");
        return 2;
    }
    const uint64_t seed = th_seed(argc, argv);
    /* A wrong "unavailable" must fail, never turn into a skip. */
    th_check_available();
    th_isas plan;
    const int rc = th_isa_plan(want, 0, &plan);
    if (rc) return rc;
    printf("stream: %s, n = %zu\n", want, N);
    th_rng r;
    th_rng_seed(&r, seed);
    kind_case kc[TMK_KIND_COUNT];
    make_kinds(&r, kc);
    const double share = th_scale() * TMK_KIND_COUNT;
    const int nkinds = share >= TMK_KIND_COUNT ? TMK_KIND_COUNT : share < 1.5 ? 1 : (int)(share + 0.5);
    const int first = nkinds == TMK_KIND_COUNT ? 0 : (int)(seed % TMK_KIND_COUNT);
    if (nkinds < TMK_KIND_COUNT)
        printf("stream: TMK_TEST_SCALE %g: %d of the %d kinds, from %s\n", th_scale(), nkinds, TMK_KIND_COUNT,
               tmk_kind_name(kc[first].kind));
    th_select(plan.isa[0]);
    th_stat st[2] = {{0}};
    for (int f64 = 0; f64 < 2; f64++) {
        inputs in;
        make_inputs(&r, f64, &in);
        run_type(&in, kc, first, nkinds, &st[f64]);
        free_inputs(&in);
    }
    printf("stream: pattern values held to the bound f32/f64: %llu/%llu (unresolved here %llu/%llu), worst |err|/bound %.3f/%.3f\n",
           st[0].held, st[1].held, st[0].unresolved, st[1].unresolved, st[0].worst, st[1].worst);
    return th_finish();
}
