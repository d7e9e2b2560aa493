/* isa_env.c -- TMK_ISA handling: one process per value, told on the command line what must happen. */
/*
 * Usage: isa_env --env VALUE|--unset --expect named:ISA|unsupported|best --built LIST
 *                [--first active|eval|select]
 * --env VALUE: TMK_ISA must be exactly VALUE in this process (meson sets it), --unset: the
 * program removes TMK_ISA before tmk's first use. The expectation is computed here, without tmk:
 * named:ISA becomes active when it is in LIST (the ISAs meson built) and this CPU has it (checked
 * with the compiler's own cpuid model), else it is unsupported; best is the best built ISA this
 * CPU has. --first says which call is tmk's first use (the answer must not depend on it; select
 * means tmk_isa_select(scalar) comes first and wins over TMK_ISA).
 */
#define _POSIX_C_SOURCE 200809L /* unsetenv */
#include "harness.h"

enum { N = 37 };
static float t[N], k[4][N], out[N], out2[N];
static tmk_basis basis;
static tmk_lut *lut;

/* The evaluations that succeed must be right: every sample of o within contract.h's bound on path. */
static int accurate(const float *o, tc_path path, const char *when)
{
    const double E = path == TC_TABLE ? tmk_lut_weight_error(lut) : 0;
    int ok = 1;
    for (int i = 0; i < N; i++) {
        const long double kk[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};
        const long double ti = path == TC_TABLE ? tc_table_t(t[i]) : (long double)t[i];
        const tc_expect x = tc_point(TC_F32, path, &basis, ti, kk, E);
        ok &= TH_VALUE(NULL, TC_F32, o[i], &x, "%s: path %d, sample %d", when, (int)path, i);
    }
    return ok;
}

/* A refused call wrote nothing: every byte of o still holds its canary. */
static int untouched(const float *o, const char *what, const char *when)
{
    return TH_CANARY(o, N * sizeof(float), 0, 0, sizeof(float), "%s: refused %s", when, what);
}

/* The three dispatched calls either all work (and are accurate) or all refuse with
 * TMK_ERR_UNSUPPORTED, writing nothing. */
static void dispatched(int want_ok, const char *when)
{
    tmk_knots_f32 kk = {{k[0], k[1], k[2], k[3]}};
    const tmk_status want = want_ok ? TMK_OK : TMK_ERR_UNSUPPORTED;
    th_canary_fill(out, sizeof out);
    tmk_status s = tmk_eval_f32(&basis, t, kk, out, N);
    TH_CHECK(s == want, "%s: tmk_eval_f32 = %d, want %d", when, (int)s, (int)want);
    TH_CHECK(want_ok ? accurate(out, TC_DIRECT, when) : untouched(out, "tmk_eval_f32", when), "%s: tmk_eval_f32 output",
             when);
    float *outs[2] = {out, out2};
    tmk_knots_f32 ch[2] = {kk, kk};
    th_canary_fill(out, sizeof out);
    th_canary_fill(out2, sizeof out2);
    s = tmk_eval_batched_f32(&basis, t, ch, outs, 2, N);
    TH_CHECK(s == want, "%s: tmk_eval_batched_f32 = %d, want %d", when, (int)s, (int)want);
    TH_CHECK(want_ok ? accurate(out, TC_BATCHED, when) && accurate(out2, TC_BATCHED, when)
                     : untouched(out, "tmk_eval_batched_f32", when) && untouched(out2, "tmk_eval_batched_f32", when),
             "%s: tmk_eval_batched_f32 output", when);
    th_canary_fill(out, sizeof out);
    s = tmk_eval_lut_f32(lut, t, kk, out, N);
    TH_CHECK(s == want, "%s: tmk_eval_lut_f32 = %d, want %d", when, (int)s, (int)want);
    TH_CHECK(want_ok ? accurate(out, TC_TABLE, when) : untouched(out, "tmk_eval_lut_f32", when),
             "%s: tmk_eval_lut_f32 output", when);
    /* The reference is not dispatched: it always works. */
    s = tmk_eval_reference_f32(&basis, t, kk, out, N);
    TH_CHECK(s == TMK_OK && accurate(out, TC_REFERENCE, when), "%s: tmk_eval_reference_f32 = %d", when, (int)s);
    if (!want_ok) {
        /* Argument errors come first (steps 1-4 before 5). */
        TH_CHECK(tmk_eval_f32(&basis, t, kk, out, 0) == TMK_OK, "%s: n = 0", when);
        TH_CHECK(tmk_eval_f32(NULL, t, kk, out, N) == TMK_ERR_NULL, "%s: NULL basis", when);
        TH_CHECK(tmk_eval_lut_f32(lut, t, kk, (float *)t + 1, N) == TMK_ERR_OVERLAP, "%s: overlap", when);
        TH_CHECK(tmk_eval_batched_f32(&basis, t, ch, outs, 2, (size_t)PTRDIFF_MAX) == TMK_ERR_SIZE, "%s: size", when);
    }
}

