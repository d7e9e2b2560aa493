/* oracle.c -- what a fuzzed result must be: the contract of tmk.h through tests/contract.h, the kernel kind a call takes, and bit-for-bit comparisons between calls and ISAs. */
#include <math.h>
#include <stdio.h>

#include "fuzz.h"

/* ---- TMK_FUZZ_LITERAL ----------------------------------------------------------------------- */

/* tmk.h's domain holds conditions that this target found the literal contract needed: float
 * arithmetic gives less than it promised without them. TMK_FUZZ_LITERAL ("all", or letters) drops
 * them again (contract.h's TC_COND_ bits), to show each gap:
 *   w  (TC_COND_W) a weight |t|^(3-r) |M_rj| (table: a row, up to sum_r |M_rj|) past the element
 *      type's range overflows however small its knot (Catmull-Rom at t = 2^43 with knots near
 *      2^-50: terms near 2^81, weights Inf, Inf - Inf = NaN; Inf * 0 = NaN for a zero knot), so
 *      the terms must be bounded with max(1, |k_j|) in place of |k_j|;
 *   c  (TC_COND_C) the coefficient-form kinds (bezier, bspline, hermite, cardinal and its
 *      derivative) and tmk_spline_sample (per-segment coefficients sum_j M_rj k_j, any basis) first
 *      combine the knots, which overflows for |M_rj| |k_j| near FLT_MAX even at t = 0, where every
 *      term but |M_3j| |k_j| is 0 (Inf * 0 = NaN), and even in a column of M that is all zero
 *      (cardinal(0) still reads k0 and k3), so every |k_j| and every |M_rj| |k_j| must stay below
 *      big too (the terms at max(1, |t|));
 *   r  (TC_COND_R) the reference forms t^2 and t^3 before it multiplies by M, so it overflows
 *      (Inf * M = Inf, and Inf - Inf = NaN) for |t|^3 >= FLT_MAX even where every term is small:
 *      it needs |t|^3 < big;
 *   m  (TC_COND_M; f64, where tmk.h allows any finite basis) Horner's first step M_0j t + M_1j
 *      overflows for entries near DBL_MAX though every term is small (t ~ 0.12, M ~ 0.9 DBL_MAX,
 *      k ~ 2^-10), so the entries must stay below big;
 *   h  (FZ_COND_H; curves, drive_curve.c) a coefficient a_r near the type's maximum is "normal
 *      and finite" as tmk.h's curve conditions ask, yet Horner's sums and the derivatives' factors
 *      (up to 6 a_3) overflow: a clamped B-spline with points DBL_MAX, DBL_MAX, DBL_MAX, 0 has
 *      a_3 = -DBL_MAX and a finite d2/du2 near -2^1021 that evaluates to -Inf. The curve driver
 *      requires every |a_r| below contract.h's big (MAX/64) as the segment contract does; tmk.h
 *      does not state that yet;
 *   s  (FZ_COND_S; arc length, drive_arclen.c) the tables are built from |C'|^2 in double: with
 *      every coefficient normal but near 2^-970 (points of that size: an open B-spline, length
 *      about 2^-970) the squared speed underflows and tmk_curve_length returns 0. The arc-length
 *      driver requires every nonzero r |a_r| (r >= 1) in [2^-500, 2^500], so that the squares
 *      and their sums over 16 coordinates stay normal; tmk.h does not state that yet;
 *   b  (FZ_COND_B; arc length) tmk.h's arc-length bounds are relative to the length, but the
 *      basis kind's coefficients are rounded relative to its points (tmk.h's curve bound for that
 *      kind is eps sum_j |k_j| sum_r |M_rj|): all points equal under tmk_basis_bspline's rounded
 *      entries, closed, gives a length near 2^-51 instead of 0. The arc-length driver checks no
 *      arc-length bound on TMK_CURVE_BASIS curves (their statuses and writes it does). */
unsigned fz_drop;

void fz_literal_parse(const char *lit)
{
    static const struct {
        char letter;
        unsigned bit;
    } map[] = {{'w', TC_COND_W}, {'c', TC_COND_C}, {'r', TC_COND_R}, {'m', TC_COND_M},
               {'h', FZ_COND_H}, {'s', FZ_COND_S}, {'b', FZ_COND_B}};
    fz_drop = 0;
    if (!lit) return;
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (strchr(lit, map[i].letter) || strstr(lit, "all")) fz_drop |= map[i].bit;
}

/* ---- Expected values ------------------------------------------------------------------------ */

