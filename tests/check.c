/* check.c -- checkasm-style test: every strategy on every available ISA, in float and in double, against the contract (contract.h). */
/*
 * Usage: check [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE, TMK_TEST_GUARD)
 * Without --isa every available ISA runs. Exit 0 pass, 1 fail, 77 when the named ISA cannot run
 * here (never for scalar, and never when this CPU has the ISA but tmk says it is unavailable).
 *
 * Each case is one basis with thousands of samples from several input generators, evaluated by the
 * reference, direct, batched (1,2,3,4,5,8 channels) and table (several entry counts) paths, in
 * float and in double (check_prec.c, built once per type). Every value is judged by contract.h
 * (the exact value for the given inputs and double basis in long double, and tmk.h's bound on
 * that path). Everything runs twice, with tmk_specialize(0) (general kernels) and
 * tmk_specialize(1) (the basis's own kind). As tmk.h documents, batched must equal direct bit for
 * bit when both take the same kind (every case is past TMK_SPECIALIZE_MIN_N; the lengths test
 * picks the expected kind per call size), the quadratic and linear kinds must equal the general
 * kernel, and ISAs of one fusedness must agree bit for bit. Sub-arrays at every length 0..67 and
 * 128..195, offset and guard-page placement must reproduce the full-array results, writing nothing
 * outside the output (canaries) and reading nothing outside the inputs (guard pages;
 * TMK_TEST_GUARD=0 turns them off for emulators); past TMK_STREAM_MIN_N the streaming stores must
 * too. The generators reach the contract's underflow term: cardinal(0.3), t = 0x1p-149,
 * k = (0x1.234567p30, 0, 0, 0) misses a plain 2^-140 4e5-fold on every ISA and in the reference.
 * f64 values are compared only where tc_ld_resolves says long double can (not under valgrind).
 */
#include "check.h"

const size_t chsets[NCHSETS] = {1, 2, 3, 4, 5, 8};
const size_t lut_sizes[NENT] = {2, 3, 16, 1000, 4096, (size_t)1 << 20};
check_stats check_stats_of[2];

/* ---- bases ---------------------------------------------------------------------------------- */

#define MAXB 40
static basis_case bases[MAXB];
static int nbases;

static void add_basis(const char *name, tmk_basis b)
{
    basis_case *c = &bases[nbases++];
    snprintf(c->name, sizeof c->name, "%s", name);
    c->b = b;
}

/* A random double: 1/4 zero, else +-(1+u)*2^e with 53 random bits, so few are floats. */
static double rand_entry(th_rng *r, int lo, int hi)
{
    if (th_below(r, 4) == 0) return 0.0;
    return th_mag64(r, lo, hi);
}

static void make_bases(th_rng *r)
{
    static const double cards[] = {0.0, 0.25, -0.5, 1.75};
    char name[40];
    add_basis("bezier", tmk_basis_bezier());
    add_basis("catmull_rom", tmk_basis_catmull_rom());
    for (size_t i = 0; i < sizeof cards / sizeof cards[0]; i++) {
        snprintf(name, sizeof name, "cardinal(%g)", cards[i]);
        add_basis(name, tmk_basis_cardinal(cards[i]));
    }
    add_basis("bspline", tmk_basis_bspline());
    add_basis("hermite", tmk_basis_hermite());
    const int nnamed = nbases;
    for (int i = 0; i < nnamed; i++) {
        tmk_basis d = tmk_basis_derivative(&bases[i].b);
        snprintf(name, sizeof name, "d/%s", bases[i].name);
        add_basis(name, d);
    }
    tmk_basis b2 = tmk_basis_bspline();
    b2 = tmk_basis_derivative(&b2);
    b2 = tmk_basis_derivative(&b2);
    add_basis("d2/bspline", b2);
    tmk_basis h3 = tmk_basis_hermite();
    for (int i = 0; i < 3; i++) h3 = tmk_basis_derivative(&h3);
    add_basis("d3/hermite", h3); /* constant weights: the table's interpolation error is 0 */
    for (int k = 0; k < 5; k++) {
        tmk_basis m;
        const int wide = k == 4; /* entries over 2^-20 .. 2^20 */
        for (int rr = 0; rr < 4; rr++)
            for (int j = 0; j < 4; j++) m.m[rr][j] = rand_entry(r, wide ? -20 : -3, wide ? 20 : 3);
        if (k == 3)
            for (int rr = 0; rr < 4; rr++) m.m[rr][2] = 0.0; /* one all-zero column */
        m.m[3][k % 4] = m.m[3][k % 4] == 0.0 ? 0.5 : m.m[3][k % 4];
        snprintf(name, sizeof name, "random%d%s", k, wide ? "(wide)" : "");
        add_basis(name, m);
    }
    tmk_basis dr = tmk_basis_derivative(&bases[nbases - 5].b);
    add_basis("d/random0", dr);
    for (int i = 0; i < nbases; i++) {
        bases[i].lut_4096 = i % 2 == 0;
        bases[i].lut_big = strcmp(bases[i].name, "catmull_rom") == 0 || strcmp(bases[i].name, "random0") == 0;
    }
}

