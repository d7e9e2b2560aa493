// targets.cpp -- the issues' goals as one table, and each target line computed from this run: PASS, MISS or not measured.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>
#include "cpu.hpp"
#include "parts.hpp"

namespace tb {
namespace {

// What a target line measures; targets() computes the value of each.
enum class G {
    general_fma,
    general_speedup,
    general_speedup_sse2,
    stream_share,
    batched_512,
    batched_large,
    table_1000,
    spline_eval,
    spline_sample,
    f64_l1,
    served_catmull_rom,
    served_other,
    vs_glm,
    small_n,
    curve_vs_spline,
    curve_d1,
    curve_d2,
    curve_vs_coeffs,
    curve_vs_user,
    curve_stream,
    curve_create,
    arclen_sample,
    arclen_u,
    arclen_create,
    arclen_vs_peer,
    yard,
    served_shared,
    served_separate,
    general_fma_malloc,
};

// The issues' goals, written here and nowhere else: what a line compares ({name}s are filled in
// from the run: the ISA, n, ...), the goal, which side of it passes, and the unit. A new target:
// its G, its line here, and in targets() an add(G::..., {names}, value) that computes the value
// from the rows (values() or ratio() when it compares rows, so the line says where they came
// from); the rows it reads come from a row family (matrix.hpp).
struct Goal {
    G id;
    const char *issue;
    const char *what;
    double goal;
    bool at_most; // value <= goal passes; else value >= goal
    Unit unit;
};
// issue 14's goal for the basis-aware kinds on cores with separate add pipes: the gains of the
// README's Zen 5 run (interleaved rounds, avx512, n = 1024, served / forced general), by Basis.
const double zen5_gain[] = {1.75, 1.97, 1.63, 2.17, 1.76}; // catmull_rom bezier bspline hermite catmull_rom_deriv
const Goal goals[] = {
    // Issue 3: the general-matrix kernel (tmk_specialize(0)) against the FMA peak of its width
    // and the reference; the served kernels against bandwidth and each other.
    {G::general_fma, "3", "direct forced general, {isa}, n=1024: share of the {peak} bound (general formula)", 0.85,
     false, Unit::percent},
    {G::general_speedup, "3", "direct forced general, {isa}, n=1024: speed-up vs the reference", 40, false, Unit::times},
    {G::general_speedup_sse2, "3", "direct forced general, sse2, n=1024: speed-up vs the reference", 3, false, Unit::times},
    {G::stream_share, "3,8", "direct Catmull-Rom as served, {isa}, n=2^24: share of the streaming limit (same bytes)", 0.9,
     false, Unit::percent},
    {G::batched_512, "3", "batched 4 ch {how}, {isa}, n=512: time per channel-sample / direct's", 0.6, true, Unit::ratio},
    {G::batched_large, "3", "batched 4 ch {how}, {isa}, n={n}: time per channel-sample / direct's (not slower; {tie} tie)",
     tie, true, Unit::ratio},
    {G::table_1000, "3", "table 1000 entries, {isa}, n=1024: time per sample", 0.7, true, Unit::ns},
    // Issue 6: splines against direct SoA per sample, f64 against f32.
    {G::spline_eval, "6", "spline_eval{ch} sorted u, {points} points, {isa}: throughput / direct's at n={n}", 0.5, false,
     Unit::ratio},
    {G::spline_sample, "6", "spline_sample 256 per segment, {segments} segments, {isa}: time per output / direct's at n={n}",
     0.25, true, Unit::ratio},
    {G::f64_l1, "6", "direct f64, {isa}, n={n} ({bytes} of f64 arrays): samples per second / f32's", 0.45, false, Unit::ratio},
    // Issue 8: served kernels against the same call forced general, and glm.
    {G::served_catmull_rom, "8", "{basis} as served ({kernel}) / forced general, {isa}, n=1024: speed", 1.6, false,
     Unit::times},
    {G::served_other, "8", "{basis} as served ({kernel}) / forced general, {isa}, n=1024: speed", 1.3, false, Unit::times},
    {G::vs_glm, "8", "catmull_rom as served / glm::catmullRom loop, {isa}, n=1024: speed", 1.2, false, Unit::times},
    {G::small_n, "8", "n={n}, {isa}: time with specialisation on / off (not slower; {tie} tie)", tie, true, Unit::ratio},
    // Issue 12: curve objects, centripetal Catmull-Rom, dim 3, interleaved out, against the
    // 3-channel spline on the same u, their own value alone, the peers and the streaming limit.
    {G::curve_vs_spline, "12", "curve value, {case}, {isa}: time / spline_eval_batched 3 ch's, same u", 1.0,
     true, Unit::ratio},
    {G::curve_d1, "12", "curve value + d/du, one pass, {case}, {isa}: time / value's", 1.4, true, Unit::ratio},
    {G::curve_d2, "12", "curve value + d/du + d2/du2, one pass, {case}, {isa}: time / value's", 1.8, true,
     Unit::ratio},
    {G::curve_vs_coeffs, "12", "curve value, {case}, {isa}: speed / plain loop on its coefficients", 1.5, false,
     Unit::times},
    {G::curve_vs_user, "12", "curve value, {case}, {isa}: speed / user's loop without tmk", 4, false,
     Unit::times},
    {G::curve_stream, "12", "curve value, cr0.5 d3, 10^6 pts, 10^6 sorted u, {isa}: share of the streaming limit (same bytes: every block)",
     0.85, false, Unit::percent},
    {G::curve_create, "12", "curve_create cr0.5 d3, 10^3 pts, flags 0: time per point", 100, true, Unit::ns},
    // Issue 13: arc length on the same curve with its tables, against tmk_curve_eval on as many
    // sorted u, and against the user's trapezoid tables and bisection (bench/peer_arclen.c).
    {G::arclen_sample, "13", "sample_by_length 10^4 pts, value, {case}, {isa}: time / curve_eval's at 10^4 sorted u", 3,
     true, Unit::ratio},
    {G::arclen_u, "13", "u_at_length 10^4 sorted s, {case}, {isa}: time / curve_eval's at 10^4 sorted u", 3, true,
     Unit::ratio},
    {G::arclen_create, "13", "curve_create cr0.5 d3, 10^3 pts, TMK_CURVE_ARC_LENGTH: time per point", 1000, true, Unit::ns},
    {G::arclen_vs_peer, "13", "{call}, {case}, {isa}: speed / the user's trapezoid tables and bisection", 5, false,
     Unit::times},
    // Issue 14: every kernel within 5 % of a plain intrinsics yardstick of its formula; the
    // basis-aware kinds' gains on arrays as users allocate them, by the CPU's kind of FP pipes
    // (goal = the factor below times the line's named ratio); the general kernel at the FMA limit.
    {G::yard, "14", "{kernel}, {isa}, n=1024, {layout}: time / intrinsics yardstick's ({tie} tie)", tie, true,
     Unit::ratio},
    {G::served_shared, "14",
     "{basis} served/general, {isa}, n=1024, malloc: speed (shared FP pipes: 0.9 x {gops}/{ops} ops)",
     0.9, false, Unit::times},
    {G::served_separate, "14",
     "{basis} served/general, {isa}, n=1024, malloc: speed (own add pipes: Zen 5's {zen}x - 10%)", 0.9,
     false, Unit::times},
    {G::general_fma_malloc, "14", "direct forced general, {isa}, n=1024, malloc: share of the {peak} limit (same rounds)",
     0.85, false, Unit::percent},
};

const Goal &goal(G id)
{
    for (const Goal &g : goals)
        if (g.id == id) return g;
    std::abort(); // every G has its line in goals
}

typedef std::vector<std::pair<const char *, std::string>> Vars;

// what with each {name} replaced by its value in vars.
std::string fill(const char *what, const Vars &vars)
{
    std::string s = what;
    for (const auto &v : vars) {
        const std::string key = std::string("{") + v.first + "}";
        for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + v.second.size()))
            s.replace(at, key.size(), v.second);
    }
    if (s.find('{') != std::string::npos) {
        std::fprintf(stderr, "tmk_bench: target line \"%s\" has a name no value fills\n", s.c_str());
        std::abort();
    }
    return s;
}

