/* curve_arclen_poly.h -- curve_arclen.c's small polynomial helpers: Horner, Newton's interpolation. */
/* Included by curve_arclen.c alone, after its sizes (MAXDQ): they inline into its translation
 * unit, with its flags. The tables depend on the order of their operations: keep it. */
#ifndef TMK_CURVE_ARCLEN_POLY_H
#define TMK_CURVE_ARCLEN_POLY_H

static double horner(const double *q, int n, double x)
{
    if (n == 5) return ((((q[5] * x + q[4]) * x + q[3]) * x + q[2]) * x + q[1]) * x + q[0]; /* both tables' DQ: no loop */
    double v = q[n];
    for (int i = n - 1; i >= 0; i--) v = v * x + q[i];
    return v;
}

/* Newton's divided differences through (e_m, x_m), m = 0..n, then the monomial coefficients q. */
static void interp(const double *e, const double *x, int n, double *q)
{
    double d[MAXDQ + 1] = {0}, r[MAXDQ + 1][MAXDQ + 1]; /* (d zeroed: GCC cannot see n <= MAXDQ) */
    for (int l = 1; l <= n; l++) /* the denominators first: independent divisions pipeline */
        for (int m = l; m <= n; m++) r[l][m] = 1.0 / (e[m] - e[m - l]);
    for (int m = 0; m <= n; m++) d[m] = x[m], q[m] = 0.0;
    for (int l = 1; l <= n; l++)
        for (int m = n; m >= l; m--) d[m] = (d[m] - d[m - 1]) * r[l][m];
    q[0] = d[n];
    for (int m = n - 1; m >= 0; m--) { /* q = q (e - e_m) + d_m */
        for (int i = n - m; i >= 1; i--) q[i] = q[i - 1] - e[m] * q[i];
        q[0] = d[m] - e[m] * q[0];
    }
}

#endif /* TMK_CURVE_ARCLEN_POLY_H */