/* ---- the table's interpolation error bound ------------------------------------------------------- */

static double worst_honest[NENT], worst_tight[NENT];

/* Raises *meas to the largest interpolation error of the four weights at t, *slack to that of its
 * long double (contract.h's tc_lut_interp_error). */
static void measure(const tmk_basis *m, size_t e, long double t, long double *meas, long double *slack)
{
    for (int j = 0; j < 4; j++) {
        long double sl;
        const long double err = tc_lut_interp_error(m, e, j, t, &sl);
        *meas = err > *meas ? err : *meas;
        *slack = sl > *slack ? sl : *slack;
    }
}

/* tmk_lut_weight_error against the interpolation error measured in long double (E must bound it)
 * and against contract.h's limit on E (tmk.h: at most 1.5 h^2/8 max|w''|). */
static void test_lut_bound(const basis_case *bc, tmk_lut *const luts[NENT], th_rng *r, double scale)
{
    th_set_case("%s, the table's weight error", bc->name);
    const tmk_basis *m = &bc->b;
    const int nrand = (int)(256 * scale) + 8;
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        const size_t ent = lut_sizes[e];
        TH_CHECK(tmk_lut_entries(luts[e]) == ent, "tmk_lut_entries = %zu, want %zu", tmk_lut_entries(luts[e]), ent);
        const long double E = tmk_lut_weight_error(luts[e]), h = 1.0L / (long double)(ent - 1);
        const long double most = tc_lut_weight_error_max(m, ent), classic = most / 1.5L;
        if (!TH_CHECK(E >= 0.0L && isfinite((double)E), "tmk_lut_weight_error(%zu entries) = %Lg", ent, E)) continue;
        /* Largest interpolation error: midpoints of the end intervals (where |w''| peaks), random
         * points and random midpoints. */
        long double meas = 0.0L, slack = 0.0L;
        for (size_t q = 0; q < 3 && q < ent - 1; q++) {
            measure(m, ent, ((long double)q + 0.5L) * h, &meas, &slack);
            measure(m, ent, 1.0L - ((long double)q + 0.5L) * h, &meas, &slack);
        }
        for (int q = 0; q < nrand; q++) {
            measure(m, ent, (long double)th_unit(r), &meas, &slack);
            measure(m, ent, ((long double)th_below(r, (uint32_t)(ent - 1)) + 0.5L) * h, &meas, &slack);
        }
        TH_CHECK(meas <= E + slack, "table %zu entries: measured interpolation error %Lg > tmk_lut_weight_error %Lg",
                 ent, meas, E);
        TH_CHECK(E <= most, "table %zu entries: tmk_lut_weight_error %Lg > contract.h's limit %Lg", ent, E, most);
        if (E > 0.0L) worst_honest[e] = fmax(worst_honest[e], (double)(meas / E));
        if (classic > 0.0L) worst_tight[e] = fmax(worst_tight[e], (double)(E / classic));
    }
}

/* ---- driver ----------------------------------------------------------------------------------- */

