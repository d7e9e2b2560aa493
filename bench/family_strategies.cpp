// family_strategies.cpp -- the row family of the summary's tables: machine limits and every strategy x ISA x n.
#include <iterator>
#include <set>
#include "matrix.hpp"

namespace tb {
namespace {

// Every strategy at one n and precision on the given ISAs; stream limits and the peers only for
// float, the other bases only where asked.
void strategies(Matrix &m, size_t n, Prec p, const std::vector<tmk_isa> &isas, const std::vector<size_t> &channels,
                const std::vector<size_t> &entries, bool basis_rows, bool batched_general)
{
    if (p == Prec::f32) {
        std::set<size_t> stream_ch(channels.begin(), channels.end());
        stream_ch.insert(1);
        for (size_t c : stream_ch)
            for (Kind k : {Kind::stream, Kind::stream_nt}) {
                if (k == Kind::stream_nt && !stream_nontemporal_supported()) continue;
                m.want(mk(k, n, TMK_ISA_SCALAR, c));
            }
    }
    std::vector<Basis> bases = {Basis::catmull_rom};
    if (basis_rows) bases.insert(bases.end(), std::begin(other_bases), std::end(other_bases));
    for (Basis b : bases) m.want(mk(Kind::reference, n, TMK_ISA_SCALAR, 1, 0, b, p));
    for (tmk_isa isa : isas) {
        // Each basis as the library serves it, then forced through the general kernel.
        for (Kind k : {Kind::direct, Kind::direct_general})
            for (Basis b : bases) m.want(mk(k, n, isa, 1, 0, b, p));
        for (Kind k : {Kind::batched, Kind::batched_general}) {
            if (k == Kind::batched_general && !batched_general) continue;
            for (size_t c : channels) m.want(mk(k, n, isa, c, 0, Basis::catmull_rom, p));
        }
        for (size_t e : entries) m.want(mk(Kind::table, n, isa, 1, e, Basis::catmull_rom, p));
    }
    if (p == Prec::f32)
        for (Kind k : {Kind::naive_native, Kind::naive_baseline, Kind::glm}) {
#ifndef TMK_BENCH_HAVE_GLM
            if (k == Kind::glm) continue;
#endif
            m.want(mk(k, n));
        }
}

} // namespace

// The FMA peaks, then the strategy matrix over cfg.sizes on every ISA (the other bases at the
// smallest n); --full: float64 beside float32 at cfg.f64_sizes, and batched forced general.
void strategy_rows(Matrix &m, const Config &cfg, const Model &model)
{
    for (const FmaPeak &p : model.peaks) m.want(fma_row(p));
    for (size_t n : cfg.sizes)
        strategies(m, n, Prec::f32, cfg.isas, cfg.nchannels, cfg.entries, n == cfg.sizes.front(), cfg.full);
    if (cfg.full)
        for (size_t n : cfg.f64_sizes)
            strategies(m, n, Prec::f64, cfg.isas, cfg.f64_channels, cfg.f64_entries, false, false);
}

} // namespace tb
