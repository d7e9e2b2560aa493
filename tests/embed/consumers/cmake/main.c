/* main.c -- the CMake consumer: uniform B-spline through tmk_eval_f64 and the table, against its Bernstein-style formula in long double. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "tmk.h"

#define N 777

/* The uniform cubic B-spline's blending functions, written out. */
static long double bspline(const double p[4], long double t)
{
    const long double s = 1.0L - t;
    return (s * s * s * p[0] + (3 * t * t * t - 6 * t * t + 4) * p[1] +
            (-3 * t * t * t + 3 * t * t + 3 * t + 1) * p[2] + t * t * t * p[3]) / 6.0L;
}

int main(void)
{
    static double t[N], k[4][N], out[N];
    static float tf[N], kf[4][N], outf[N];
    for (int i = 0; i < N; i++) {
        t[i] = (double)i / (N - 1);
        tf[i] = (float)t[i];
        for (int j = 0; j < 4; j++) kf[j][i] = (float)(k[j][i] = ((i * 31 + j * 17) % 41) * 0.25 - 5.0);
    }
    const tmk_basis m = tmk_basis_bspline();
    const tmk_knots_f64 kn = {{k[0], k[1], k[2], k[3]}};
    if (tmk_eval_f64(&m, t, kn, out, N) != TMK_OK) return printf("tmk_eval_f64 failed\n"), 1;
    tmk_lut *lut = NULL;
    if (tmk_lut_create(&m, 1025, &lut) != TMK_OK) return printf("tmk_lut_create failed\n"), 1;
    const tmk_knots_f32 knf = {{kf[0], kf[1], kf[2], kf[3]}};
    const tmk_status s = tmk_eval_lut_f32(lut, tf, knf, outf, N);
    const double E = tmk_lut_weight_error(lut);
    tmk_lut_destroy(lut);
    if (s != TMK_OK) return printf("tmk_eval_lut_f32 failed\n"), 1;
    int bad = 0;
    for (int i = 0; i < N; i++) {
        const double p[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};
        const double pf[4] = {kf[0][i], kf[1][i], kf[2][i], kf[3][i]};
        const long double e = bspline(p, t[i]), ef = bspline(pf, tf[i]);
        double sk = 0;
        for (int j = 0; j < 4; j++) sk += fabs(pf[j]);
        /* f64: 2^-49 * sum|k| * sum|M| (sum|M| <= 3 here); table: E * sum|k| + 2^-19 * 3 sum|k|. */
        if (fabsl(out[i] - e) > 0x1p-47 * sk || fabsl(outf[i] - ef) > E * sk + 0x1p-17 * sk) {
            if (bad++ < 5) printf("sample %d: %.17g %.9g, expected %.17Lg %.9Lg\n", i, out[i], outf[i], e, ef);
        }
    }
    char want[32];
    snprintf(want, sizeof want, "%d.%d.%d", TMK_VERSION_MAJOR, TMK_VERSION_MINOR, TMK_VERSION_PATCH);
    if (strcmp(tmk_version(), want) != 0) bad++;
    printf("cmake consumer: tmk %s on %s, %d samples x 2 %s\n", tmk_version(),
           tmk_isa_name(tmk_isa_active()), N, bad ? "WRONG" : "match the B-spline");
    return bad ? 1 : 0;
}
