/* curves.c -- checkasm-style test of the float64 entry points and of whole splines (f32 and f64) on every ISA against the contract. */
/*
 * Usage: curves [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE, TMK_TEST_GUARD)
 * With --isa, that ISA runs, followed by the other available ISAs of its fusedness group, whose
 * results must agree bit for bit; without it every available ISA runs. Exit 0 pass, 1 fail, 77
 * when the named ISA cannot run here.
 *
 * The checks are written once in curves_tmpl.h and included for float and for double; every
 * value is judged by contract.h on its path (direct, batched, reference, table, spline eval,
 * spline sample). Spline parameters are checked at contract.h's independent segment rule: clamp u
 * to [0, nseg], s = min(floor(u), nseg - 1), t = u - s. Everything runs with tmk_specialize(0)
 * and (1); calls below TMK_SPECIALIZE_MIN_N must equal the general kernel's results, batched ones
 * the single-channel ones bit for bit; past it the basis's own kind must run (cardinal, B-spline,
 * Bezier and Hermite round some of 1000 samples differently from the general kernel; quadratic
 * and linear equal it). Each built-in kind's matrix with one entry moved by one ulp must take the
 * general kernel (equal bits with specialisation on and off) and meet the bound.
 */
#include "harness.h"

#define TH_F64 0
#include "curves_tmpl.h"
#undef TH_F64
#define TH_F64 1
#include "curves_tmpl.h"
#undef TH_F64

/* ---- bases: one of each kernel kind, a non-kind cardinal, a near miss, a random matrix -------- */

typedef struct basis_case { char name[40]; tmk_basis b; size_t step; } basis_case;
static basis_case bases[20];
static int nbases;
static void add(const char *name, tmk_basis b, size_t step)
{
    snprintf(bases[nbases].name, sizeof bases[nbases].name, "%s", name);
    bases[nbases].b = b;
    bases[nbases++].step = step;
}
static void make_bases(th_rng *r)
{
    tmk_basis b = tmk_basis_bezier(), c = tmk_basis_catmull_rom(), s = tmk_basis_bspline();
    add("bezier", b, 3);
    add("catmull_rom", c, 1);
    add("cardinal(0.25)", tmk_basis_cardinal(0.25), 1);
    add("cardinal(-1)", tmk_basis_cardinal(-1.0), 1);
    add("cardinal(1.5)", tmk_basis_cardinal(1.5), 1);
    add("bspline", s, 1);
    add("hermite", tmk_basis_hermite(), 1);
    add("d/catmull_rom", tmk_basis_derivative(&c), 1);
    add("d/bezier", tmk_basis_derivative(&b), 3);
    tmk_basis d2 = tmk_basis_derivative(&s);
    add("d2/bspline", tmk_basis_derivative(&d2), 1);
    tmk_basis near = c;
    near.m[1][2] = nextafter(near.m[1][2], 0.0);
    add("catmull_rom-1ulp", near, 1);
    tmk_basis rm;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rm.m[i][j] = th_below(r, 5) ? ldexp(th_unit64(r) - 0.5, 3) : 0.0;
    add("random", rm, 3);
}

