/* peer_arclen.c -- the plain C arc-length code a user writes without tmk: trapezoid tables per segment, bisection per sample. */
/*
 * What issue 13 compares tmk with: the user's own Catmull-Rom coefficients (tmk.h's tangent
 * formula, in float), the speed |C'| in float, a trapezoid table of the arc length per segment
 * with as many steps as it needs (doubled from 4 until the segment's total moves by less than
 * tol_rel times the curve's chord length over the segment count), cumulative lengths summed in
 * double, and per sample a bisection over segments and over the table, then linear
 * interpolation. Built like the other peers, -O3 -march=native.
 *
 * Measured accuracy (against the exact reference of tests/arclen_ref.h: Catmull-Rom alpha 0.5,
 * dim 3, 10^3 points uniform in [-1, 1]^3, 10^4 random s; worst |L(u) - s| over tmk's f32 bound
 * 2^-18 length + ulp(u) v): tol_rel = 2^-14: 2.5 (misses; 118 steps a segment), 2^-16: 0.65
 * (meets it; 232 steps a segment), 2^-18: 0.18 (458 steps). So the user's code that meets the
 * bound is tol_rel = 2^-16. tmk_bench times it (rows peer/arclen_u, peer/arclen_sample) and measures
 * its accuracy again each report (the arc-length section, bench/tables_arclen.cpp).
 */
#include "peer_arclen.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct peer_arclen {
    size_t dim, nseg, total;
    float (*a)[4][16];  /* per segment: coefficients of tau^0 .. tau^3 */
    size_t *start;      /* nseg + 1: where each segment's table starts in tab */
    float *tab;         /* per segment: cumulative length within the segment at its steps */
    double *prefix;     /* nseg + 1 */
    double length;
};

static float speed(const float a[4][16], size_t dim, float t)
{
    float q = 0.0f;
    for (size_t d = 0; d < dim; d++) {
        const float g = (3.0f * a[3][d] * t + 2.0f * a[2][d]) * t + a[1][d];
        q += g * g;
    }
    return sqrtf(q);
}

/* The trapezoid rule with k steps over the segment, into out[0..k] (cumulative). */
static double trapezoid(const float a[4][16], size_t dim, size_t k, float *out)
{
    double sum = 0.0;
    float prev = speed(a, dim, 0.0f);
    if (out) out[0] = 0.0f;
    for (size_t i = 1; i <= k; i++) {
        const float v = speed(a, dim, (float)i / (float)k);
        sum += 0.5 * (double)(prev + v) / (double)k;
        prev = v;
        if (out) out[i] = (float)sum;
    }
    return sum;
}

