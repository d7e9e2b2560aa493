// interleave.cpp -- the target comparisons timed as interleaved rounds: variants in turn, round after round, medians.
#include "interleave.hpp"
#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include "check.hpp"

namespace tb {
namespace {

// One contest's variant: its row, and k of its calls timed (CPU seconds) on arrays it holds.
struct Variant {
    Row row;
    std::function<double(long)> run;
    long calls = 1;
};

Variant make_variant(Session &session, const Row &r)
{
    Variant v{r, nullptr};
    by_prec(r, [&](auto zero) {
        typedef decltype(zero) S;
        auto io = std::make_shared<const Io<S>>(io_for<S>(session, r));
        v.run = [r, io](long k) {
            if (r.is_tmk()) tmk_isa_select(r.isa);
            double t = 0;
            with_call(r, *io, [&](auto &&call) {
                const double t0 = cpu_seconds();
                for (long i = 0; i < k; i++) {
                    call();
                    benchmark::ClobberMemory();
                }
                t = cpu_seconds() - t0;
            });
            return t;
        };
        if (r.is_tmk()) tmk_isa_select(r.isa);
        check_once(session, r, *io);
    });
    return v;
}

} // namespace

// Each contest is what one target line compares, on the contest ISAs (the best, or with --full
// every one), through the public entry points, so argument checks and recognition are included:
//   n = 1, 4, 16: Catmull-Rom with specialisation on and off (both below TMK_SPECIALIZE_MIN_N);
//   n = 512, 4096, 65536: direct and batched 4 channels, served and forced general; f64 direct
//     beside f32;
//   n = 1024: every built-in basis served and forced general, and, to tell the kernels' time from
//     the entry points', both kernels called straight from the ISA's table; glm::catmullRom's
//     loop; f64 direct;
//   the spline rows registered on those ISAs with the direct rows they are compared with;
//   n = 2^24: Catmull-Rom direct and batched 4 channels against the streaming limits.
std::vector<std::vector<Row>> contests(const Config &cfg, const std::vector<Row> &rows)
{
    std::vector<std::vector<Row>> out;
    const std::vector<tmk_isa> &isas = cfg.contest_isas;
    for (size_t n : {(size_t)1, (size_t)4, (size_t)16}) {
        std::vector<Row> c;
        for (tmk_isa isa : isas)
            for (Kind k : {Kind::direct, Kind::direct_general}) c.push_back(mk(k, n, isa));
        out.push_back(c);
    }
    auto f64_beside = [&](std::vector<Row> &c, size_t n, tmk_isa isa) {
        if (std::find(cfg.f64_sizes.begin(), cfg.f64_sizes.end(), n) != cfg.f64_sizes.end())
            c.push_back(mk(Kind::direct, n, isa, 1, 0, Basis::catmull_rom, Prec::f64));
    };
    for (size_t n : {(size_t)512, (size_t)4096, (size_t)65536}) {
        std::vector<Row> c;
        for (tmk_isa isa : isas) {
            for (Kind k : {Kind::direct, Kind::direct_general}) c.push_back(mk(k, n, isa));
            for (Kind k : {Kind::batched, Kind::batched_general}) c.push_back(mk(k, n, isa, 4));
        }
        for (tmk_isa isa : isas) f64_beside(c, n, isa); // after the float rows: one pool group each
        out.push_back(c);
    }
    std::vector<Row> l1;
    for (tmk_isa isa : isas)
        for (Basis b : {Basis::catmull_rom, Basis::bezier, Basis::bspline, Basis::hermite, Basis::catmull_rom_deriv})
            for (Kind k : {Kind::direct, Kind::direct_general, Kind::kernel, Kind::kernel_general})
                l1.push_back(mk(k, 1024, isa, 1, 0, b));
#ifdef TMK_BENCH_HAVE_GLM
    l1.push_back(mk(Kind::glm, 1024));
#endif
    for (tmk_isa isa : isas) f64_beside(l1, 1024, isa);
    out.push_back(l1);
    // Splines by the n of the direct row they are compared with, that direct row first.
    std::map<size_t, std::vector<Row>> by_direct;
    for (const Row &r : rows) {
        if (!r.is_spline() || std::find(isas.begin(), isas.end(), r.isa) == isas.end()) continue;
        std::vector<Row> &c = by_direct[direct_of_spline(r).n];
        const Row d = direct_of_spline(r);
        bool have = false;
        for (const Row &x : c) have = have || x.name() == d.name();
        if (!have) c.insert(c.begin(), d);
        c.push_back(r);
    }
    for (auto &kv : by_direct) out.push_back(kv.second);
    std::vector<Row> mem;
    const size_t big = (size_t)1 << 24;
    for (tmk_isa isa : isas) mem.push_back(mk(Kind::direct, big, isa));
    for (tmk_isa isa : isas)
        for (Kind k : {Kind::batched, Kind::batched_general}) {
            const Row b = mk(k, big, isa, 4);
            if (b.bytes() <= cfg.max_bytes) mem.push_back(b);
        }
    mem.push_back(mk(Kind::stream, big));
    if (stream_nontemporal_supported()) mem.push_back(mk(Kind::stream_nt, big));
    if (mem.front().bytes() <= cfg.max_bytes) out.push_back(mem);
    return out;
}

void run_interleaved(const Config &cfg, Session &session, const std::vector<Row> &rows, Results &res)
{
    if (cfg.rounds <= 0 || cfg.contest_isas.empty()) return;
    const double batch_s = cfg.round_ms * 1e-3;
    std::fprintf(stderr, "  interleaved rounds: %d, %.1f ms a variant each; contests done at n =", cfg.rounds, cfg.round_ms);
    for (const std::vector<Row> &contest : contests(cfg, rows)) {
        std::vector<Variant> vs;
        for (const Row &r : contest) {
            if (r.is_tmk() && !tmk_isa_available(r.isa)) continue;
            vs.push_back(make_variant(session, r));
            Variant &v = vs.back();
            // Calls per batch: doubled until a batch takes batch_s (after a warm-up call).
            v.run(1);
            while (v.run(v.calls) < batch_s) v.calls *= 2;
        }
        // Round r starts at variant r mod V, so no variant always runs first or right after
        // another particular one.
        const size_t nv = vs.size();
        for (int round = 0; round < cfg.rounds; round++)
            for (size_t j = 0; j < nv; j++) {
                Variant &v = vs[(j + (size_t)round) % nv];
                const double t = v.run(v.calls);
                res.rounds[v.row.name()].push_back(t * 1e9 / ((double)v.calls * v.row.items()));
            }
        std::fprintf(stderr, " %zu", contest.front().n);
    }
    std::fprintf(stderr, "\n");
    session.pool.clear();
}

} // namespace tb