static void print_stats(const char *type, const th_isas *plan)
{
    static const char *const strat_names[NSTRAT] = {"reference", "direct", "batched", "table"};
    const check_stats *cs = &check_stats_of[type[1] == '6'];
    for (int q = 0; q < plan->n; q++) {
        const tmk_isa isa = plan->isa[q];
        printf("  %s %-7s (%s)\n", type, tmk_isa_name(isa), th_isa_fused(isa) ? "fused" : "unfused");
        for (int spec = 0; spec < 2; spec++)
            for (int s = 0; s < NSTRAT; s++) {
                if (spec && (s == S_REF || s == S_TABLE)) continue; /* no kinds */
                const th_stat *st = &cs->s[isa][spec][s];
                printf("    %-9s %-11s max |err| %.4f of the bound over %llu values", strat_names[s],
                       spec ? "specialised" : "general", st->worst, st->held);
                if (st->outside) printf(" (%llu outside the contract's domain)", st->outside);
                if (st->unresolved) printf(" (%llu not resolvable by long double here)", st->unresolved);
                printf("\n");
            }
        printf("    table per entry count:");
        for (int e = 0; e < NENT; e++)
            printf(" %zu: %.4f%s", lut_sizes[e], cs->table[isa][e].worst, e + 1 < NENT ? "," : "\n");
        if (cs->bitwise[isa])
            printf("    %llu values equal bit for bit to the other %s ISAs\n", cs->bitwise[isa],
                   th_isa_fused(isa) ? "fused" : "unfused");
    }
}

int main(int argc, char **argv)
{
    th_start("check");
    const char *want;
    if (th_args(argc, argv, &want)) return 2;
    const uint64_t seed = th_seed(argc, argv);
    const double scale = th_scale();
    th_check_available();
    th_isas plan;
    const int rc = th_isa_plan(want, 0, &plan);
    if (rc) return rc;

    th_rng rng;
    th_rng_seed(&rng, seed);
    make_bases(&rng);
    const size_t per_gen = (size_t)(256 * scale) < 16 ? 16 : (size_t)(256 * scale);

    for (int b = 0; b < nbases; b++) {
        const basis_case *bc = &bases[b];
        th_set_case("%s", bc->name);
        /* every basis starts its own stream, so a failure reproduces alone; f64 another one */
        th_rng r, r64;
        th_rng_seed(&r, seed ^ ((uint64_t)(b + 1) << 40));
        th_rng_seed(&r64, seed ^ ((uint64_t)(b + 1) << 40) ^ (1ull << 63));
        struct case_f32 *cs = case_new_f32(&bc->b, &r, per_gen);
        tmk_lut *luts[NENT] = {NULL};
        for (int e = 0; e < NENT; e++) {
            if ((e == E_4096 && !bc->lut_4096) || (e == E_BIG && !bc->lut_big)) continue;
            if (e == E_BIG && scale < 0.5 && strcmp(bc->name, "catmull_rom") != 0) continue;
            TH_OK(tmk_lut_create(&bc->b, lut_sizes[e], &luts[e]));
        }
        test_lut_bound(bc, luts, &r, scale);
        check_isas_f32(cs, bc, b, nbases, luts, &plan, &r);
        case_free_f32(cs);
        struct case_f64 *cs64 = case_new_f64(&bc->b, &r64, per_gen);
        check_isas_f64(cs64, bc, b, nbases, luts, &plan, &r64);
        case_free_f64(cs64);
        for (int e = 0; e < NENT; e++) tmk_lut_destroy(luts[e]);
    }
    th_set_isa("-");
    th_set_case("-");

    printf("check: %d bases x %zu samples (%zu per generator) x %d knot sets, float and double\n", nbases,
           per_gen * NGEN + CASE_TAIL, per_gen, MAXCH);
    print_stats("f32", &plan);
    print_stats("f64", &plan);
    printf("  table bound: measured/E and E/(h^2/8 max|w''|), worst over the bases:\n   ");
    for (int e = 0; e < NENT; e++)
        printf(" %zu: %.3f %.3f%s", lut_sizes[e], worst_honest[e], worst_tight[e], e + 1 < NENT ? ";" : "\n");
    return th_finish();
}
