// tables_arclen.cpp -- the summary's arc-length section (issue 13): per-point times, the user's peer with its measured accuracy, create, and the spacing uniform u gives.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
#include "arclen_check.h"
#include "curves.hpp"
#include "parts.hpp"

namespace tb {
namespace {

std::string arclen_label(const Row &r)
{
    const std::string f = r.prec == Prec::f64 ? " f64" : "";
    if (r.kind == Kind::arclen_sample) return "sample_by_length" + f + ", value, " + count_str(r.n) + " points";
    if (r.kind == Kind::arclen_at) return "length_at" + f + ", " + count_str(r.n) + (r.sorted ? " sorted" : " random") + " u";
    if (r.kind == Kind::curve) return "curve_eval" + f + ", value, " + count_str(r.n) + (r.sorted ? " sorted" : " random") + " u";
    return "u_at_length" + f + ", " + count_str(r.n) + (r.sorted ? " sorted" : " random") + " s";
}

// The worst of tmk's and the peer's u at length over tmk.h's f32 bound, on 10^4 random s over
// the targets' curve, from tests/arclen_ref.h's exact curve; and the spacing error of 10^3 points
// at uniform u and by length on the same curve (random points: an uneven path), in exact arc
// length (chords would measure the corners: about one point a segment cuts them).
struct Measured {
    double tmk_worst = NAN, peer_worst = NAN, uniform_spacing = NAN, length_spacing = NAN;
    size_t peer_entries = 0;
};
Measured measure()
{
    Measured m;
    const Shape cr = Shape::cr_centripetal;
    Curves cs;
    const CurveEntry<float> &e = cs.get<float>(cr, 3, curve_points, TMK_CURVE_ARC_LENGTH);
    const peer_arclen *peer = cs.peer(cr, 3, curve_points);
    m.peer_entries = peer_arclen_steps(peer);
    const tmk_curve_spec sp = spec_of(cr, 3);
    tb_arclen_ref *ref = tb_arclen_ref_new(&sp, e.points.data(), nullptr, curve_points);
    if (!ref) return m;
    const double length = tmk_curve_length(e.curve);
    std::vector<float> s(curve_n), u(curve_n);
    spline_u_values(s.data(), curve_n, curve_points - 3);
    for (float &x : s) x = (float)((double)x * length / (double)(curve_points - 3));
    if (tmk_curve_u_at_length_f32(e.curve, s.data(), u.data(), curve_n) == TMK_OK)
        m.tmk_worst = tb_arclen_u_worst(ref, 0, s.data(), u.data(), curve_n, 1);
    peer_arclen_u_at_length(peer, s.data(), u.data(), curve_n);
    m.peer_worst = tb_arclen_u_worst(ref, 0, s.data(), u.data(), curve_n, 1);
    // 10^3 points: at uniform u, and at the u sample_by_length evaluates the curve at (u_at_length
    // of i length / 999, the ends exact: tests/arclen.c holds the two to the same bits).
    const size_t np = 1000, nseg = curve_points - 3;
    std::vector<float> uu(np), t(np);
    for (size_t i = 0; i < np; i++) uu[i] = (float)((double)i * (double)nseg / (double)(np - 1));
    m.uniform_spacing = tb_spacing_error(ref, uu.data(), np);
    const float step = (float)length / (float)(np - 1);
    for (size_t i = 0; i < np; i++) t[i] = (float)i * step;
    if (tmk_curve_u_at_length_f32(e.curve, t.data(), uu.data(), np) == TMK_OK) {
        uu[0] = 0, uu[np - 1] = (float)nseg;
        m.length_spacing = tb_spacing_error(ref, uu.data(), np);
    }
    tb_arclen_ref_free(ref);
    return m;
}

} // namespace

void print_arclen(const View &v)
{
    bool any = false;
    for (const Row &r : v.rows) any = any || r.is_arclen();
    if (!any) return;
    std::printf("\nArc length (issue 13): curves made with TMK_CURVE_ARC_LENGTH, centripetal Catmull-Rom, dim 3, %s\n"
                "points, ns per output (u, or a point of dim 3; interleaved medians where the rounds ran, else the\n"
                "rows), beside tmk_curve_eval's value at 10^4 sorted u on the same curve.\n",
                count_str(curve_points).c_str());
    const Shape cr = Shape::cr_centripetal;
    for (tmk_isa isa : v.cfg.isas) {
        const Row eval = mk_curve(Kind::curve, cr, 3, 0, curve_points, curve_n, true, isa);
        const double e = v.nsi(eval);
        bool have = false;
        for (const Row &r : v.rows) have = have || (r.is_arclen() && r.has_isa() && r.isa == isa);
        if (!have) continue;
        std::printf("  %s                                            ns/output   / curve_eval's\n", tmk_isa_name(isa));
        std::printf("    %-48s %8s\n", arclen_label(eval).c_str(), ns_str(e).c_str());
        for (const Row &r : v.rows) {
            if (!r.is_arclen() || !r.has_isa() || r.isa != isa) continue;
            const double t = v.nsi(r);
            std::printf("    %-48s %8s   %.2fx\n", arclen_label(r).c_str(), ns_str(t).c_str(), t / e);
        }
    }
    const tmk_isa best = v.cfg.best();
    const Measured m = measure();
    for (Kind k : {Kind::arclen_peer_u, Kind::arclen_peer_sample}) {
        const Row p = mk_curve(k, cr, 3, 0, curve_points, curve_n, true);
        const Row t = mk_curve(k == Kind::arclen_peer_u ? Kind::arclen_u : Kind::arclen_sample, cr, 3, 0, curve_points,
                               curve_n, true, best);
        if (!std::isfinite(v.nsi(p))) continue;
        std::printf("  peer %-56s %8s ns: tmk (%s) is %.2fx as fast\n",
                    k == Kind::arclen_peer_u ? "u at length, 10^4 sorted s" : "sampling by length, 10^4 points",
                    ns_str(v.nsi(p)).c_str(), tmk_isa_name(best), v.nsi(p) / v.nsi(t));
    }
    std::printf("  peer: bench/peer_arclen.c, the user's own Catmull-Rom coefficients, trapezoid tables refined to\n"
                "    2^-16 of the mean chord a segment (%zu entries, %.0f a segment), bisection, -O3 -march=native.\n"
                "  accuracy on 10^4 random s, worst |L(u) - s| over tmk.h's f32 bound (2^-18 length + ulp(u) v; > 1\n"
                "    misses), against tests/arclen_ref.h's exact curve: tmk %.3f, peer %.3f\n",
                m.peer_entries, (double)m.peer_entries / (double)(curve_points - 3), m.tmk_worst, m.peer_worst);
    const double c0 = v.nsi(mk_curve(Kind::curve_create, cr, 3, 0, curve_points, 0));
    const double c1 = v.nsi(mk_curve(Kind::arclen_create, cr, 3, 0, curve_points, 0));
    std::printf("  create and destroy, %s points, ns per point: flags 0 %s, TMK_CURVE_ARC_LENGTH %s (the tables add %s)\n",
                count_str(curve_points).c_str(), ns_str(c0).c_str(), ns_str(c1).c_str(), ns_str(c1 - c0).c_str());
    std::printf("  spacing of 1000 points on this curve (random points: an uneven path), the largest |gap - mean gap|\n"
                "    over the mean gap, gaps the exact arc length between neighbours: uniform u %.3g, sample_by_length %.3g\n",
                m.uniform_spacing, m.length_spacing);
}

} // namespace tb
