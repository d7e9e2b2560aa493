/* basis.c -- the built-in bases, the derivative of a basis, and a basis rounded for the kernels. */
#include "internal.h"

tmk_basis tmk_basis_bezier(void)
{
    tmk_basis b = {{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}};
    return b;
}

tmk_basis tmk_basis_cardinal(double c)
{
    tmk_basis b = {{{-c, 2 - c, c - 2, c},
                    {2 * c, c - 3, 3 - 2 * c, -c},
                    {-c, 0, c, 0},
                    {0, 1, 0, 0}}};
    return b;
}

/* Built by the same expressions as cardinal(0.5), so the two agree bit for bit by construction. */
tmk_basis tmk_basis_catmull_rom(void) { return tmk_basis_cardinal(0.5); }

tmk_basis tmk_basis_bspline(void)
{
    /* Each entry is the correctly rounded double of k/6. */
    tmk_basis b = {{{-1 / 6.0, 3 / 6.0, -3 / 6.0, 1 / 6.0},
                    {3 / 6.0, -6 / 6.0, 3 / 6.0, 0},
                    {-3 / 6.0, 0, 3 / 6.0, 0},
                    {1 / 6.0, 4 / 6.0, 1 / 6.0, 0}}};
    return b;
}

tmk_basis tmk_basis_hermite(void)
{
    tmk_basis b = {{{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}}};
    return b;
}

/* d/dt of a t^3 + b t^2 + c t + d is 3a t^2 + 2b t + c: shift the rows down one power. Multiplying
 * by 2 is exact and by 3 rounds once, so the derivative of an exact basis stays within one
 * rounding of exact. */
tmk_basis tmk_basis_derivative(const tmk_basis *m)
{
    tmk_basis d;
    for (int j = 0; j < 4; j++) {
        d.m[0][j] = 0.0;
        d.m[1][j] = 3.0 * m->m[0][j];
        d.m[2][j] = 2.0 * m->m[1][j];
        d.m[3][j] = m->m[2][j];
    }
    return d;
}

void tmk_basis_round_f32(const tmk_basis *m, float mf[16])
{
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++) mf[4 * r + j] = (float)m->m[r][j];
}

void tmk_basis_round_f64(const tmk_basis *m, double md[16])
{
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++) md[4 * r + j] = m->m[r][j];
}
