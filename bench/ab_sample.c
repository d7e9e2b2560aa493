/* ab_sample.c -- u at length, sampling by length and length at u in two builds of the shared library, interleaved in one process (the harness's rows time one build). */
/* Usage: tmk_ab_sample A/libtmk.so B/libtmk.so [nout [f64 [rounds]]]: the bench's curve
 * (Catmull-Rom alpha 0.5, dim 3, 10^3 points uniform in a cube) made once in each build;
 * a round times, in each build (their order alternating), tmk_curve_eval at 10^4 sorted u,
 * tmk_curve_u_at_length at 10^4 sorted s, tmk_curve_sample_by_length of nout points (default
 * 10^4) and tmk_curve_length_at at the 10^4 sorted u, each the best of 5 calls; prints each
 * build's medians, ns per output, the calls over curve_eval's, and B's over A's. f64 = 1: the
 * double calls. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, dlopen under -std=c11 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "ab_util.h"
#include "tmk.h"


typedef struct calls { /* one build's calls, both precisions */
    tmk_status (*create32)(const tmk_curve_spec *, const float *, size_t, size_t, tmk_curve **);
    tmk_status (*create64)(const tmk_curve_spec *, const double *, size_t, size_t, tmk_curve **);
    tmk_status (*eval32)(const tmk_curve *, const float *, size_t, int, float *const *, size_t);
    tmk_status (*eval64)(const tmk_curve *, const double *, size_t, int, double *const *, size_t);
    tmk_status (*u32)(const tmk_curve *, const float *, float *, size_t);
    tmk_status (*u64)(const tmk_curve *, const double *, double *, size_t);
    tmk_status (*sample32)(const tmk_curve *, size_t, int, float *const *, size_t);
    tmk_status (*sample64)(const tmk_curve *, size_t, int, double *const *, size_t);
    tmk_status (*at32)(const tmk_curve *, const float *, float *, size_t);
    tmk_status (*at64)(const tmk_curve *, const double *, double *, size_t);
    double (*length)(const tmk_curve *);
    tmk_curve *c;
} calls;

enum { NP = 1000, DIM = 3, N = 10000, REPS = 5, W = 4 };

