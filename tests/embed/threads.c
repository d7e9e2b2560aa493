/* threads.c -- many threads make their first tmk call at one moment; then threads evaluate while another flips tmk_isa_select. */
/*
 * Run under -Db_sanitize=thread (scripts/test.d/61-tsan.sh) this must produce no report; run
 * anywhere it checks the results. Each part runs in a forked child, so that every race of part 1
 * really is the process's first use of tmk (the parent never calls tmk).
 *
 * Part 1, first use: NTHREADS threads wait on a barrier, then each makes a different first call
 * (direct, batched, table, f64, reference, tmk_isa_active, tmk_isa_available; in one variant also
 * tmk_isa_select). Afterwards every thread must have seen the same active ISA -- the best one,
 * the one TMK_ISA names, TMK_ISA_COUNT for a junk TMK_ISA, or the selected one -- every status
 * must be the one that ISA implies, the results must meet the accuracy contract (long double),
 * and the threads that evaluated the same input must agree bit for bit.
 *
 * Part 2, selection under load: expected outputs are computed on every available ISA first (and
 * checked against long double); then NEVAL threads evaluate in a loop while a selector thread
 * calls tmk_isa_select back and forth over the available ISAs. Every call's whole output must
 * equal the expected output of one ISA (a call finishes on the ISA it started with), and the
 * evaluators must see the outputs of both fusedness groups when this machine has both. Curves
 * take part: one tmk_curve, made once, is evaluated by every evaluator at once (f32 and f64,
 * value and two derivatives interleaved), and evaluators also make, evaluate and destroy curves
 * of their own meanwhile; each output must equal one ISA's bit for bit.
 */
#define _POSIX_C_SOURCE 200809L /* barriers, setenv, fork */
#include <pthread.h>
#include <stdatomic.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "embedutil.h"

#define NTHREADS 8
#define N1 300 /* part 1: samples a call (past TMK_SPECIALIZE_MIN_N, so kinds are in play too) */
#define N2 517 /* part 2 */
#define NEVAL 4
#define MIN_CALLS 300

/* ---- Part 1 --------------------------------------------------------------------------------- */

enum { V_UNSET, V_NAMED, V_JUNK, V_SELECT, V_COUNT };
static const char *const variant_names[V_COUNT] = {"TMK_ISA unset", "TMK_ISA=scalar",
                                                   "TMK_ISA=bogus", "racing tmk_isa_select"};

typedef struct first_use {
    pthread_barrier_t *go;
    int role;
    tmk_status status;
    tmk_isa first_seen; /* role 6: what its first call, tmk_isa_active, returned */
    tmk_isa seen;       /* tmk_isa_active once every first call is done */
    float out[N1];
    double out64[N1];
} first_use;

static float in_t[N1], in_k0[N1], in_k1[N1], in_k2[N1], in_k3[N1];
static double in_t64[N1], in_k64[4][N1];
static tmk_basis basis1;

static tmk_knots_f32 knots1(void)
{
    tmk_knots_f32 k = {{in_k0, in_k1, in_k2, in_k3}};
    return k;
}

static void *first_use_thread(void *arg)
{
    first_use *u = arg;
    pthread_barrier_wait(u->go);
    switch (u->role) {
    case 0: /* two threads do this one, for the bit-for-bit comparison */
    case 1: u->status = tmk_eval_f32(&basis1, in_t, knots1(), u->out, N1); break;
    case 2: {
        tmk_knots_f32 ch[1] = {knots1()};
        float *o[1] = {u->out};
        u->status = tmk_eval_batched_f32(&basis1, in_t, ch, o, 1, N1);
        break;
    }
    case 3: {
        tmk_lut *lut = NULL;
        u->status = tmk_lut_create(&basis1, 4097, &lut);
        if (u->status == TMK_OK) u->status = tmk_eval_lut_f32(lut, in_t, knots1(), u->out, N1);
        tmk_lut_destroy(lut);
        break;
    }
    case 4: {
        tmk_knots_f64 k = {{in_k64[0], in_k64[1], in_k64[2], in_k64[3]}};
        u->status = tmk_eval_f64(&basis1, in_t64, k, u->out64, N1);
        break;
    }
    case 5: u->status = tmk_eval_reference_f32(&basis1, in_t, knots1(), u->out, N1); break;
    case 6: u->first_seen = tmk_isa_active(); u->status = TMK_OK; break;
    default:
        if (u->role == 100) {
            u->status = tmk_isa_select(TMK_ISA_SCALAR);
        } else {
            int any = 0;
            for (int i = 0; i < TMK_ISA_COUNT; i++) any += tmk_isa_available((tmk_isa)i);
            u->status = any ? TMK_OK : TMK_ERR_UNSUPPORTED;
        }
    }
    /* Everyone's first call is done before anyone asks which ISA won. */
    pthread_barrier_wait(u->go);
    u->seen = tmk_isa_active();
    return NULL;
}

