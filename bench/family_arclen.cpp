// family_arclen.cpp -- the row family of arc length (issue 13): u at length, sampling by length, create with the tables, the user's peer.
#include "matrix.hpp"

namespace tb {

// On the best ISA (full: every ISA) the targets' case, centripetal Catmull-Rom, dim 3, 10^3
// points: sample_by_length at 10^4 points (and 10^6: dense, about 240 a piece) and u_at_length
// at 10^4 sorted s beside tmk_curve_eval at 10^4 sorted u (what the targets compare them with);
// random s and 10^6 s; f64; length_at at the curve rows' 10^4 sorted u, both precisions. Once,
// the peer's u at length and sampling at 10^4, and create per point with and without the tables.
void arclen_rows(Matrix &m, const Config &cfg, const Model &)
{
    const Shape cr = Shape::cr_centripetal;
    for (tmk_isa isa : cfg.full ? cfg.isas : std::vector<tmk_isa>{cfg.best()}) {
        m.want(mk_curve(Kind::curve, cr, 3, 0, curve_points, curve_n, true, isa));
        for (size_t n : {curve_n, curve_big}) m.want(mk_curve(Kind::arclen_sample, cr, 3, 0, curve_points, n, true, isa));
        for (size_t n : {curve_n, curve_big})
            for (bool sorted : {true, false}) m.want(mk_curve(Kind::arclen_u, cr, 3, 0, curve_points, n, sorted, isa));
        m.want(mk_curve(Kind::arclen_u, cr, 3, 0, curve_points, curve_n, true, isa, Prec::f64));
        m.want(mk_curve(Kind::arclen_sample, cr, 3, 0, curve_points, curve_n, true, isa, Prec::f64));
        for (Prec pr : {Prec::f32, Prec::f64}) m.want(mk_curve(Kind::arclen_at, cr, 3, 0, curve_points, curve_n, true, isa, pr));
    }
    m.want(mk_curve(Kind::arclen_peer_u, cr, 3, 0, curve_points, curve_n, true));
    m.want(mk_curve(Kind::arclen_peer_sample, cr, 3, 0, curve_points, curve_n, true));
    for (Kind k : {Kind::curve_create, Kind::arclen_create}) m.want(mk_curve(k, cr, 3, 0, curve_points, 0));
}

} // namespace tb
