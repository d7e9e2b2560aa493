/* kind.c -- recognises the structure of a basis, once per call, so that a cheaper kernel can serve it. */
#include <math.h>
#include <stdatomic.h>
#include "internal.h"

static atomic_int specialize = 1;

int tmk_specialize(int enable)
{
    if (enable == 0 || enable == 1) return atomic_exchange_explicit(&specialize, enable, memory_order_relaxed);
    return atomic_load_explicit(&specialize, memory_order_relaxed);
}

/* By value, so -0 and +0 match and NaN never does. */
static int same(const tmk_basis *a, const tmk_basis *b)
{
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++)
            if (a->m[r][j] != b->m[r][j]) return 0;
    return 1;
}

static int row_is(const double *row, double a, double b, double c, double d)
{
    return row[0] == a && row[1] == b && row[2] == c && row[3] == d;
}

tmk_kind tmk_basis_kind(const tmk_basis *m)
{
    if (!m) return TMK_KIND_GENERAL;
    const double(*a)[4] = m->m;
    /* The cheap discriminators first: which rows are zero, and what the last row picks. */
    if (row_is(a[0], 0, 0, 0, 0)) {
        /* The derivative of cardinal(c) has c in its last row (a[3] = {-c, 0, c, 0}); |c| <= 1
         * keeps every entry the fast formula implies within one rounding of the given one. */
        const double c = a[3][2];
        if (fabs(c) <= 1.0) {
            tmk_basis card = tmk_basis_cardinal(c), d = tmk_basis_derivative(&card);
            if (same(m, &d)) return TMK_KIND_CARDINAL_DERIVATIVE;
        }
        return row_is(a[1], 0, 0, 0, 0) ? TMK_KIND_LINEAR : TMK_KIND_QUADRATIC;
    }
    if (row_is(a[3], 0, 1, 0, 0)) {
        const double c = a[2][2];
        if (fabs(c) <= 1.0) {
            tmk_basis card = tmk_basis_cardinal(c);
            if (same(m, &card)) return TMK_KIND_CARDINAL;
        }
        return TMK_KIND_GENERAL;
    }
    if (row_is(a[3], 1, 0, 0, 0)) {
        tmk_basis b = tmk_basis_bezier(), h = tmk_basis_hermite();
        if (same(m, &b)) return TMK_KIND_BEZIER;
        if (same(m, &h)) return TMK_KIND_HERMITE;
        return TMK_KIND_GENERAL;
    }
    tmk_basis s = tmk_basis_bspline();
    return same(m, &s) ? TMK_KIND_BSPLINE : TMK_KIND_GENERAL;
}

tmk_kind tmk_call_kind(const tmk_basis *m, size_t n)
{
    if (n < TMK_SPECIALIZE_MIN_N || !atomic_load_explicit(&specialize, memory_order_relaxed))
        return TMK_KIND_GENERAL;
    return tmk_basis_kind(m);
}

const char *tmk_kind_name(tmk_kind kind)
{
    static const char *const names[TMK_KIND_COUNT] = {
        "general", "quadratic", "linear", "cardinal", "cardinal_derivative", "bspline", "bezier", "hermite",
    };
    return (unsigned)kind < TMK_KIND_COUNT ? names[kind] : "unknown";
}
