/* main.c -- the meson-subproject consumer: Catmull-Rom through tmk_eval_f32 and batched, against the textbook polynomial in double. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "tmk.h"

#define N 1000

/* Catmull-Rom as usually written, independent of tmk's matrix. */
static double catmull_rom(double p0, double p1, double p2, double p3, double t)
{
    return 0.5 * (2.0 * p1 + (p2 - p0) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t * t +
                  (3.0 * p1 - p0 - 3.0 * p2 + p3) * t * t * t);
}

int main(void)
{
    static float t[N], k[4][N], out[N], out_b[2][N];
    for (int i = 0; i < N; i++) {
        t[i] = (float)i / (N - 1);
        for (int j = 0; j < 4; j++) k[j][i] = (float)((i * (j + 2) + 7 * j) % 23) - 11.0f;
    }
    const tmk_basis m = tmk_basis_catmull_rom();
    const tmk_knots_f32 kn = {{k[0], k[1], k[2], k[3]}};
    if (tmk_eval_f32(&m, t, kn, out, N) != TMK_OK) return printf("tmk_eval_f32 failed\n"), 1;
    const tmk_knots_f32 ch[2] = {kn, {{k[3], k[2], k[1], k[0]}}};
    float *outs[2] = {out_b[0], out_b[1]};
    if (tmk_eval_batched_f32(&m, t, ch, outs, 2, N) != TMK_OK)
        return printf("tmk_eval_batched_f32 failed\n"), 1;
    int bad = 0;
    for (int i = 0; i < N; i++) {
        const double e = catmull_rom(k[0][i], k[1][i], k[2][i], k[3][i], t[i]);
        const double e2 = catmull_rom(k[3][i], k[2][i], k[1][i], k[0][i], t[i]);
        /* 2^-20 * sum|k| * sum|M| with sum|M| <= 6 for Catmull-Rom, t in [0,1]: within 1e-4 here. */
        if (fabs(out[i] - e) > 1e-4 || fabs(out_b[0][i] - e) > 1e-4 || fabs(out_b[1][i] - e2) > 1e-4) {
            if (bad++ < 5)
                printf("sample %d: %g %g %g, expected %g %g\n", i, out[i], out_b[0][i], out_b[1][i], e, e2);
        }
    }
    char want[32];
    snprintf(want, sizeof want, "%d.%d.%d", TMK_VERSION_MAJOR, TMK_VERSION_MINOR, TMK_VERSION_PATCH);
    if (strcmp(tmk_version(), want) != 0) {
        printf("tmk_version() %s, header %s\n", tmk_version(), want);
        bad++;
    }
    printf("subproject consumer: tmk %s on %s, %d samples x 3 %s\n", tmk_version(),
           tmk_isa_name(tmk_isa_active()), N, bad ? "WRONG" : "match Catmull-Rom");
    return bad ? 1 : 0;
}