std::string unit_str(double x, Unit u)
{
    if (!std::isfinite(x)) return "-";
    switch (u) {
    case Unit::times: return fmt("%.2fx", x);
    case Unit::percent: return fmt("%.0f%%", 100 * x);
    case Unit::ns: return fmt("%.3f ns", x);
    default: return fmt("%.2f", x);
    }
}

// Issue 12, on the best ISA: the targets' case (centripetal, dim 3, 10^3 points, 10^4 sorted u).
template <class Add, class Ratio, class Values> void curve_targets(const View &v, Add &add, Ratio &ratio, Values &values)
{
    const tmk_isa best = v.cfg.best();
    const std::string b = tmk_isa_name(best), cs = "cr0.5 d3, 10^3 pts, 10^4 sorted u";
    const Shape cr = Shape::cr_centripetal;
    auto curve = [&](int nd) { return mk_curve(Kind::curve, cr, 3, nd, curve_points, curve_n, true, best); };
    // Per call: the spline row's time is per channel-sample, 3 of them a point.
    const Row sp = curve_spline_row(best);
    add(G::curve_vs_spline, {{"case", cs}, {"isa", b}}, ratio(curve(0), sp) / (double)sp.nch);
    add(G::curve_d1, {{"case", cs}, {"isa", b}}, ratio(curve(1), curve(0)));
    add(G::curve_d2, {{"case", cs}, {"isa", b}}, ratio(curve(2), curve(0)));
    for (Kind k : {Kind::curve_peer_coeffs, Kind::curve_peer_user})
        add(k == Kind::curve_peer_coeffs ? G::curve_vs_coeffs : G::curve_vs_user, {{"case", cs}, {"isa", b}},
            ratio(mk_curve(k, cr, 3, 0, curve_points, curve_n), curve(0)));
    {
        // The bytes this call moves: u, the outputs and every segment's coefficient block. Its
        // sorted u (one a segment) skip 1/e of the blocks, but in gaps of one or two 64-byte lines
        // between lines read in order, which the hardware prefetchers fetch anyway: measured on
        // Zen 3, the call takes the time of u at every block's middle (all blocks) within 2-5 %,
        // while the same 63 % of blocks in runs of 632 (gaps of 368) take 20 % less. A stream of
        // the visited blocks alone, packed, moves bytes no kernel on these u can avoid moving.
        const Row c = mk_curve(Kind::curve, cr, 3, 0, curve_big, curve_big, true, best);
        double factor = 1;
        Row so = c.stream_equivalent(factor);
        so.every_block = true;
        const Row snt = so.nontemporal();
        std::vector<Row> rs = {c, so};
        if (stream_nontemporal_supported()) rs.push_back(snt);
        const auto val = values(rs);
        double lim = val(so);
        if (stream_nontemporal_supported()) lim = std::min(lim, val(snt));
        add(G::curve_stream, {{"isa", b}}, factor * lim / val(c));
    }
    {
        const Row cr_create = mk_curve(Kind::curve_create, cr, 3, 0, curve_points, 0);
        add(G::curve_create, {}, values({cr_create})(cr_create));
    }
}

