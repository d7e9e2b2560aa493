// peer_curve.cpp -- what a user writes for interleaved centripetal curves without tmk: the yardsticks of the curve rows.
// Built with -O3 -march=native (bench/meson.build), as a user would build their own loop.
#include <cmath>
#include <cstddef>
#include "peer_curve.hpp"

// The same per-segment coefficients as the library's curve (a3 a2 a1 a0 of each coordinate,
// coefficient-major rows of pad floats, segment after segment), evaluated by the plain loop a
// user would write over them: clamp, floor, Horner per coordinate, interleaved out.
void tmk_peer_curve_coeffs(const float *coef, size_t pad, size_t nseg, size_t dim, const float *u,
                           size_t n, float *out)
{
    const float last = (float)(nseg - 1), top = (float)nseg;
    for (size_t i = 0; i < n; i++) {
        float x = u[i] < 0.0f ? 0.0f : u[i] > top ? top : u[i];
        float s = std::floor(x);
        if (s > last) s = last;
        const float t = x - s;
        const float *c = coef + (size_t)s * 4 * pad;
        for (size_t d = 0; d < dim; d++)
            out[i * dim + d] = ((c[d] * t + c[pad + d]) * t + c[2 * pad + d]) * t + c[3 * pad + d];
    }
}

// Without tmk at all: the segment of each u, the centripetal knots and tangents of its four
// points (Yuksel et al.'s formulation as users copy it), then the Hermite cubic. Open curve:
// segment s from p[s+1] to p[s+2]. Interleaved points and output.
void tmk_peer_curve_user(const float *p, size_t npoints, size_t dim, float alpha, const float *u,
                         size_t n, float *out)
{
    const size_t nseg = npoints - 3;
    for (size_t i = 0; i < n; i++) {
        float x = u[i] < 0.0f ? 0.0f : u[i] > (float)nseg ? (float)nseg : u[i];
        size_t s = (size_t)x;
        if (s > nseg - 1) s = nseg - 1;
        const float t = x - (float)s;
        const float *P0 = p + s * dim, *P1 = P0 + dim, *P2 = P1 + dim, *P3 = P2 + dim;
        float d2[3] = {0, 0, 0};
        for (size_t d = 0; d < dim; d++) {
            const float a = P1[d] - P0[d], b = P2[d] - P1[d], c = P3[d] - P2[d];
            d2[0] += a * a, d2[1] += b * b, d2[2] += c * c;
        }
        const float D0 = std::pow(d2[0], 0.5f * alpha), D1 = std::pow(d2[1], 0.5f * alpha),
                    D2 = std::pow(d2[2], 0.5f * alpha);
        const float t2 = t * t, t3 = t2 * t;
        const float h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
        for (size_t d = 0; d < dim; d++) {
            const float m1 = (P1[d] - P0[d]) / D0 - (P2[d] - P0[d]) / (D0 + D1) + (P2[d] - P1[d]) / D1;
            const float m2 = (P2[d] - P1[d]) / D1 - (P3[d] - P1[d]) / (D1 + D2) + (P3[d] - P2[d]) / D2;
            out[i * dim + d] = h00 * P1[d] + h10 * D1 * m1 + h01 * P2[d] + h11 * D1 * m2;
        }
    }
}