/* The best of REPS calls of what (0 eval, 1 u at length, 2 sampling, 3 length at u), ns per output. */
static double best_of(const calls *k, int f64, int what, void *in, void *out, size_t nout)
{
    double best = 1e300;
    for (int r = 0; r < REPS; r++) {
        void *outs[1] = {out};
        const double t0 = ab_now();
        if (what == 0 && f64) k->eval64(k->c, in, N, 0, (double *const *)outs, DIM);
        if (what == 0 && !f64) k->eval32(k->c, in, N, 0, (float *const *)outs, DIM);
        if (what == 1 && f64) k->u64(k->c, in, out, N);
        if (what == 1 && !f64) k->u32(k->c, in, out, N);
        if (what == 2 && f64) k->sample64(k->c, nout, 0, (double *const *)outs, DIM);
        if (what == 2 && !f64) k->sample32(k->c, nout, 0, (float *const *)outs, DIM);
        if (what == 3 && f64) k->at64(k->c, in, out, N);
        if (what == 3 && !f64) k->at32(k->c, in, out, N);
        const double dt = ab_now() - t0;
        if (dt < best) best = dt;
    }
    return best / (double)(what == 2 ? nout : N) * 1e9;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s A/libtmk.so B/libtmk.so [nout [f64 [rounds]]]\n", argv[0]);
        return 2;
    }
    const size_t nout = argc > 3 ? (size_t)atol(argv[3]) : N;
    const int f64 = argc > 4 ? atoi(argv[4]) : 0, rounds = argc > 5 ? atoi(argv[5]) : 200;
    const size_t es = f64 ? sizeof(double) : sizeof(float);
    static double p[NP * DIM];
    srand(1);
    for (size_t i = 0; i < NP * DIM; i++) p[i] = (double)(float)(rand() / (RAND_MAX + 1.0) * 2 - 1);
    float pf[NP * DIM];
    for (size_t i = 0; i < NP * DIM; i++) pf[i] = (float)p[i];
    calls k[2];
    const tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, NULL, 0, DIM, TMK_CURVE_ARC_LENGTH};
    for (int v = 0; v < 2; v++) {
        void *h = dlopen(argv[1 + v], RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            fprintf(stderr, "%s\n", dlerror());
            return 1;
        }
        /* (through void **: ISO C has no conversion from dlsym's object pointer to a function's) */
        *(void **)&k[v].create32 = dlsym(h, "tmk_curve_create_f32"), *(void **)&k[v].create64 = dlsym(h, "tmk_curve_create_f64");
        *(void **)&k[v].eval32 = dlsym(h, "tmk_curve_eval_f32"), *(void **)&k[v].eval64 = dlsym(h, "tmk_curve_eval_f64");
        *(void **)&k[v].u32 = dlsym(h, "tmk_curve_u_at_length_f32"), *(void **)&k[v].u64 = dlsym(h, "tmk_curve_u_at_length_f64");
        *(void **)&k[v].sample32 = dlsym(h, "tmk_curve_sample_by_length_f32");
        *(void **)&k[v].sample64 = dlsym(h, "tmk_curve_sample_by_length_f64");
        *(void **)&k[v].length = dlsym(h, "tmk_curve_length");
        *(void **)&k[v].at32 = dlsym(h, "tmk_curve_length_at_f32"), *(void **)&k[v].at64 = dlsym(h, "tmk_curve_length_at_f64");
        if (!k[v].create32 || !k[v].create64 || !k[v].eval32 || !k[v].eval64 || !k[v].u32 || !k[v].u64 ||
            !k[v].sample32 || !k[v].sample64 || !k[v].length || !k[v].at32 || !k[v].at64)
            return 1;
        const tmk_status st = f64 ? k[v].create64(&sp, p, NP, DIM, &k[v].c) : k[v].create32(&sp, pf, NP, DIM, &k[v].c);
        if (st != TMK_OK) return 1;
    }
    /* 10^4 sorted u over [0, nseg] and sorted s over [0, length], as the harness's rows */
    double *u = malloc(N * sizeof(double)), *s = malloc(N * sizeof(double)), *t[2][W];
    void *uin = malloc(N * es), *sin = malloc(N * es), *out = malloc((nout > N ? nout : N) * DIM * es);
    if (rounds < 1 || nout < 2 || !u || !s || !uin || !sin || !out) return 1;
    const double length = k[0].length(k[0].c);
    for (size_t i = 0; i < N; i++) u[i] = rand() / (RAND_MAX + 1.0) * (NP - 3), s[i] = rand() / (RAND_MAX + 1.0) * length;
    qsort(u, N, sizeof(double), ab_cmp), qsort(s, N, sizeof(double), ab_cmp);
    for (size_t i = 0; i < N; i++) {
        if (f64) ((double *)uin)[i] = u[i], ((double *)sin)[i] = s[i];
        else ((float *)uin)[i] = (float)u[i], ((float *)sin)[i] = (float)s[i];
    }
    for (int v = 0; v < 2; v++)
        for (int w = 0; w < W; w++)
            if (!(t[v][w] = malloc((size_t)rounds * sizeof(double)))) return 1;
    for (int r = 0; r < rounds; r++)
        for (int j = 0; j < 2; j++) {
            const int v = (r & 1) ^ j;
            for (int w = 0; w < W; w++) t[v][w][r] = best_of(&k[v], f64, w, w == 1 ? sin : uin, out, nout);
        }
    double med[2][W];
    for (int v = 0; v < 2; v++) {
        for (int w = 0; w < W; w++) qsort(t[v][w], (size_t)rounds, sizeof(double), ab_cmp), med[v][w] = t[v][w][rounds / 2];
        printf("%s %s: curve_eval %.3f, u_at_length %.3f (%.2fx), sample_by_length of %zu %.3f (%.2fx), length_at %.3f "
               "(%.2fx) ns an output\n",
               v ? "B" : "A", argv[1 + v], med[v][0], med[v][1], med[v][1] / med[v][0], nout, med[v][2], med[v][2] / med[v][0],
               med[v][3], med[v][3] / med[v][0]);
    }
    printf("B/A medians: u_at_length %.3f, sample_by_length %.3f, length_at %.3f\n", med[1][1] / med[0][1],
           med[1][2] / med[0][2], med[1][3] / med[0][3]);
    return 0;
}