// Issue 13, on the best ISA: the targets' case (centripetal, dim 3, 10^3 points, 10^4 outputs).
template <class Add, class Ratio, class Values> void arclen_targets(const View &v, Add &add, Ratio &ratio, Values &values)
{
    const tmk_isa best = v.cfg.best();
    const std::string b = tmk_isa_name(best), cs = "cr0.5 d3, 10^3 pts";
    const Shape cr = Shape::cr_centripetal;
    auto row = [&](Kind k, bool isa) { return mk_curve(k, cr, 3, 0, curve_points, curve_n, true, isa ? best : TMK_ISA_SCALAR); };
    const Row eval = row(Kind::curve, true), sample = row(Kind::arclen_sample, true), u = row(Kind::arclen_u, true);
    add(G::arclen_sample, {{"case", cs}, {"isa", b}}, ratio(sample, eval));
    add(G::arclen_u, {{"case", cs}, {"isa", b}}, ratio(u, eval));
    const Row create = mk_curve(Kind::arclen_create, cr, 3, 0, curve_points, 0);
    add(G::arclen_create, {}, values({create})(create));
    add(G::arclen_vs_peer, {{"call", "u_at_length 10^4 sorted s"}, {"case", cs}, {"isa", b}},
        ratio(row(Kind::arclen_peer_u, false), u));
    add(G::arclen_vs_peer, {{"call", "sample_by_length 10^4 pts"}, {"case", cs}, {"isa", b}},
        ratio(row(Kind::arclen_peer_sample, false), sample));
}

