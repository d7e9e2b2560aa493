/* ab_create.c -- create's cost with TMK_CURVE_ARC_LENGTH in two builds of the shared library, interleaved in one process (the harness's rows time one build). */
/* Usage: tmk_ab_create A/libtmk.so B/libtmk.so [rounds [smooth [isa]]]: the bench's curve
 * (Catmull-Rom alpha 0.5, dim 3, 10^3 points uniform in a cube; smooth = 1: a gentle 3-D path),
 * created and destroyed once a build a round, the builds' order alternating; prints each build's
 * minimum and median ns a point and B's over A's. A machine whose speed drifts shifts both alike.
 * isa (a tmk_isa_name, e.g. avx2): both builds select it first, so that create's builder runs that
 * ISA's kernels (create uses the best one unless a selection was made). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, dlopen under -std=c11 */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "ab_util.h"
#include "tmk.h"

typedef tmk_status (*create_fn)(const tmk_curve_spec *, const float *, size_t, size_t, tmk_curve **);
typedef void (*destroy_fn)(tmk_curve *);


int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s A/libtmk.so B/libtmk.so [rounds [smooth [isa]]]\n", argv[0]);
        return 2;
    }
    const int rounds = argc > 3 ? atoi(argv[3]) : 100, smooth = argc > 4 ? atoi(argv[4]) : 0;
    const char *isa = argc > 5 ? argv[5] : NULL;
    create_fn cr[2];
    destroy_fn de[2];
    for (int v = 0; v < 2; v++) {
        void *h = dlopen(argv[1 + v], RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            fprintf(stderr, "%s\n", dlerror());
            return 1;
        }
        /* (through void **: ISO C has no conversion from dlsym's object pointer to a function's) */
        *(void **)&cr[v] = dlsym(h, "tmk_curve_create_f32"), *(void **)&de[v] = dlsym(h, "tmk_curve_destroy");
        if (!cr[v] || !de[v]) return 1;
        if (isa) {
            tmk_status (*sel)(tmk_isa);
            const char *(*name)(tmk_isa);
            *(void **)&sel = dlsym(h, "tmk_isa_select"), *(void **)&name = dlsym(h, "tmk_isa_name");
            int i = 0;
            while (sel && name && i < TMK_ISA_COUNT && strcmp(name((tmk_isa)i), isa) != 0) i++;
            if (!sel || !name || i == TMK_ISA_COUNT || sel((tmk_isa)i) != TMK_OK) {
                fprintf(stderr, "%s: ISA %s not available\n", argv[1 + v], isa);
                return 1;
            }
        }
    }
    enum { NP = 1000, DIM = 3 };
    static float p[NP * DIM];
    srand(1);
    for (size_t i = 0; i < NP; i++)
        for (size_t d = 0; d < DIM; d++)
            p[i * DIM + d] = smooth ? (float)(d == 0 ? 0.1 * (double)i : d == 1 ? sin(0.1 * (double)i) : cos(0.05 * (double)i))
                                    : (float)(rand() / (RAND_MAX + 1.0) * 2 - 1);
    const tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, NULL, 0, DIM, TMK_CURVE_ARC_LENGTH};
    double *t[2] = {malloc((size_t)rounds * sizeof(double)), malloc((size_t)rounds * sizeof(double))};
    if (rounds < 1 || !t[0] || !t[1]) return 1;
    for (int r = 0; r < rounds; r++)
        for (int k = 0; k < 2; k++) {
            const int v = (r & 1) ^ k;
            tmk_curve *c;
            const double t0 = ab_now();
            if (cr[v](&sp, p, NP, DIM, &c) != TMK_OK) return 1;
            de[v](c);
            t[v][r] = (ab_now() - t0) / NP * 1e9;
        }
    for (int v = 0; v < 2; v++) qsort(t[v], (size_t)rounds, sizeof(double), ab_cmp);
    printf("%s%s%s: A %s min %.0f median %.0f ns a point; B %s min %.0f median %.0f; B/A median %.3f min %.3f\n",
           smooth ? "smooth path" : "points in a cube", isa ? ", " : "", isa ? isa : "", argv[1], t[0][0],
           t[0][rounds / 2], argv[2], t[1][0], t[1][rounds / 2], t[1][rounds / 2] / t[0][rounds / 2],
           t[1][0] / t[0][0]);
    free(t[0]), free(t[1]);
    return 0;
}