tc_expect fz_expect(const fz_case *c, tc_path path, long double t, const long double k[4], double E)
{
    return tc_point_ex(c->e->prec->tc, path, &c->m, t, k, E, fz_drop);
}

FZ_HOT void fz_check_results(const fz_case *c, size_t ch, const tc_expect *ex, const void *res,
                             int canary_possible)
{
    const fz_prec *p = c->e->prec;
    const uint64_t cb = fz_bits(p, p->canary, 0);
    for (size_t i = 0; i < c->n; i++) {
        const long double out = p->get(res, i);
        const tc_expect *x = &ex[i % c->period];
        if (!canary_possible && fz_bits(p, res, i) == cb)
            fz_fail("channel %zu sample %zu was never written", ch, i);
        if (tc_ok(out, x)) continue;
        if (c->drv->explain) c->drv->explain(c, ch, i);
        if (x->nan) fz_fail("channel %zu sample %zu: a NaN input gave %La, not NaN", ch, i, out);
        fz_fail("channel %zu sample %zu: out %La exact %La error %La > bound %La (+ slack %La)", ch, i,
                out, x->exact, fabsl(out - x->exact), x->bound, x->slack);
    }
}

void fz_check_table_error(const fz_case *c, double E)
{
    if (!(E >= 0.0)) fz_fail("tmk_lut_weight_error = %a", E);
    const long double cap = tc_lut_weight_error_max(&c->m, c->entries);
    if (!((long double)E <= cap))
        fz_fail("tmk_lut_weight_error %a exceeds 1.5 h^2/8 max|w''| = %La", E, cap);
    const fz_prec *p = c->e->prec;
    for (size_t i = 0; i < c->period; i++) {
        const long double t = p->get(c->t, i);
        if (!(t >= 0.0L && t <= 1.0L)) continue;
        for (int j = 0; j < 4; j++) {
            long double slack;
            const long double err = tc_lut_interp_error(&c->m, c->entries, j, t, &slack);
            if (!(err <= (long double)E + slack))
                fz_fail("table interpolation error %La at t=%La (weight %d) > E = %a", err, t, j, E);
        }
    }
}

/* ---- Comparisons ---------------------------------------------------------------------------- */

FZ_HOT static int same_elem(const fz_prec *p, const void *a, const void *b, size_t i)
{
    if (fz_bits(p, a, i) == fz_bits(p, b, i)) return 1;
    return isnan(p->get(a, i)) && isnan(p->get(b, i));
}

FZ_HOT size_t fz_first_difference(const fz_prec *p, const void *a, const void *b, size_t n)
{
    if (memcmp(a, b, n * p->esz) == 0) return n;
    for (size_t i = 0; i < n; i++)
        if (!same_elem(p, a, b, i)) return i;
    return n;
}

FZ_HOT size_t fz_first_difference_finite_t(const fz_case *c, const void *a, const void *b)
{
    const fz_prec *p = c->e->prec;
    if (memcmp(a, b, c->n * p->esz) == 0) return c->n;
    for (size_t i = 0; i < c->n; i++)
        if (isfinite(p->get(c->t, i)) && !same_elem(p, a, b, i)) return i;
    return c->n;
}

/* Batched calls with two or more channels share the weights: coefficient-form kinds take the
 * general kernel there, cardinal_derivative the quadratic one. */
tmk_kind fz_kind_for(const fz_case *c, size_t size, size_t nch)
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

/* The fusedness groups within which tmk.h promises bit-for-bit agreement (two NaNs count as equal:
 * which payload survives an operation on two NaNs is the hardware's and the compiler's choice). */
static const int fz_fused[TMK_ISA_COUNT] = {0, 0, 1, 1, 1};

void fz_groups_init(fz_groups *g) { g->first[0] = g->first[1] = -1; }

void fz_groups_check(fz_groups *g, const fz_case *c, int isa, void *const res[TMK_ISA_COUNT][FZ_MAX_CH])
{
    const int grp = fz_fused[isa], o = g->first[grp];
    if (o < 0) {
        g->first[grp] = isa;
        return;
    }
    const fz_prec *p = c->e->prec;
    for (size_t ch = 0; ch < c->nch; ch++) {
        const size_t i = fz_first_difference(p, res[isa][ch], res[o][ch], c->n);
        if (i < c->n)
            fz_fail("channel %zu sample %zu: %s gives %La, %s gives %La (same fusedness)", ch, i,
                    tmk_isa_name((tmk_isa)isa), p->get(res[isa][ch], i), tmk_isa_name((tmk_isa)o),
                    p->get(res[o][ch], i));
    }
}