// Issue 14, from the interleaved rounds (the yardstick rows run nowhere else).
template <class Add, class Ratio, class Values> void yard_targets(const View &v, Add &add, Ratio &ratio, Values &values)
{
    auto at = [](Row r, Layout l) {
        r.layout = l;
        return r;
    };
    const std::vector<tmk_isa> yisas = v.cfg.yard_isas();
    for (tmk_isa isa : yisas)
        for (Layout l : {Layout::malloc, Layout::staggered}) {
            const std::string in = tmk_isa_name(isa), ln = layout_name(l);
            add(G::yard, {{"kernel", "direct general (forced)"}, {"isa", in}, {"layout", ln}},
                ratio(at(mk(Kind::direct_general, 1024, isa), l), at(mk(Kind::yard_general, 1024, isa), l)));
            add(G::yard, {{"kernel", "direct Catmull-Rom (served)"}, {"isa", in}, {"layout", ln}},
                ratio(at(mk(Kind::direct, 1024, isa), l), at(mk(Kind::yard_catmull_rom, 1024, isa), l)));
            add(G::yard, {{"kernel", "batched 4 ch general (forced)"}, {"isa", in}, {"layout", ln}},
                ratio(at(mk(Kind::batched_general, 1024, isa, 4), l), at(mk(Kind::yard_batched, 1024, isa, 4), l)));
        }
    if (yisas.empty()) return;
    // The basis-aware kinds at the best yardstick ISA, on malloc'd arrays.
    const tmk_isa best = yisas.back();
    const std::string b = tmk_isa_name(best);
    const Row g = at(mk(Kind::direct_general, 1024, best), Layout::malloc);
    const double gops = v.model.direct.at(TMK_KIND_GENERAL).fp_ops();
    const bool separate = cpu_id().separate_add_pipes();
    for (Basis bs : all_bases) {
        const Row d = at(mk(Kind::direct, 1024, best, 1, 0, bs), Layout::malloc);
        const tmk_kind k = v.model.kind_of(d);
        const double ops = v.model.direct.at(k).fp_ops(), zen = zen5_gain[(int)bs];
        Vars vars = {{"basis", basis_name(bs)}, {"isa", b}};
        if (separate) {
            vars.push_back({"zen", fmt("%.2f", zen)});
            add(G::served_separate, vars, ratio(g, d), zen);
        } else {
            vars.push_back({"gops", fmt("%g", gops)}), vars.push_back({"ops", fmt("%g", ops)});
            add(G::served_shared, vars, ratio(g, d), gops / ops);
        }
    }
    for (tmk_isa isa : yisas) {
        const int p = v.model.peak_for(isa);
        if (p < 0 || v.model.peaks[(size_t)p].isa != isa) continue;
        const Row f = fma_row(v.model.peaks[(size_t)p]), dg = at(mk(Kind::direct_general, 1024, isa), Layout::malloc);
        const auto val = values({f, dg});
        add(G::general_fma_malloc, {{"isa", tmk_isa_name(isa)}, {"peak", v.model.peaks[(size_t)p].name}},
            v.model.direct.at(TMK_KIND_GENERAL).fma_class() * val(f) / val(dg));
    }
}

} // namespace

