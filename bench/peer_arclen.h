// peer_arclen.h -- the arc-length code a user writes without tmk (bench/peer_arclen.c): the interface the harness calls.
#ifndef TMK_BENCH_PEER_ARCLEN_H
#define TMK_BENCH_PEER_ARCLEN_H
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// A centripetal-style Catmull-Rom curve (open ends, alpha in [0, 1]) through npoints interleaved
// points of dim (<= 16) floats, with a trapezoid table of the arc length per segment, each
// refined (doubling its steps) until its total moves by less than tol_rel * (chord length) / nseg;
// tol_rel = 2^-16 meets tmk's f32 bound (measured, see peer_arclen.c). NULL on failure.
typedef struct peer_arclen peer_arclen;
peer_arclen *peer_arclen_create(const float *points, size_t npoints, size_t dim, float alpha, double tol_rel);
void peer_arclen_destroy(peer_arclen *p);
double peer_arclen_length(const peer_arclen *p);
size_t peer_arclen_steps(const peer_arclen *p); // table entries over all segments
// u[i] with L(u[i]) = s[i] (s clamped to [0, length]): bisection on the segments' cumulative
// lengths, then on the segment's table, then linear interpolation between its two entries.
void peer_arclen_u_at_length(const peer_arclen *p, const float *s, float *u, size_t n);
// nout >= 2 points at arc lengths i * length / (nout - 1), interleaved (dim floats a point).
void peer_arclen_sample(const peer_arclen *p, size_t nout, float *out);

#ifdef __cplusplus
}
#endif
#endif
