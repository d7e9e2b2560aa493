// peer_curve.hpp -- the curve rows' yardsticks (peer_curve.cpp, built with -O3 -march=native).
#ifndef TMK_BENCH_PEER_CURVE_HPP
#define TMK_BENCH_PEER_CURVE_HPP
#include <cstddef>

// A plain loop over the library's own per-segment coefficients (same layout as the curve's).
void tmk_peer_curve_coeffs(const float *coef, size_t pad, size_t nseg, size_t dim, const float *u,
                           size_t n, float *out);
// The loop a user writes without tmk: segment, centripetal tangents per sample, Hermite.
void tmk_peer_curve_user(const float *p, size_t npoints, size_t dim, float alpha, const float *u,
                         size_t n, float *out);

#endif
