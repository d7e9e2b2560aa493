/* example.c -- tmk in one page: a Catmull-Rom path through 2D points with the direct, batched and table calls. */
/* Build against an installed tmk:  cc example.c $(pkg-config --cflags --libs tmk) -o example */
#include <stdio.h>
#include <tmk.h>

#define NPOINTS 6
#define SEGMENTS (NPOINTS - 3) /* a Catmull-Rom segment needs four points and runs between the middle two */
#define PER_SEGMENT 4
#define N (SEGMENTS * PER_SEGMENT)

static int fail(const char *what, tmk_status s)
{
    fprintf(stderr, "%s: %s\n", what, tmk_status_string(s));
    return 1;
}

int main(void)
{
    static const float px[NPOINTS] = {0, 1, 3, 4, 6, 7};
    static const float py[NPOINTS] = {0, 2, 2, 0, -1, 1};

    /* Structure of arrays: sample i is at parameter t[i] with knots k0[i] .. k3[i]. Segment s
     * (from point s+1 to point s+2) uses points s .. s+3. */
    float t[N], x[4][N], y[4][N];
    for (int i = 0; i < N; i++) {
        const int s = i / PER_SEGMENT;
        t[i] = (float)(i % PER_SEGMENT) / PER_SEGMENT;
        for (int j = 0; j < 4; j++) {
            x[j][i] = px[s + j];
            y[j][i] = py[s + j];
        }
    }
    const tmk_basis m = tmk_basis_catmull_rom();
    const tmk_knots_f32 kx = {{x[0], x[1], x[2], x[3]}};
    const tmk_knots_f32 ky = {{y[0], y[1], y[2], y[3]}};
    tmk_status s;

    /* Direct: one channel, any t (outside [0,1] the cubic extrapolates). */
    float dx[N];
    if ((s = tmk_eval_f32(&m, t, kx, dx, N)) != TMK_OK) return fail("tmk_eval_f32", s);

    /* Batched: x and y share t, so the weights are computed once per sample for both. */
    const tmk_knots_f32 channels[2] = {kx, ky};
    float bx[N], by[N];
    float *const outs[2] = {bx, by};
    if ((s = tmk_eval_batched_f32(&m, t, channels, outs, 2, N)) != TMK_OK)
        return fail("tmk_eval_batched_f32", s);

    /* Table: the weights at 1000 values of t, interpolated; t is clamped to [0,1]. */
    tmk_lut *lut = NULL;
    if ((s = tmk_lut_create(&m, 1000, &lut)) != TMK_OK) return fail("tmk_lut_create", s);
    float lx[N], ly[N];
    if ((s = tmk_eval_lut_f32(lut, t, kx, lx, N)) != TMK_OK || (s = tmk_eval_lut_f32(lut, t, ky, ly, N)) != TMK_OK) {
        tmk_lut_destroy(lut);
        return fail("tmk_eval_lut_f32", s);
    }

    printf("tmk %s on %s; table error bound %.3g per unit knot\n", tmk_version(),
           tmk_isa_name(tmk_isa_active()), tmk_lut_weight_error(lut));
    printf("points x:");
    for (int i = 0; i < NPOINTS; i++) printf(" %g", px[i]);
    printf("\npoints y:");
    for (int i = 0; i < NPOINTS; i++) printf(" %g", py[i]);
    printf("\n%3s %5s %12s %12s %12s %12s %12s\n", "seg", "t", "x direct", "x batched", "y batched",
           "x table", "y table");
    for (int i = 0; i < N; i++)
        printf("%3d %5.2f %12.7f %12.7f %12.7f %12.7f %12.7f\n", i / PER_SEGMENT, t[i], dx[i], bx[i],
               by[i], lx[i], ly[i]);

    /* Bad arguments are statuses, never crashes: an output that partially overlaps an input is
     * refused, and nothing is written. */
    s = tmk_eval_f32(&m, t, kx, t + 1, N - 1);
    printf("overlapping output: %s (status %d)\n", tmk_status_string(s), (int)s);

    tmk_lut_destroy(lut);
    return s == TMK_ERR_OVERLAP ? 0 : 1;
}
