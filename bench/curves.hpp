// curves.hpp -- the curve rows' curves: their specs, points made once a run, and the curve objects tmk makes of them.
#ifndef TMK_BENCH_CURVES_HPP
#define TMK_BENCH_CURVES_HPP
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>
#include "common.hpp"
#include "tmk.h"

namespace tb {

// The spec tmk_curve_create gets for a shape (flags 0: no arc-length tables).
inline tmk_curve_spec spec_of(Shape s, size_t dim)
{
    static const tmk_basis cr = tmk_basis_catmull_rom();
    tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, nullptr, 0, dim, 0};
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
class Curves {
    std::map<std::array<size_t, 3>, CurveEntry<float>> f32_;
    std::map<std::array<size_t, 3>, CurveEntry<double>> f64_;

    template <class S> std::map<std::array<size_t, 3>, CurveEntry<S>> &map_of();
    template <class S> static void make(CurveEntry<S> &e, Shape s, size_t dim, size_t npoints)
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
        const tmk_curve_spec sp = spec_of(s, dim);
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
    }
    template <class S> const CurveEntry<S> &get(Shape s, size_t dim, size_t npoints)
    {
        CurveEntry<S> &e = map_of<S>()[{(size_t)s, dim, npoints}];
        if (!e.curve) make(e, s, dim, npoints);
        return e;
    }
};
template <> inline std::map<std::array<size_t, 3>, CurveEntry<float>> &Curves::map_of<float>() { return f32_; }
template <> inline std::map<std::array<size_t, 3>, CurveEntry<double>> &Curves::map_of<double>() { return f64_; }

} // namespace tb
#endif
