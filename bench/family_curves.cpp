// family_curves.cpp -- the row family of curve objects (issue 12): eval, create, the peers and the curves' streaming limits.
#include "matrix.hpp"

namespace tb {
namespace {

// The curve rows on one ISA: the targets' case (centripetal Catmull-Rom, dim 3, 10^3 points,
// 10^4 sorted u, value and one and two derivatives) beside the 3-channel spline on the same u;
// random u; dim 1 and 4; every other shape; f64; then 10^6 points and u after their streaming
// limits. full: f64 with derivatives and random u too.
void curves(Matrix &m, tmk_isa isa, bool full)
{
    const Shape cr = Shape::cr_centripetal;
    m.want(curve_spline_row(isa));
    for (int nd = 0; nd <= 2; nd++) m.want(mk_curve(Kind::curve, cr, 3, nd, curve_points, curve_n, true, isa));
    m.want(mk_curve(Kind::curve, cr, 3, 0, curve_points, curve_n, false, isa));
    for (size_t dim : {(size_t)1, (size_t)4}) m.want(mk_curve(Kind::curve, cr, dim, 0, curve_points, curve_n, true, isa));
    for (Shape s : all_shapes)
        if (s != cr) m.want(mk_curve(Kind::curve, s, 3, 0, curve_points, curve_n, true, isa));
    m.want(mk_curve(Kind::curve, cr, 3, 0, curve_points, curve_n, true, isa, Prec::f64));
    if (full) {
        m.want(mk_curve(Kind::curve, cr, 3, 2, curve_points, curve_n, true, isa, Prec::f64));
        m.want(mk_curve(Kind::curve, cr, 3, 0, curve_points, curve_n, false, isa, Prec::f64));
    }
    // The limit for the blocks the u visit (the target's), and for every block (what a sweep of
    // the whole coefficient array takes: sorted u skip about 1/e of the blocks, one or two at a time).
    for (bool every : {false, true})
        for (Kind k : {Kind::curve_stream, Kind::curve_stream_nt}) {
            if (k == Kind::curve_stream_nt && !stream_nontemporal_supported()) continue;
            Row r = mk_curve(k, cr, 3, 0, curve_big, curve_big, false);
            r.every_block = every;
            m.want(r);
        }
    for (bool sorted : {true, false}) m.want(mk_curve(Kind::curve, cr, 3, 0, curve_big, curve_big, sorted, isa));
}

} // namespace

// On the best ISA (full: every ISA) the curve rows; once, the peers on the targets' case (float,
// their own flags) and create per point: every shape at 10^3 points, centripetal at 10^6 and f64.
void curve_rows(Matrix &m, const Config &cfg, const Model &)
{
    for (tmk_isa isa : cfg.full ? cfg.isas : std::vector<tmk_isa>{cfg.best()}) curves(m, isa, cfg.full);
    const Shape cr = Shape::cr_centripetal;
    for (Kind k : {Kind::curve_peer_coeffs, Kind::curve_peer_user}) m.want(mk_curve(k, cr, 3, 0, curve_points, curve_n));
    for (Shape s : all_shapes) m.want(mk_curve(Kind::curve_create, s, 3, 0, curve_points, 0));
    m.want(mk_curve(Kind::curve_create, cr, 3, 0, curve_big, 0));
    m.want(mk_curve(Kind::curve_create, cr, 3, 0, curve_points, 0, true, TMK_ISA_SCALAR, Prec::f64));
}

} // namespace tb