/* One race in a fresh process: returns the exit status for the parent. */
static int first_use_race(int variant, uint64_t seed)
{
    if (variant == V_NAMED) setenv("TMK_ISA", "scalar", 1);
    else if (variant == V_JUNK) setenv("TMK_ISA", "bogus", 1);
    else unsetenv("TMK_ISA");
    float *k[4] = {in_k0, in_k1, in_k2, in_k3};
    eu_fill_f32(seed, in_t, k, N1);
    double *k64[4] = {in_k64[0], in_k64[1], in_k64[2], in_k64[3]};
    eu_fill_f64(seed, in_t64, k64, N1);
    /* Built-in bases by value, so the call may take a specialised kind; all share the contract. */
    static const double cs[] = {0.5, 0.0, 0.25, 1.0};
    basis1 = seed % 3 == 0 ? tmk_basis_bezier() : tmk_basis_cardinal(cs[seed % 4]);

    pthread_barrier_t go;
    pthread_barrier_init(&go, NULL, NTHREADS);
    static first_use u[NTHREADS];
    pthread_t th[NTHREADS];
    for (int i = 0; i < NTHREADS; i++) {
        u[i].go = &go;
        u[i].role = (variant == V_SELECT && i == NTHREADS - 1) ? 100 : i;
        u[i].seen = u[i].first_seen = (tmk_isa)-1;
        if (pthread_create(&th[i], NULL, first_use_thread, &u[i])) TH_FATAL("pthread_create");
    }
    for (int i = 0; i < NTHREADS; i++) pthread_join(th[i], NULL);
    pthread_barrier_destroy(&go);

    const tmk_isa want = variant == V_NAMED || variant == V_SELECT ? TMK_ISA_SCALAR
                         : variant == V_JUNK                      ? TMK_ISA_COUNT
                                                                  : eu_best_isa();
    const float *const kc[4] = {in_k0, in_k1, in_k2, in_k3};
    const double *const kc64[4] = {in_k64[0], in_k64[1], in_k64[2], in_k64[3]};
    for (int i = 0; i < NTHREADS; i++) {
        const int r = u[i].role;
        if (u[i].seen != want)
            TH_FATAL("%s: thread %d (role %d) sees ISA %s, want %s", variant_names[variant], i, r,
                    tmk_isa_name(u[i].seen), tmk_isa_name(want));
        /* A racing select may come before or after resolution; without one, the first answer is
         * already the final one. */
        if (r == 6 && variant != V_SELECT && u[i].first_seen != want)
            TH_FATAL("%s: the first tmk_isa_active returned %s, want %s", variant_names[variant],
                    tmk_isa_name(u[i].first_seen), tmk_isa_name(want));
        const int dispatched = r <= 4;
        const tmk_status st = variant == V_JUNK && dispatched && r != 3 ? TMK_ERR_UNSUPPORTED
                              : TMK_OK;
        /* The table's create succeeds whatever TMK_ISA says; its evaluation does not. */
        const tmk_status st3 = variant == V_JUNK ? TMK_ERR_UNSUPPORTED : TMK_OK;
        const tmk_status expect = r == 3 ? st3 : st;
        if (u[i].status != expect)
            TH_FATAL("%s: thread %d (role %d) got status %d, want %d", variant_names[variant], i,
                    r, (int)u[i].status, (int)expect);
        if (expect != TMK_OK) continue;
        size_t bad = 0;
        const tc_path path = r == 5 ? TC_REFERENCE : r == 2 ? TC_BATCHED : TC_DIRECT;
        if ((r <= 2 || r == 5) && !eu_check_f32(&basis1, path, 0, in_t, kc, u[i].out, N1, &bad))
            TH_FATAL("%s: role %d sample %zu = %a outside the contract", variant_names[variant], r, bad,
                     (double)u[i].out[bad]);
        if (r == 4 && !eu_check_f64(&basis1, TC_DIRECT, 0, in_t64, kc64, u[i].out64, N1, &bad))
            TH_FATAL("%s: f64 sample %zu = %a outside the contract", variant_names[variant], bad, u[i].out64[bad]);
        if (r == 3) {
            /* The table, E from the table itself, judged at the clamped t (contract.h). */
            tmk_lut *lut = NULL;
            if (tmk_lut_create(&basis1, 4097, &lut) != TMK_OK) TH_FATAL("tmk_lut_create");
            const double E = tmk_lut_weight_error(lut);
            tmk_lut_destroy(lut);
            if (!eu_check_f32(&basis1, TC_TABLE, E, in_t, kc, u[i].out, N1, &bad))
                TH_FATAL("%s: table sample %zu = %a outside the contract", variant_names[variant], bad,
                         (double)u[i].out[bad]);
        }
    }
    /* Same input, same ISA (no select racing): the two direct threads agree bit for bit. */
    if (variant != V_SELECT && variant != V_JUNK && memcmp(u[0].out, u[1].out, sizeof u[0].out))
        TH_FATAL("%s: two threads' direct results differ", variant_names[variant]);
    return 0;
}

