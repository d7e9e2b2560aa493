// interleave.cpp -- the target comparisons timed as interleaved rounds: variants in turn, round after round, medians.
#include "interleave.hpp"
#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include "check.hpp"
#include "format.hpp"

namespace tb {
namespace {

// One contest's variant: its row, and k of its calls timed (CPU seconds) on arrays it holds;
// where its arrays start modulo 4 KiB (t, then each channel's knots and output).
struct Variant {
    Row row;
    std::function<double(long)> run;
    long calls = 1;
    std::string offsets;
};

template <class S> std::string page_offsets(const Io<S> &io)
{
    auto off = [](const void *p) { return fmt(" %03zx", (size_t)((uintptr_t)p % 4096)); };
    std::string s = io.t ? off(io.t) : "";
    for (size_t c = 0; c < io.ch.size(); c++) {
        for (int j = 0; j < 4; j++) s += off(io.ch[c].k[j]);
        s += off(io.out[c]);
    }
    return s;
}

Variant make_variant(Session &session, const Row &r)
{
    Variant v{r, nullptr, 1, ""};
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
        v.offsets = page_offsets(*io);
    });
    return v;
}

} // namespace

// Issue 14's rows at n = 1024 on each yardstick ISA (avx2, avx512): the library's forced general
// direct, Catmull-Rom as served and forced general batched 4 channels beside their intrinsics
// yardsticks, on malloc'd arrays (as users allocate) and staggered ones; every basis as served on
// malloc'd arrays (the per-kind targets); and for 4 KiB aliasing, the general and Catmull-Rom
// kernels and a loads-and-stores loop (the streaming limit's) in all three layouts.
std::vector<Row> yard_rows(const Config &cfg)
{
    std::vector<Row> v;
    auto at = [](Row r, Layout l) {
        r.layout = l;
        return r;
    };
    for (tmk_isa isa : cfg.yard_isas()) {
        for (Layout l : {Layout::malloc, Layout::staggered, Layout::page}) {
            for (Kind k : {Kind::direct_general, Kind::direct, Kind::yard_general, Kind::yard_catmull_rom})
                v.push_back(at(mk(k, 1024, isa), l));
            if (l == Layout::page) continue;
            v.push_back(at(mk(Kind::batched_general, 1024, isa, 4), l));
            v.push_back(at(mk(Kind::yard_batched, 1024, isa, 4), l));
        }
        for (Basis b : other_bases) v.push_back(at(mk(Kind::direct, 1024, isa, 1, 0, b), Layout::malloc));
    }
    if (!cfg.yard_isas().empty())
        for (Layout l : {Layout::malloc, Layout::staggered, Layout::page}) v.push_back(at(mk(Kind::stream, 1024), l));
    return v;
}

// Each contest is what one target line compares, on the contest ISAs (the best, or with --full
// every one), through the public entry points, so argument checks and recognition are included:
//   n = 1, 4, 16: Catmull-Rom with specialisation on and off (both below TMK_SPECIALIZE_MIN_N);
//   n = 512, 4096, 65536: direct and batched 4 channels, served and forced general; f64 direct
//     beside f32;
//   n = 1024: every built-in basis served and forced general, and, to tell the kernels' time from
//     the entry points', both kernels called straight from the ISA's table; glm::catmullRom's
//     loop; f64 direct; issue 14's yardsticks and layouts (yard_rows) and the FMA peaks;
//   the curve rows by n (10^4: with the 3-channel spline on the same u, the peers and each row's
//     streaming limit; 10^6: with their streaming limits; create at 10^3 points: a 10^6-point
//     create outlasts a round);
//   the other spline rows registered on those ISAs with the direct rows they are compared with;
//   n = 2^24: Catmull-Rom direct and batched 4 channels against the streaming limits.
// A row takes part in one contest only (the first that has it), so its rounds are one contest's.
std::vector<std::vector<Row>> contests(const Config &cfg, const std::vector<Row> &rows)
{
    std::vector<std::vector<Row>> out;
    const std::vector<tmk_isa> &isas = cfg.contest_isas;
    auto on = [&](const Row &r) { return !r.has_isa() || std::find(isas.begin(), isas.end(), r.isa) != isas.end(); };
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
    const std::vector<Row> yard = yard_rows(cfg);
    l1.insert(l1.end(), yard.begin(), yard.end());
    if (!yard.empty())
        for (const Row &r : rows)
            if (r.kind == Kind::fma_peak) l1.push_back(r);
    for (tmk_isa isa : isas) f64_beside(l1, 1024, isa);
    out.push_back(l1);
    // Curves by n, each n's rows with what they are compared with.
    std::map<size_t, std::vector<Row>> curves;
    for (const Row &r : rows)
        if (r.is_curve() && on(r) && !(r.is_create() && r.npoints > curve_points)) curves[r.n].push_back(r);
    for (const Row &r : rows)
        if (r.is_spline() && r.n == curve_n && on(r) && curves.count(r.n)) curves[r.n].insert(curves[r.n].begin(), r);
    // The streaming limits of the curve rows at 10^4 (no rows of their own: the share of each
    // row's limit is then taken within one contest).
    if (curves.count(curve_n)) {
        std::vector<Row> &c = curves[curve_n], limits;
        for (const Row &r : c) {
            if (r.kind != Kind::curve) continue;
            double f = 1;
            const Row s = r.stream_equivalent(f);
            limits.push_back(s);
            if (stream_nontemporal_supported()) limits.push_back(s.nontemporal());
        }
        c.insert(c.end(), limits.begin(), limits.end()); // duplicates go with the rule below
    }
    for (auto &kv : curves) out.push_back(kv.second);
    // Splines by the n of the direct row they are compared with, that direct row first.
    std::map<size_t, std::vector<Row>> by_direct;
    for (const Row &r : rows) {
        if (!r.is_spline() || !on(r) || (r.n == curve_n && curves.count(r.n))) continue;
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
    // --families: only the contests that time some row the chosen families wanted.
    if (!cfg.families.empty()) {
        std::set<std::string> wanted;
        for (const Row &r : rows) wanted.insert(r.name());
        std::vector<std::vector<Row>> some;
        for (const std::vector<Row> &c : out) {
            bool any = false;
            for (const Row &r : c) any = any || wanted.count(r.name());
            if (any) some.push_back(c);
        }
        out = some;
    }
    // One contest per row: drop the rows an earlier contest has.
    std::set<std::string> placed;
    for (std::vector<Row> &c : out) {
        std::vector<Row> keep;
        for (const Row &r : c)
            if (placed.insert(r.name()).second) keep.push_back(r);
        c = keep;
    }
    return out;
}

void run_interleaved(const Config &cfg, Session &session, const std::vector<Row> &rows, Results &res)
{
    if (cfg.rounds <= 0 || cfg.contest_isas.empty()) return;
    const double batch_s = cfg.round_ms * 1e-3;
    std::fprintf(stderr, "  interleaved rounds: %d, %.1f ms a variant each; contests done at n =", cfg.rounds, cfg.round_ms);
    for (const std::vector<Row> &contest : contests(cfg, rows)) {
        if (contest.empty()) continue;
        std::vector<Variant> vs;
        for (const Row &r : contest) {
            if (r.has_isa() && !tmk_isa_available(r.isa)) continue;
            vs.push_back(make_variant(session, r));
            res.offsets[r.name()] = vs.back().offsets;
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
                res.rounds[v.row.name()].push_back(t * 1e9 / ((double)v.calls * v.row.units()));
            }
        std::fprintf(stderr, " %zu", contest.front().n);
    }
    std::fprintf(stderr, "\n");
    session.pool.clear();
}

} // namespace tb