peer_arclen *peer_arclen_create(const float *pts, size_t n, size_t dim, float alpha, double tol_rel)
{
    if (n < 4 || dim < 1 || dim > 16) return NULL;
    peer_arclen *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->dim = dim, p->nseg = n - 3;
    p->a = malloc(p->nseg * sizeof *p->a);
    p->start = malloc((p->nseg + 1) * sizeof *p->start);
    p->prefix = malloc((p->nseg + 1) * sizeof *p->prefix);
    size_t *steps = malloc(p->nseg * sizeof *steps);
    if (!p->a || !p->start || !p->prefix || !steps) goto fail;
    double chord = 0.0;
    for (size_t s = 0; s < p->nseg; s++) {
        const float *P[4] = {pts + s * dim, pts + (s + 1) * dim, pts + (s + 2) * dim, pts + (s + 3) * dim};
        float D[3];
        for (int i = 0; i < 3; i++) {
            float g = 0.0f;
            for (size_t d = 0; d < dim; d++) g += (P[i + 1][d] - P[i][d]) * (P[i + 1][d] - P[i][d]);
            D[i] = alpha == 0.0f || g == 0.0f ? 1.0f : powf(g, 0.5f * alpha);
            if (i == 1) chord += sqrtf(g);
        }
        for (size_t d = 0; d < dim; d++) {
            const float m1 = (P[1][d] - P[0][d]) / D[0] - (P[2][d] - P[0][d]) / (D[0] + D[1]) + (P[2][d] - P[1][d]) / D[1];
            const float m2 = (P[2][d] - P[1][d]) / D[1] - (P[3][d] - P[1][d]) / (D[1] + D[2]) + (P[3][d] - P[2][d]) / D[2];
            const float T1 = D[1] * m1, T2 = D[1] * m2;
            p->a[s][0][d] = P[1][d], p->a[s][1][d] = T1;
            p->a[s][2][d] = 3.0f * (P[2][d] - P[1][d]) - 2.0f * T1 - T2;
            p->a[s][3][d] = 2.0f * (P[1][d] - P[2][d]) + T1 + T2;
        }
    }
    const double tol = tol_rel * chord / (double)p->nseg;
    p->total = 0;
    for (size_t s = 0; s < p->nseg; s++) {
        size_t k = 4;
        double t = trapezoid(p->a[s], dim, k, NULL);
        for (;;) {
            const double t2 = trapezoid(p->a[s], dim, 2 * k, NULL);
            k *= 2;
            if (fabs(t2 - t) <= tol || k >= 1u << 16) break;
            t = t2;
        }
        steps[s] = k;
        p->start[s] = p->total;
        p->total += k + 1;
    }
    p->start[p->nseg] = p->total;
    p->tab = malloc(p->total * sizeof *p->tab);
    if (!p->tab) goto fail;
    p->prefix[0] = 0.0;
    for (size_t s = 0; s < p->nseg; s++)
        p->prefix[s + 1] = p->prefix[s] + trapezoid(p->a[s], dim, steps[s], p->tab + p->start[s]);
    p->length = p->prefix[p->nseg];
    free(steps);
    return p;
fail:
    free(steps);
    peer_arclen_destroy(p);
    return NULL;
}

void peer_arclen_destroy(peer_arclen *p)
{
    if (!p) return;
    free(p->a), free(p->start), free(p->tab), free(p->prefix);
    free(p);
}

double peer_arclen_length(const peer_arclen *p) { return p->length; }
size_t peer_arclen_steps(const peer_arclen *p) { return p->total; }

static float u_at(const peer_arclen *p, float s)
{
    double t = s < 0.0f ? 0.0 : s > p->length ? p->length : s;
    size_t lo = 0, hi = p->nseg; /* the segment: prefix[lo] <= t < prefix[hi] */
    while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        if (p->prefix[mid] <= t) lo = mid;
        else hi = mid;
    }
    const float *tab = p->tab + p->start[lo];
    const size_t k = p->start[lo + 1] - p->start[lo] - 1;
    const float r = (float)(t - p->prefix[lo]);
    size_t a = 0, b = k; /* tab[a] <= r < tab[b] */
    while (b - a > 1) {
        const size_t mid = (a + b) / 2;
        if (tab[mid] <= r) a = mid;
        else b = mid;
    }
    const float w = tab[b] > tab[a] ? (r - tab[a]) / (tab[b] - tab[a]) : 0.0f;
    return (float)lo + ((float)a + w) / (float)k;
}

void peer_arclen_u_at_length(const peer_arclen *p, const float *s, float *u, size_t n)
{
    for (size_t i = 0; i < n; i++) u[i] = u_at(p, s[i]);
}

void peer_arclen_sample(const peer_arclen *p, size_t nout, float *out)
{
    const float step = (float)(p->length / (double)(nout - 1));
    for (size_t i = 0; i < nout; i++) {
        const float u = i + 1 == nout ? (float)p->nseg : u_at(p, (float)i * step);
        size_t s = (size_t)u;
        if (s >= p->nseg) s = p->nseg - 1;
        const float t = u - (float)s;
        for (size_t d = 0; d < p->dim; d++)
            out[i * p->dim + d] = ((p->a[s][3][d] * t + p->a[s][2][d]) * t + p->a[s][1][d]) * t + p->a[s][0][d];
    }
}