/* ---- Part 2 --------------------------------------------------------------------------------- */

static const int fused_group[TMK_ISA_COUNT] = {0, 0, 1, 1, 1};

static float t2[N2], k2[4][N2];
static double t2d[N2], k2d[4][N2];
static tmk_basis basis2;
static tmk_lut *lut2;
static tmk_isa avail[TMK_ISA_COUNT];
static int navail;
/* expected[what][isa]: what 0 direct, 1 batched (channel 1 of 2), 2 table, 3 f64 direct */
static float expect_f[3][TMK_ISA_COUNT][N2];
static double expect_d[TMK_ISA_COUNT][N2];
static atomic_int evaluators_running;
static atomic_long selects_done;

/* Curves: a closed centripetal Catmull-Rom path through 40 points in 3-D, NC parameters. */
#define NC 257
static tmk_curve *curve2;
static float cu_f[NC], cpts_f[40 * 3];
static double cu_d[NC], cpts_d[40 * 3];
static float expect_cf[TMK_ISA_COUNT][NC * 9];
static double expect_cd[2][TMK_ISA_COUNT][NC * 9]; /* [0] the shared curve, [1] a curve of one's own */
static const tmk_curve_spec cspec = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 0.5, NULL, 0, 3, 0};

/* what 4: the shared curve in f32, 5: in f64, 6: a new curve from the double points (made,
 * evaluated and destroyed here). Orders interleaved: out[o] = out + 3o, out_stride 9. */
static tmk_status eval_curve(int what, float *of, double *od)
{
    if (what == 4) {
        float *o[3] = {of, of + 3, of + 6};
        return tmk_curve_eval_f32(curve2, cu_f, NC, 2, o, 9);
    }
    double *o[3] = {od, od + 3, od + 6};
    if (what == 5) return tmk_curve_eval_f64(curve2, cu_d, NC, 2, o, 9);
    tmk_curve *mine = NULL;
    tmk_status s = tmk_curve_create_f64(&cspec, cpts_d, 40, 3, &mine);
    if (s == TMK_OK) s = tmk_curve_eval_f64(mine, cu_d, NC, 2, o, 9);
    tmk_curve_destroy(mine);
    return s;
}

typedef struct evaluator {
    int id;
    long calls;
    int seen_group[2];
} evaluator;

/* One evaluation (what 0 direct, 2 table, 3 f64 direct) into out or outd. */
static tmk_status eval2(int what, float *out, double *outd)
{
    tmk_knots_f32 k = {{k2[0], k2[1], k2[2], k2[3]}};
    tmk_knots_f64 kd = {{k2d[0], k2d[1], k2d[2], k2d[3]}};
    if (what == 0) return tmk_eval_f32(&basis2, t2, k, out, N2);
    if (what == 2) return tmk_eval_lut_f32(lut2, t2, k, out, N2);
    return tmk_eval_f64(&basis2, t2d, kd, outd, N2);
}