int main(int argc, char **argv)
{
    th_start("curves");
    const char *want;
    if (th_args(argc, argv, &want)) return 2;
    const uint64_t seed = th_seed(argc, argv);
    const double scale = th_scale();
    if (!tc_ld_resolves(TC_F64))
        /* valgrind runs x87 long double in 64 bits: every other check (bits between paths and
         * ISAs, NaN rules, guards, writes, statuses) still runs, so memcheck sees every f64 path. */
        printf("curves: long double cannot resolve the f64 bound here: f64 values are not compared with the "
               "exact ones in this run\n");
    th_isas plan;
    const int rc = th_isa_plan(want, 1, &plan);
    if (rc) return rc;
    th_rng rng;
    th_rng_seed(&rng, seed);
    make_bases(&rng);
    const size_t nd = (size_t)(500 * scale) < 300 ? 300 : (size_t)(500 * scale);
    const size_t nu = (size_t)(400 * scale) < 200 ? 200 : (size_t)(400 * scale);
    static const size_t pers[] = {1, 2, 3, 7, 16, 256, 4096, 65536};
    th_stat st_dir[2] = {{0}}, st_spl[2] = {{0}}, st_smp[2] = {{0}};

    for (int q = 0; q < plan.n; q++) {
        th_select(plan.isa[q]);
        for (int spec = 0; spec < 2; spec++) {
            tmk_specialize(spec);
            for (int b = 0; b < nbases; b++) {
                const basis_case *bc = &bases[b];
                th_set_case("%s, specialize %d", bc->name, spec);
                th_rng r;
                th_rng_seed(&r, seed ^ ((uint64_t)(b + 1) << 40) ^ (uint64_t)spec << 52);
                tmk_lut *lut = NULL;
                TH_OK(tmk_lut_create(&bc->b, 1000, &lut));
                direct_block_f32(&bc->b, bc->name, lut, spec, nd, &r, &st_dir[0]);
                direct_block_f64(&bc->b, bc->name, lut, spec, nd, &r, &st_dir[1]);
                tmk_lut_destroy(lut);
                /* splines: step 1 for every basis, the basis's own step too (3 for Bezier chains) */
                for (int st = 0; st < 2; st++) {
                    const size_t step = st ? bc->step : 1;
                    if (st && step == 1) continue;
                    spline_block_f32(&bc->b, bc->name, step, &r, nu, spec, &st_spl[0]);
                    spline_block_f64(&bc->b, bc->name, step, &r, nu, spec, &st_spl[1]);
                    /* sampling has no kinds: once, with specialisation on; the largest counts for a few bases */
                    if (spec == 0) continue;
                    for (size_t p = 0; p < sizeof pers / sizeof pers[0]; p++) {
                        const size_t per = pers[p];
                        if ((per >= 4096 && !(b == 0 || b == 1 || b == nbases - 1)) || (per >= 65536 && b != 1)) continue;
                        const size_t nseg = per >= 65536 ? 2 : per >= 4096 ? 3 : 9;
                        sample_suite_f32(&bc->b, bc->name, spec, step, nseg, per, &r, &st_smp[0]);
                        sample_suite_f64(&bc->b, bc->name, spec, step, nseg, per, &r, &st_smp[1]);
                    }
                }
            }
            if (spec == 1)
                for (int b = 0; b < nbases; b++) {
                    const tmk_kind k = tmk_basis_kind(&bases[b].b);
                    if (k == TMK_KIND_GENERAL || k == TMK_KIND_QUADRATIC || k == TMK_KIND_LINEAR) continue;
                    th_set_case("%s one ulp off", bases[b].name);
                    th_rng r;
                    th_rng_seed(&r, seed ^ ((uint64_t)(b + 1) << 44));
                    char key[80];
                    snprintf(key, sizeof key, "f32 %.40s", bases[b].name);
                    near_miss_f32(&bases[b].b, key, &r, &st_dir[0]);
                    snprintf(key, sizeof key, "f64 %.40s", bases[b].name);
                    near_miss_f64(&bases[b].b, key, &r, &st_dir[1]);
                }
            /* Long splines: 2^16 + 1 segments (a float u resolves 2^-8 there; the exact value is
             * taken at the float u given) and 2^17 + 1 for f64. */
            th_set_case("long splines, specialize %d", spec);
            th_rng r;
            th_rng_seed(&r, seed ^ 0xabcdefull ^ (uint64_t)spec << 52);
            spline_suite_f32(&bases[1].b, 1, ((size_t)1 << 16) + 4, &r, 4 * nu, spec, "f32 long catmull_rom", &st_spl[0]);
            spline_suite_f32(&bases[0].b, 3, 3 * ((size_t)1 << 16) + 4, &r, 4 * nu, spec, "f32 long bezier", &st_spl[0]);
            spline_suite_f64(&bases[1].b, 1, ((size_t)1 << 17) + 4, &r, 4 * nu, spec, "f64 long catmull_rom", &st_spl[1]);
        }
        tmk_specialize(1);
    }
    printf("curves: %d bases on", nbases);
    for (int q = 0; q < plan.n; q++) printf(" %s", tmk_isa_name(plan.isa[q]));
    printf("; worst |err|/bound f32/f64: direct+batched+table %.3f/%.3f, spline %.3f/%.3f, sample %.3f/%.3f;"
           " %llu bytes compared within fusedness groups\n",
           st_dir[0].worst, st_dir[1].worst, st_spl[0].worst, st_spl[1].worst, st_smp[0].worst, st_smp[1].worst,
           th_group_compared());
    printf("curves: values held to the bound f32/f64: %llu/%llu (outside the contract's domain %llu/%llu, "
           "unresolved here %llu/%llu)\n",
           st_dir[0].held + st_spl[0].held + st_smp[0].held, st_dir[1].held + st_spl[1].held + st_smp[1].held,
           st_dir[0].outside + st_spl[0].outside + st_smp[0].outside,
           st_dir[1].outside + st_spl[1].outside + st_smp[1].outside,
           st_dir[0].unresolved + st_spl[0].unresolved + st_smp[0].unresolved,
           st_dir[1].unresolved + st_spl[1].unresolved + st_smp[1].unresolved);
    return th_finish();
}