int main(int argc, char **argv)
{
    th_start("isa_env");
    const char *env = NULL, *expect = NULL, *built = NULL, *first = "active";
    int unset = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--env") == 0 && i + 1 < argc) env = argv[++i];
        else if (strcmp(argv[i], "--unset") == 0) unset = 1;
        else if (strcmp(argv[i], "--expect") == 0 && i + 1 < argc) expect = argv[++i];
        else if (strcmp(argv[i], "--built") == 0 && i + 1 < argc) built = argv[++i];
        else if (strcmp(argv[i], "--first") == 0 && i + 1 < argc) first = argv[++i];
        else expect = NULL, i = argc;
    }
    if (!expect || !built || (!env && !unset) || (strcmp(first, "active") && strcmp(first, "eval") && strcmp(first, "select"))) {
        fprintf(stderr, "usage: isa_env --env VALUE|--unset --expect named:ISA|unsupported|best "
                        "--built LIST [--first active|eval|select]\n");
        return 2;
    }
    if (unset) {
        unsetenv("TMK_ISA");
    } else {
        const char *e = getenv("TMK_ISA");
        if (!e || strcmp(e, env) != 0) {
            fprintf(stderr, "isa_env: TMK_ISA is '%s', the test says '%s'\n", e ? e : "(unset)", env);
            return 1;
        }
    }

    /* What must happen, without asking tmk. */
    tmk_isa want;
    if (strncmp(expect, "named:", 6) == 0) {
        const tmk_isa named = th_isa_parse(expect + 6);
        if (named == TMK_ISA_COUNT) {
            fprintf(stderr, "isa_env: unknown ISA in --expect %s\n", expect);
            return 2;
        }
        want = th_in_list(built, named) && th_cpu_has(named) ? named : TMK_ISA_COUNT;
    } else if (strcmp(expect, "unsupported") == 0) {
        want = TMK_ISA_COUNT;
    } else if (strcmp(expect, "best") == 0) {
        static const tmk_isa order[] = {TMK_ISA_AVX512, TMK_ISA_AVX2, TMK_ISA_SSE2, TMK_ISA_NEON, TMK_ISA_SCALAR};
        want = TMK_ISA_SCALAR;
        for (int i = 4; i >= 0; i--)
            if (th_in_list(built, order[i]) && th_cpu_has(order[i])) want = order[i];
    } else {
        fprintf(stderr, "isa_env: bad --expect %s\n", expect);
        return 2;
    }

    basis = tmk_basis_cardinal(0.3);
    for (int i = 0; i < N; i++) {
        t[i] = (float)i / (N - 1) * 1.25f - 0.125f;
        for (int j = 0; j < 4; j++) k[j][i] = (float)((i * 7 + j * 3) % 11) - 4.5f;
    }
    /* Table creation is not dispatched; it must not count as first use either way. */
    if (tmk_lut_create(&basis, 256, &lut) != TMK_OK) {
        fprintf(stderr, "isa_env: tmk_lut_create failed\n");
        return 1;
    }

    char when[96];
    snprintf(when, sizeof when, "TMK_ISA=%s%s%s, first use %s", unset ? "(unset)" : "'", unset ? "" : env,
             unset ? "" : "'", first);
    if (strcmp(first, "select") == 0) {
        /* A successful tmk_isa_select before any other use wins over TMK_ISA. */
        TH_CHECK(tmk_isa_select(TMK_ISA_SCALAR) == TMK_OK, "%s: select scalar", when);
        TH_CHECK(tmk_isa_active() == TMK_ISA_SCALAR, "%s: active %d after selecting scalar", when, (int)tmk_isa_active());
        dispatched(1, when);
    } else {
        if (strcmp(first, "eval") == 0) dispatched(want != TMK_ISA_COUNT, when);
        const tmk_isa got = tmk_isa_active();
        TH_CHECK(got == want, "%s: tmk_isa_active() = %d (%s), want %d (%s)", when, (int)got, tmk_isa_name(got),
              (int)want, tmk_isa_name(want));
        TH_CHECK(tmk_isa_active() == got, "%s: tmk_isa_active() changed between calls", when);
        dispatched(want != TMK_ISA_COUNT, when);
        if (want == TMK_ISA_COUNT) {
            /* Refusals stay until a select succeeds; failed selects change nothing. */
            TH_CHECK(tmk_isa_select(TMK_ISA_COUNT) == TMK_ERR_UNSUPPORTED, "%s: select(COUNT)", when);
            for (int i = 0; i < TMK_ISA_COUNT; i++)
                if (!(th_in_list(built, (tmk_isa)i) && th_cpu_has((tmk_isa)i)))
                    TH_CHECK(tmk_isa_select((tmk_isa)i) == TMK_ERR_UNSUPPORTED, "%s: select(%s)", when, th_isa_names[i]);
            TH_CHECK(tmk_isa_active() == TMK_ISA_COUNT, "%s: failed selects made %d active", when, (int)tmk_isa_active());
            dispatched(0, "after failed selects");
            TH_CHECK(tmk_isa_select(TMK_ISA_SCALAR) == TMK_OK, "%s: select scalar", when);
            TH_CHECK(tmk_isa_active() == TMK_ISA_SCALAR, "%s: active after select", when);
            dispatched(1, "after selecting scalar");
        }
    }
    /* Availability agrees with this program's own detection. */
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        const int mine = th_in_list(built, (tmk_isa)i) && th_cpu_has((tmk_isa)i);
        TH_CHECK(tmk_isa_available((tmk_isa)i) == mine, "tmk_isa_available(%s) = %d, built+cpuid say %d",
              th_isa_names[i], tmk_isa_available((tmk_isa)i), mine);
    }
    tmk_lut_destroy(lut);
    printf("isa_env: %s: expected %s\n", when, tmk_isa_name(want));
    return th_finish();
}