// Every target of the goals table, computed from this run's measurements. The issue-8 ratios
// (and the n = 2^24 bandwidth share) come from the interleaved rounds when they ran.
std::vector<Target> targets(const View &v)
{
    std::vector<Target> t;
    const tmk_isa best = v.cfg.best();
    const std::string b = tmk_isa_name(best), tie_pct = fmt("%.0f%%", 100 * (tie - 1));
    // Lines computed with values() or ratio() name the rows they compare, so the table can say
    // where the values came from; the others read the google-benchmark rows.
    std::vector<Row> used;
    // scale: for goals stated as a factor of a ratio the run computes (issue 14's), that ratio.
    auto add = [&](G id, Vars vars, double value, double scale = 1) {
        const Goal &g = goal(id);
        bool rounds = !used.empty();
        for (const Row &r : used) rounds = rounds && v.res.rounds.count(r.name());
        vars.push_back({"tie", tie_pct});
        t.push_back({g.issue, fill(g.what, vars), value, g.goal * scale, g.at_most, g.unit, rounds ? "rounds" : "rows"});
        used.clear();
    };
    // One kind of measurement a line: the interleaved rounds when every row the line compares ran
    // there, else the google-benchmark rows for all of them (never one of each: the two are taken
    // minutes apart on a shared machine, so a mixed ratio measures the machine as much as tmk).
    auto values = [&](const std::vector<Row> &rows) {
        bool rounds = true;
        for (const Row &r : rows) {
            used.push_back(r);
            rounds = rounds && v.res.rounds.count(r.name());
        }
        return [&v, rounds](const Row &r) { return rounds ? v.nsi(r) : v.ns(r); };
    };
    auto ratio = [&](const Row &a, const Row &b) {
        used.push_back(a), used.push_back(b);
        return v.ratio(a, b);
    };
    auto has = [&](tmk_isa isa) { return std::find(v.cfg.isas.begin(), v.cfg.isas.end(), isa) != v.cfg.isas.end(); };
    const Row ref = mk(Kind::reference, 1024);

    // Issue 3.
    auto fma_share = [&](tmk_isa isa) {
        const int p = v.model.peak_for(isa);
        if (p < 0) return (double)NAN;
        return v.model.direct.at(TMK_KIND_GENERAL).fma_class() * v.ns(fma_row(v.model.peaks[(size_t)p])) /
               v.ns(mk(Kind::direct_general, 1024, isa));
    };
    auto peak_name = [&](tmk_isa isa) {
        const int p = v.model.peak_for(isa);
        return p < 0 ? std::string("FMA") : std::string(v.model.peaks[(size_t)p].name);
    };
    std::vector<tmk_isa> fma_isas = {best};
    if (best != TMK_ISA_AVX2 && has(TMK_ISA_AVX2)) fma_isas.push_back(TMK_ISA_AVX2);
    for (tmk_isa isa : fma_isas) add(G::general_fma, {{"isa", tmk_isa_name(isa)}, {"peak", peak_name(isa)}}, fma_share(isa));
    add(G::general_speedup, {{"isa", b}}, v.ns(ref) / v.ns(mk(Kind::direct_general, 1024, best)));
    if (has(TMK_ISA_SSE2))
        add(G::general_speedup_sse2, {}, v.ns(ref) / v.ns(mk(Kind::direct_general, 1024, TMK_ISA_SSE2)));
    const size_t big = (size_t)1 << 24;
    {
        const Row so = mk(Kind::stream, big), snt = mk(Kind::stream_nt, big), dr = mk(Kind::direct, big, best);
        const auto val = values({so, snt, dr});
        add(G::stream_share, {{"isa", b}}, std::min(val(so), val(snt)) / val(dr));
    }
    // Per channel-sample against direct per sample: as served, and as issue 3 wrote it, for the
    // general kernel (forced general, where the batched call shares the weights t*M).
    for (bool general : {false, true})
        for (size_t n : v.cfg.matrix_sizes) {
            if (n != 512 && n < 4096) continue;
            const Row bt = mk(general ? Kind::batched_general : Kind::batched, n, best, 4);
            const Row dr = mk(general ? Kind::direct_general : Kind::direct, n, best);
            used.clear();
            const double r = ratio(bt, dr);
            if (!std::isfinite(r) && (general || n != 512)) continue;
            const std::string how = general ? "forced general" : "as served";
            if (n == 512)
                add(G::batched_512, {{"how", how}, {"isa", b}}, r);
            else
                add(G::batched_large, {{"how", how}, {"isa", b}, {"n", count_str(n)}}, r);
        }
    add(G::table_1000, {{"isa", b}}, v.ns(mk(Kind::table, 1024, best, 1, 1000)));

    // Issue 6.
    for (const Row &r : v.rows) {
        if (!r.is_spline() || r.isa != best || r.prec != Prec::f32 || r.basis != Basis::catmull_rom) continue;
        if (r.name() == curve_spline_row(best).name()) continue; // the curve rows' yardstick (issue 12)
        used.clear();
        const double d_over_s = ratio(direct_of_spline(r), r);
        if (r.kind != Kind::spline_sample && r.sorted)
            add(G::spline_eval,
                {{"ch", r.kind == Kind::spline_batched ? fmt(" %zu ch", r.nch) : ""}, {"points", count_str(r.npoints)},
                 {"isa", b}, {"n", count_str(r.n)}},
                d_over_s);
        if (r.kind == Kind::spline_sample && r.per_segment == 256)
            add(G::spline_sample,
                {{"segments", std::to_string(r.nseg())}, {"isa", b}, {"n", count_str(direct_of_spline(r).n)}},
                1 / d_over_s);
    }
    // "At L1": n = 512 fits both precisions' arrays (12 and 24 KiB); n = 1024's f64 arrays are 48 KiB.
    for (size_t n : v.cfg.f64_sizes) {
        if (n > 1024) continue;
        const Row d64 = mk(Kind::direct, n, best, 1, 0, Basis::catmull_rom, Prec::f64);
        add(G::f64_l1, {{"isa", b}, {"n", std::to_string(n)}, {"bytes", bytes_str(d64.bytes())}},
            ratio(mk(Kind::direct, n, best), d64));
    }

    // Issue 8.
    for (Basis bs : all_bases) {
        const Row d = mk(Kind::direct, 1024, best, 1, 0, bs), g = mk(Kind::direct_general, 1024, best, 1, 0, bs);
        add(bs == Basis::catmull_rom ? G::served_catmull_rom : G::served_other,
            {{"basis", basis_name(bs)}, {"kernel", tmk_kind_name(v.model.kind_of(d))}, {"isa", b}}, ratio(g, d));
    }
    add(G::vs_glm, {{"isa", b}}, ratio(mk(Kind::glm, 1024), mk(Kind::direct, 1024, best)));
    for (size_t n : {(size_t)1, (size_t)4, (size_t)16})
        add(G::small_n, {{"n", std::to_string(n)}, {"isa", b}}, ratio(mk(Kind::direct, n, best), mk(Kind::direct_general, n, best)));
    curve_targets(v, add, ratio, values);
    arclen_targets(v, add, ratio, values);
    yard_targets(v, add, ratio, values);
    return t;
}

void print_targets(const std::vector<Target> &ts, const View &v)
{
    std::printf("\n==== Targets (issues 3, 6, 8, 12, 13, 14), computed from this run on %s\n"
                "(rounds: medians of the %d interleaved rounds; rows: the google-benchmark rows above)\n",
                cpu_id().tag().c_str(), v.cfg.rounds);
    size_t pass = 0, miss = 0;
    for (const Target &t : ts) {
        const char *verdict = !t.measured() ? "not measured" : t.pass() ? "PASS" : "MISS";
        if (t.measured()) (t.pass() ? pass : miss)++;
        std::printf("  [%-3s] %-100s %9s  %s %-8s %-6s %s\n", t.issue.c_str(), t.what.c_str(), unit_str(t.value, t.unit).c_str(),
                    t.at_most ? "<=" : ">=", unit_str(t.goal, t.unit).c_str(), t.source, verdict);
    }
    std::printf("  %zu PASS, %zu MISS, %zu not measured\n", pass, miss, ts.size() - pass - miss);
}

} // namespace tb
