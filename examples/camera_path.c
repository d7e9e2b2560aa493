/* camera_path.c -- a closed centripetal Catmull-Rom camera path: positions and tangents in one pass, interleaved xyz, then at constant speed. */
/* Build against an installed tmk:  cc camera_path.c $(pkg-config --cflags --libs tmk) -lm -o camera_path
 * Prints the camera's position and unit view direction at a few parameters, then its extremes, then
 * how evenly spaced NSAMPLES points are along the path: uniform in u, and by arc length. */
#include <math.h>
#include <stdio.h>
#include <tmk.h>

typedef struct { float x, y, z; } vec3; /* the points as an application holds them */

#define NKEYS 6
#define NSAMPLES 12

int main(void)
{
    /* Unevenly spaced keys around a set: uniform Catmull-Rom would loop or cusp between the close
     * ones; centripetal (alpha = 0.5) does not. */
    static const vec3 keys[NKEYS] = {{0, 2, 10}, {7, 2.5f, 7}, {7.5f, 3, 6}, {10, 2, 0}, {0, 1.5f, -10}, {-8, 2, 0}};
    tmk_curve_spec spec = {
        .kind = TMK_CURVE_CATMULL_ROM, .ends = TMK_ENDS_CLOSED, .alpha = 0.5, .dim = 3,
        .flags = TMK_CURVE_ARC_LENGTH, /* also the arc-length tables, for the constant speed below */
    };
    tmk_curve *path = NULL;
    tmk_status s = tmk_curve_create_f32(&spec, &keys[0].x, NKEYS, sizeof(vec3) / sizeof(float), &path);
    if (s != TMK_OK) {
        fprintf(stderr, "tmk_curve_create_f32: %s\n", tmk_status_string(s));
        return 1;
    }
    /* A closed curve has one segment per key; u runs over [0, nseg] and comes back to key 0. */
    const size_t nseg = tmk_curve_segments(path);
    float u[NSAMPLES];
    for (int i = 0; i < NSAMPLES; i++) u[i] = (float)nseg * (float)i / (NSAMPLES - 1);
    /* Position and tangent interleaved in one array of structs: out[1] = out[0] + 3, stride 6. */
    float frame[NSAMPLES][6];
    float *out[2] = {&frame[0][0], &frame[0][3]};
    if ((s = tmk_curve_eval_f32(path, u, NSAMPLES, 1, out, 6)) != TMK_OK) {
        fprintf(stderr, "tmk_curve_eval_f32: %s\n", tmk_status_string(s));
        tmk_curve_destroy(path);
        return 1;
    }
    float lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < NSAMPLES; i++) {
        const float *p = frame[i], *d = frame[i] + 3;
        const float len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        printf("u %5.2f  position (%7.3f %7.3f %7.3f)  looking (%6.3f %6.3f %6.3f)\n", u[i], p[0], p[1], p[2],
               d[0] / len, d[1] / len, d[2] / len);
        lo = p[1] < lo ? p[1] : lo;
        hi = p[1] > hi ? p[1] : hi;
    }
    printf("height between %.3f and %.3f; the path closes: start (%.3f %.3f %.3f), end (%.3f %.3f %.3f)\n", lo, hi,
           frame[0][0], frame[0][1], frame[0][2], frame[NSAMPLES - 1][0], frame[NSAMPLES - 1][1], frame[NSAMPLES - 1][2]);
    /* Constant speed: the same number of points, evenly spaced along the path. The gaps between
     * neighbours show the difference (uniform u bunches points where the keys are close). */
    float even[NSAMPLES][3];
    float *pos[1] = {&even[0][0]};
    if ((s = tmk_curve_sample_by_length_f32(path, NSAMPLES, 0, pos, 3)) != TMK_OK) {
        fprintf(stderr, "tmk_curve_sample_by_length_f32: %s\n", tmk_status_string(s));
        tmk_curve_destroy(path);
        return 1;
    }
    float gu[2] = {INFINITY, 0}, ga[2] = {INFINITY, 0};
    for (int i = 1; i < NSAMPLES; i++) {
        const float *a = frame[i - 1], *b = frame[i], *c = even[i - 1], *e = even[i];
        const float du = sqrtf((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
        const float da = sqrtf((e[0] - c[0]) * (e[0] - c[0]) + (e[1] - c[1]) * (e[1] - c[1]) + (e[2] - c[2]) * (e[2] - c[2]));
        gu[0] = du < gu[0] ? du : gu[0], gu[1] = du > gu[1] ? du : gu[1];
        ga[0] = da < ga[0] ? da : ga[0], ga[1] = da > ga[1] ? da : ga[1];
    }
    printf("length %.3f; gaps between neighbours: uniform u %.3f to %.3f, by arc length %.3f to %.3f\n",
           tmk_curve_length(path), gu[0], gu[1], ga[0], ga[1]);
    tmk_curve_destroy(path);
    return 0;
}