/* The batched call with its own spare channel-0 output (per thread, so outputs never overlap). */
static tmk_status eval2_batched(float *spare, float *out)
{
    tmk_knots_f32 k = {{k2[0], k2[1], k2[2], k2[3]}};
    tmk_knots_f32 ch[2] = {{{k2[3], k2[2], k2[1], k2[0]}}, k};
    float *o[2] = {spare, out};
    return tmk_eval_batched_f32(&basis2, t2, ch, o, 2, N2);
}

static void *evaluator_thread(void *arg)
{
    evaluator *e = arg;
    static _Thread_local float out[N2], spare[N2];
    static _Thread_local double outd[N2];
    static _Thread_local float cof[NC * 9];
    static _Thread_local double cod[NC * 9];
    const time_t deadline = time(NULL) + 60;
    for (long i = 0;; i++) {
        const int what = (int)((i + e->id) % 7);
        tmk_status s = what == 1 ? eval2_batched(spare, out) : what >= 4 ? eval_curve(what, cof, cod) : eval2(what, out, outd);
        if (s != TMK_OK) TH_FATAL("evaluator %d: status %d", e->id, (int)s);
        int match = -1;
        for (int a = 0; a < navail && match < 0; a++) {
            const int isa = avail[a];
            if (what >= 4 ? (what == 4 ? !memcmp(cof, expect_cf[isa], sizeof cof) : !memcmp(cod, expect_cd[what - 5][isa], sizeof cod))
                : what == 3 ? !memcmp(outd, expect_d[isa], sizeof outd)
                            : !memcmp(out, expect_f[what][isa], sizeof out))
                match = isa;
        }
        if (match < 0)
            TH_FATAL("evaluator %d call %ld (kind %d): output equals no ISA's, a call mixed ISAs or "
                    "raced", e->id, i, what);
        e->seen_group[fused_group[match]] = 1;
        e->calls++;
        const int both = e->seen_group[0] && e->seen_group[1];
        int groups_here = 0;
        for (int a = 0; a < navail; a++) groups_here |= 1 << fused_group[avail[a]];
        if (e->calls >= MIN_CALLS && (both || groups_here != 3)) break;
        if (time(NULL) > deadline)
            TH_FATAL("evaluator %d: after %ld calls and %ld selects it has not seen both fusedness "
                    "groups", e->id, e->calls, atomic_load(&selects_done));
    }
    atomic_fetch_sub(&evaluators_running, 1);
    return NULL;
}

static void *selector_thread(void *arg)
{
    (void)arg;
    for (long i = 0; atomic_load(&evaluators_running) > 0; i++) {
        const tmk_isa want = avail[i % navail];
        if (tmk_isa_select(want) != TMK_OK) TH_FATAL("tmk_isa_select(%s)", tmk_isa_name(want));
        const tmk_isa now = tmk_isa_active();
        if (!tmk_isa_available(now)) TH_FATAL("active ISA %d is not available", (int)now);
        if (tmk_isa_select((tmk_isa)TMK_ISA_COUNT) != TMK_ERR_UNSUPPORTED)
            TH_FATAL("tmk_isa_select(TMK_ISA_COUNT) accepted");
        atomic_fetch_add(&selects_done, 1);
    }
    return NULL;
}

