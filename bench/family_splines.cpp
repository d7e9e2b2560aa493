// family_splines.cpp -- the row family of whole splines (issue 6), each after the direct row it is compared with.
#include "matrix.hpp"

namespace tb {
namespace {

// The spline rows on one ISA and precision: spline_eval with random and sorted u at 10^6
// parameters over 10^3 and 10^6 control values (Catmull-Rom, one channel and three; a Bezier
// step-3 chain), spline_sample over 4096 segments. sorted_only: the rows the targets name (sorted
// u; sampling at 256 per segment).
void splines(Matrix &m, tmk_isa isa, Prec p, bool sorted_only, bool batched)
{
    auto want = [&](const Row &r) {
        m.want(direct_of_spline(r));
        m.want(r);
    };
    const size_t n = 1000000;
    for (size_t np : {(size_t)1000, (size_t)1000000})
        for (bool sorted : {true, false}) {
            if (sorted_only && !sorted) continue;
            Row r = mk(Kind::spline_eval, n, isa, 1, 0, Basis::catmull_rom, p);
            r.npoints = np, r.sorted = sorted;
            want(r);
            if (!batched) continue;
            r.kind = Kind::spline_batched;
            r.nch = 3;
            want(r);
        }
    if (!sorted_only) {
        Row r = mk(Kind::spline_eval, n, isa, 1, 0, Basis::bezier, p);
        r.npoints = 1000, r.sorted = true; // 333 segments of step 3
        want(r);
    }
    for (size_t ps : {(size_t)16, (size_t)256}) {
        if (sorted_only && ps != 256) continue;
        Row r = mk(Kind::spline_sample, 4096 * ps + 1, isa, 1, 0, Basis::catmull_rom, p);
        r.npoints = 4096 + 3, r.per_segment = ps;
        want(r);
    }
}

} // namespace

// On the best ISA the rows the targets name, float only; --full: every spline row on every ISA,
// float64 too.
void spline_rows(Matrix &m, const Config &cfg, const Model &)
{
    for (tmk_isa isa : cfg.full ? cfg.isas : std::vector<tmk_isa>{cfg.best()}) {
        splines(m, isa, Prec::f32, !cfg.full, true);
        if (cfg.full) splines(m, isa, Prec::f64, false, false);
    }
}

} // namespace tb
