// curves.hpp -- the curve rows' curves: their specs, points made once a run, and the curve objects tmk makes of them.
#ifndef TMK_BENCH_CURVES_HPP
#define TMK_BENCH_CURVES_HPP
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>
#include "common.hpp"
#include "peer_arclen.h"
#include "tmk.h"

namespace tb {

// The spec tmk_curve_create gets for a shape (flags 0: no arc-length tables; the arc-length rows
// pass TMK_CURVE_ARC_LENGTH).
inline tmk_curve_spec spec_of(Shape s, size_t dim, unsigned flags = 0)
{
    static const tmk_basis cr = tmk_basis_catmull_rom();
    tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, nullptr, 0, dim, flags};
    switch (s) {
    case Shape::cr_uniform: sp.alpha = 0.0; break;
    case Shape::bspline: sp.kind = TMK_CURVE_BSPLINE; break;
    case Shape::bezier: sp.kind = TMK_CURVE_BEZIER; break;
    case Shape::hermite: sp.kind = TMK_CURVE_HERMITE; break;
    case Shape::basis: sp.kind = TMK_CURVE_BASIS, sp.basis = &cr, sp.step = 1; break;
    default: break;
    }
    return sp;
}

template <class S> struct CurveEntry {
    std::vector<S> points; // interleaved, dim a point
    tmk_curve *curve = nullptr;
};

// Every curve the rows use, made on first use and kept for the whole run (a 10^6-point curve's
// create takes tens of milliseconds; the rows time create separately). Points are random in
// [-1,1)^dim, fixed seeds, no two consecutive ones equal (centripetal knots need distinct points).
// The same points with spec flags TMK_CURVE_ARC_LENGTH make the arc-length rows' curve; the
// peer's tables (peer_arclen.c) are built once from the float points too.
class Curves {
    typedef std::array<size_t, 4> Key; // shape, dim, points, flags
    std::map<Key, CurveEntry<float>> f32_;
    std::map<Key, CurveEntry<double>> f64_;
    std::map<Key, peer_arclen *> peers_;

    template <class S> std::map<Key, CurveEntry<S>> &map_of();
    template <class S> static void make(CurveEntry<S> &e, Shape s, size_t dim, size_t npoints, unsigned flags)
    {
        Rng r(4000 + 64 * (uint64_t)s + dim);
        e.points.resize(npoints * dim);
        for (size_t i = 0; i < npoints; i++) {
            S *p = e.points.data() + i * dim;
            for (bool same = true; same;) {
                same = i > 0;
                for (size_t d = 0; d < dim; d++) {
                    p[d] = r.sym_as<S>();
                    same = same && p[d] == p[d - dim];
                }
            }
        }
        const tmk_curve_spec sp = spec_of(s, dim, flags);
        const tmk_status st = sizeof(S) == 4 ? tmk_curve_create_f32(&sp, (const float *)(const void *)e.points.data(),
                                                                     npoints, dim, &e.curve)
                                             : tmk_curve_create_f64(&sp, (const double *)(const void *)e.points.data(),
                                                                    npoints, dim, &e.curve);
        if (st != TMK_OK) {
            std::fprintf(stderr, "tmk_bench: tmk_curve_create (%s, dim %zu, %zu points) returned %s\n", shape_name(s), dim,
                         npoints, tmk_status_string(st));
            std::exit(2);
        }
    }

  public:
    Curves() = default;
    Curves(const Curves &) = delete;
    Curves &operator=(const Curves &) = delete;
    ~Curves()
    {
        for (auto &e : f32_) tmk_curve_destroy(e.second.curve);
        for (auto &e : f64_) tmk_curve_destroy(e.second.curve);
        for (auto &p : peers_) peer_arclen_destroy(p.second);
    }
    template <class S> const CurveEntry<S> &get(Shape s, size_t dim, size_t npoints, unsigned flags = 0)
    {
        CurveEntry<S> &e = map_of<S>()[{(size_t)s, dim, npoints, flags}];
        if (!e.curve) make(e, s, dim, npoints, flags);
        return e;
    }
    // The peer's tables to the tolerance that meets tmk's f32 bound (peer_arclen.c: 2^-16).
    const peer_arclen *peer(Shape s, size_t dim, size_t npoints)
    {
        peer_arclen *&p = peers_[{(size_t)s, dim, npoints, 0}];
        if (!p) {
            const CurveEntry<float> &e = get<float>(s, dim, npoints);
            p = peer_arclen_create(e.points.data(), npoints, dim, (float)spec_of(s, dim).alpha, 0x1p-16);
            if (!p) {
                std::fprintf(stderr, "tmk_bench: peer_arclen_create (%s, dim %zu, %zu points) failed\n", shape_name(s), dim,
                             npoints);
                std::exit(2);
            }
        }
        return p;
    }
};
template <> inline std::map<Curves::Key, CurveEntry<float>> &Curves::map_of<float>() { return f32_; }
template <> inline std::map<Curves::Key, CurveEntry<double>> &Curves::map_of<double>() { return f64_; }

} // namespace tb
#endif