static int select_race(void)
{
    unsetenv("TMK_ISA");
    float *k[4] = {k2[0], k2[1], k2[2], k2[3]};
    eu_fill_f32(7, t2, k, N2);
    double *kd[4] = {k2d[0], k2d[1], k2d[2], k2d[3]};
    eu_fill_f64(7, t2d, kd, N2);
    /* A general basis (no kind), with entries that are not exact in float. */
    uint64_t s = 99;
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++) basis2.m[r][j] = eu_uniform(&s, -3.0, 3.0);
    if (tmk_lut_create(&basis2, 1000, &lut2) != TMK_OK) TH_FATAL("tmk_lut_create");
    for (int i = 0; i < 40; i++) /* a wobbly circle, unevenly spaced */
        for (int d = 0; d < 3; d++) {
            const double a = 6.2831853 * (i + 0.3 * sin(i)) / 40.0;
            cpts_f[i * 3 + d] = (float)(cpts_d[i * 3 + d] = d == 0 ? cos(a) : d == 1 ? sin(a) : 0.1 * sin(3.0 * a));
        }
    for (int i = 0; i < NC; i++) cu_f[i] = (float)(cu_d[i] = eu_uniform(&s, -1.0, 41.0));
    if (tmk_curve_create_f32(&cspec, cpts_f, 40, 3, &curve2) != TMK_OK) TH_FATAL("tmk_curve_create_f32");
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (tmk_isa_available((tmk_isa)i)) avail[navail++] = (tmk_isa)i;
    const float *const kc[4] = {k2[0], k2[1], k2[2], k2[3]};
    const double *const kdc[4] = {k2d[0], k2d[1], k2d[2], k2d[3]};
    static float spare[N2];
    for (int a = 0; a < navail; a++) {
        const tmk_isa isa = avail[a];
        if (tmk_isa_select(isa) != TMK_OK) TH_FATAL("select %s", tmk_isa_name(isa));
        if (eval2(0, expect_f[0][isa], NULL) != TMK_OK ||
            eval2_batched(spare, expect_f[1][isa]) != TMK_OK ||
            eval2(2, expect_f[2][isa], NULL) != TMK_OK || eval2(3, NULL, expect_d[isa]) != TMK_OK ||
            eval_curve(4, expect_cf[isa], NULL) != TMK_OK || eval_curve(5, NULL, expect_cd[0][isa]) != TMK_OK ||
            eval_curve(6, NULL, expect_cd[1][isa]) != TMK_OK)
            TH_FATAL("expected outputs on %s", tmk_isa_name(isa));
        size_t bad = 0;
        if (!eu_check_f32(&basis2, TC_DIRECT, 0, t2, kc, expect_f[0][isa], N2, &bad) ||
            !eu_check_f32(&basis2, TC_BATCHED, 0, t2, kc, expect_f[1][isa], N2, &bad) ||
            !eu_check_f32(&basis2, TC_TABLE, tmk_lut_weight_error(lut2), t2, kc, expect_f[2][isa], N2, &bad) ||
            !eu_check_f64(&basis2, TC_DIRECT, 0, t2d, kdc, expect_d[isa], N2, &bad))
            TH_FATAL("%s: sample %zu outside the contract", tmk_isa_name(isa), bad);
    }
    atomic_store(&evaluators_running, NEVAL);
    pthread_t sel, ev[NEVAL];
    static evaluator e[NEVAL];
    for (int i = 0; i < NEVAL; i++) {
        e[i].id = i;
        if (pthread_create(&ev[i], NULL, evaluator_thread, &e[i])) TH_FATAL("pthread_create");
    }
    if (pthread_create(&sel, NULL, selector_thread, NULL)) TH_FATAL("pthread_create");
    for (int i = 0; i < NEVAL; i++) pthread_join(ev[i], NULL);
    pthread_join(sel, NULL);
    long calls = 0;
    for (int i = 0; i < NEVAL; i++) calls += e[i].calls;
    printf("select race: %d evaluators, %ld calls, %ld selects over %d ISAs\n", NEVAL, calls,
           atomic_load(&selects_done), navail);
    tmk_lut_destroy(lut2);
    tmk_curve_destroy(curve2);
    return 0;
}

/* ---- Driver --------------------------------------------------------------------------------- */

/* Runs fn(arg) in a forked child; returns 1 when it exited 0. */
static int in_child(int (*fn)(int, uint64_t), int variant, uint64_t seed)
{
    fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) TH_FATAL("fork");
    if (pid == 0) {
        const int rc = fn(variant, seed);
        fflush(stdout);
        _exit(rc);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) TH_FATAL("waitpid");
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

static int select_race_adapter(int variant, uint64_t seed)
{
    (void)variant;
    (void)seed;
    return select_race();
}

int main(int argc, char **argv)
{
    th_start("embed_threads");
    int rounds = 6;
    if (argc == 3 && !strcmp(argv[1], "--rounds")) rounds = atoi(argv[2]);
    int failed = 0, races = 0;
    for (int r = 0; r < rounds; r++)
        for (int v = 0; v < V_COUNT; v++) {
            races++;
            if (!in_child(first_use_race, v, (uint64_t)(r * V_COUNT + v + 1))) {
                fprintf(stderr, "first-use race failed: %s, round %d\n", variant_names[v], r);
                failed++;
            }
        }
    printf("first-use races: %d processes x %d threads, %d failed\n", races, NTHREADS, failed);
    if (!in_child(select_race_adapter, 0, 0)) {
        fprintf(stderr, "select race failed\n");
        failed++;
    }
    return failed ? 1 : 0;
}
