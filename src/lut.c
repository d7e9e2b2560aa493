/* lut.c -- builds lookup tables: rows of weights in long double, rounded once, and their error bound. */
#include <math.h>
#include <stdlib.h>
#include "internal.h"

/* Weights w_j(t) = sum_r t^(3-r) M_rj by Horner in long double. */
static void weights_ld(const tmk_basis *m, long double t, long double w[4])
{
    for (int j = 0; j < 4; j++)
        w[j] = ((m->m[0][j] * t + m->m[1][j]) * t + m->m[2][j]) * t + m->m[3][j];
}

/* The classical bound for linear interpolation, |w - lerp| <= h^2/8 max |w''| on each interval,
 * with w_j'' = 6 M_0j t + 2 M_1j linear in t and so largest at t = 0 or 1. Rounded up so that it
 * stays an upper bound after the arithmetic that computes it. */
static double weight_error(const tmk_basis *m, size_t entries)
{
    const long double h = 1.0L / (long double)(entries - 1);
    long double big = 0.0L;
    for (int j = 0; j < 4; j++) {
        long double at0 = fabsl(2.0L * m->m[1][j]);
        long double at1 = fabsl(6.0L * m->m[0][j] + 2.0L * m->m[1][j]);
        if (at0 > big) big = at0;
        if (at1 > big) big = at1;
    }
    long double e = h * h / 8.0L * big;
    return (double)(e * (1.0L + 0x1p-40L));
}

/* aligned_alloc wants a multiple of the alignment (a float row is 32 bytes). */
static size_t round_up(size_t bytes) { return (bytes + TMK_LUT_ALIGN - 1) / TMK_LUT_ALIGN * TMK_LUT_ALIGN; }

tmk_status tmk_lut_create(const tmk_basis *m, size_t entries, tmk_lut **lut)
{
    if (lut) *lut = NULL;
    if (!m || !lut) return TMK_ERR_NULL;
    if (entries < 2 || entries > TMK_LUT_MAX_ENTRIES) return TMK_ERR_SIZE;
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++)
            if (!isfinite(m->m[r][j])) return TMK_ERR_DOMAIN;

    tmk_lut *l = malloc(sizeof *l);
    if (!l) return TMK_ERR_NOMEM;
    l->rows_f32 = aligned_alloc(TMK_LUT_ALIGN, round_up(entries * TMK_LUT_ROW_WIDTH * sizeof(float)));
    l->rows_f64 = aligned_alloc(TMK_LUT_ALIGN, round_up(entries * TMK_LUT_ROW_WIDTH * sizeof(double)));
    if (!l->rows_f32 || !l->rows_f64) {
        free(l->rows_f32);
        free(l->rows_f64);
        free(l);
        return TMK_ERR_NOMEM;
    }
    l->basis = *m;
    l->entries = entries;
    l->weight_error = weight_error(m, entries);

    const long double last = (long double)(entries - 1);
    long double cur[4], next[4];
    weights_ld(m, 0.0L, cur);
    for (size_t i = 0; i < entries; i++) {
        float *row = l->rows_f32 + i * TMK_LUT_ROW_WIDTH;
        double *row64 = l->rows_f64 + i * TMK_LUT_ROW_WIDTH;
        if (i + 1 < entries) {
            weights_ld(m, (long double)(i + 1) / last, next);
        } else {
            for (int j = 0; j < 4; j++) next[j] = cur[j];
        }
        for (int j = 0; j < 4; j++) {
            row[j] = (float)cur[j];
            row[4 + j] = (float)(next[j] - cur[j]);
            row64[j] = (double)cur[j];
            row64[4 + j] = (double)(next[j] - cur[j]);
        }
        for (int j = 0; j < 4; j++) cur[j] = next[j];
    }
    *lut = l;
    return TMK_OK;
}

void tmk_lut_destroy(tmk_lut *lut)
{
    if (!lut) return;
    free(lut->rows_f32);
    free(lut->rows_f64);
    free(lut);
}

double tmk_lut_weight_error(const tmk_lut *lut) { return lut ? lut->weight_error : NAN; }

size_t tmk_lut_entries(const tmk_lut *lut) { return lut ? lut->entries : 0; }

const float *tmk_lut_rows_f32(const tmk_lut *lut) { return lut->rows_f32; }

const double *tmk_lut_rows_f64(const tmk_lut *lut) { return lut->rows_f64; }
