/* arclen_check.c -- the arc-length rows' checks, in C as the reference is: tests/arclen_ref.h's exact curve against tests/contract.h's bounds. */
#include "arclen_check.h"
#include <math.h>
#include <stdlib.h>
#include "arclen_ref.h"

struct tb_arclen_ref {
    ar_curve c;
};

tb_arclen_ref *tb_arclen_ref_new(const tmk_curve_spec *sp, const float *pf, const double *pd, size_t npoints)
{
    tb_arclen_ref *r = malloc(sizeof *r);
    if (!r) return NULL;
    if (!ar_build(&r->c, sp, pf, pd, npoints, sp->dim)) {
        free(r);
        return NULL;
    }
    return r;
}

void tb_arclen_ref_free(tb_arclen_ref *r)
{
    if (!r) return;
    ar_free(&r->c);
    free(r);
}

double tb_arclen_ref_length(const tb_arclen_ref *r) { return (double)r->c.prefix[r->c.nseg]; }

static long double at(const void *a, int f64, size_t i) { return f64 ? ((const double *)a)[i] : ((const float *)a)[i]; }

/* |got - exact| over the bound and slack; INFINITY where tc_ok's verdict is a failure anyway. */
static double ratio(long double got, const tc_expect *x)
{
    if (!tc_ok(got, x)) return INFINITY;
    if (x->nan || !x->applies) return 0;
    const long double room = x->bound + x->slack;
    return room > 0 ? (double)(fabsl(got - x->exact) / room) : 0;
}

double tb_arclen_u_worst(const tb_arclen_ref *r, int f64, const void *s, const void *u, size_t n, size_t stride)
{
    const ar_curve *c = &r->c;
    const tc_prec p = f64 ? TC_F64 : TC_F32;
    const long double length = c->prefix[c->nseg];
    double worst = 0;
    for (size_t i = 0; i < n; i += stride) {
        const long double si = at(s, f64, i), ui = at(u, f64, i);
        const long double t = si != si ? si : si < 0 ? 0 : si > length ? length : si;
        if (t == t && !(ui >= 0 && ui <= (long double)c->nseg)) return INFINITY;
        const long double ul = tc_ulp(p, ui);
        const tc_expect x = tc_arclen_u(p, t, length, c->mag, ui, t != t ? 0 : ar_speed_near(c, ui, ul), t != t);
        const double q = ratio(t != t ? ui : ar_length_at(c, ui), &x);
        worst = q > worst ? q : worst;
    }
    return worst;
}

double tb_arclen_at_worst(const tb_arclen_ref *r, int f64, const void *u, const void *s, size_t n, size_t stride)
{
    const ar_curve *c = &r->c;
    const tc_prec p = f64 ? TC_F64 : TC_F32;
    const long double length = c->prefix[c->nseg];
    double worst = 0;
    for (size_t i = 0; i < n; i += stride) {
        const long double ui = at(u, f64, i), si = at(s, f64, i);
        const long double uc = ui != ui ? ui : ui < 0 ? 0 : ui > (long double)c->nseg ? (long double)c->nseg : ui;
        const tc_expect x = tc_arclen_at(p, uc != uc ? 0 : ar_length_at(c, uc), length, c->mag, si, uc != uc);
        const double q = ratio(si, &x);
        worst = q > worst ? q : worst;
    }
    return worst;
}

double tb_arclen_sample_worst(const tb_arclen_ref *r, int f64, const void *out, size_t nout, size_t stride)
{
    const ar_curve *c = &r->c;
    const tc_prec p = f64 ? TC_F64 : TC_F32;
    const size_t dim = c->dim, nseg = c->nseg;
    const long double length = c->prefix[nseg];
    double worst = 0;
    for (size_t k = 0;; k++) {
        const size_t i = k * stride < nout - 1 ? k * stride : nout - 1; /* every stride-th, and the last */
        const int end = i == 0 || i == nout - 1;
        const long double target = length * (long double)i / (long double)(nout - 1);
        const long double us = i == 0 ? 0 : i == nout - 1 ? (long double)nseg : ar_u_at(c, target);
        long double cv[TMK_CURVE_MAX_DIM], dist = 0;
        ar_point_at(c, us, cv);
        for (size_t d = 0; d < dim; d++) {
            const long double df = at(out, f64, i * dim + d) - cv[d];
            dist += df * df;
        }
        const long double ul = tc_ulp(p, us);
        const tc_expect x = tc_arclen_sample(p, length, c->mag, us, ar_speed_near(c, us, 2 * ul), ar_eval_bound(c, p, us), end);
        const double q = ratio(sqrtl(dist), &x);
        worst = q > worst ? q : worst;
        if (i == nout - 1) break;
    }
    return worst;
}

double tb_spacing_error(const tb_arclen_ref *r, const float *u, size_t n)
{
    const ar_curve *c = &r->c;
    long double lo = INFINITY, hi = 0, prev = ar_length_at(c, u[0]);
    const long double mean = (ar_length_at(c, u[n - 1]) - prev) / (long double)(n - 1);
    for (size_t i = 1; i < n; i++) {
        const long double l = ar_length_at(c, u[i]), gap = l - prev;
        lo = gap < lo ? gap : lo, hi = gap > hi ? gap : hi, prev = l;
    }
    return (double)(fmaxl(hi - mean, mean - lo) / mean);
}
