// family_targets.cpp -- the row family of the target lines: rows a target names that the strategy matrix may lack.
#include "matrix.hpp"

namespace tb {

// Issue 3: direct and batched 4 channels, served and (what issue 3 wrote them for) forced general,
// at n = 512 and 4096; issue 6: f64 direct beside f32 at cfg.f64_sizes; on the best ISA only
// (--full: every ISA, the f64 rows come from the strategy matrix, and issue 8's direct on and off
// at n = 1, 4, 16).
void target_rows(Matrix &m, const Config &cfg, const Model &)
{
    const tmk_isa best = cfg.best();
    const std::vector<tmk_isa> isas = cfg.full ? cfg.isas : std::vector<tmk_isa>{best};
    for (tmk_isa isa : isas)
        for (size_t n : {(size_t)512, (size_t)4096})
            for (Kind k : {Kind::direct, Kind::direct_general, Kind::batched, Kind::batched_general}) {
                Row r = mk(k, n, isa);
                if (r.has_channels()) r.nch = 4;
                m.want(r);
            }
    if (!cfg.full)
        for (size_t n : cfg.f64_sizes) {
            m.want(mk(Kind::reference, n, TMK_ISA_SCALAR, 1, 0, Basis::catmull_rom, Prec::f64));
            m.want(mk(Kind::direct, n, best, 1, 0, Basis::catmull_rom, Prec::f64));
        }
    if (cfg.full)
        for (size_t n : {(size_t)1, (size_t)4, (size_t)16})
            for (tmk_isa isa : cfg.isas)
                for (Kind k : {Kind::direct, Kind::direct_general}) m.want(mk(k, n, isa));
}

} // namespace tb
