// tradeoff.cpp -- the lookup-table tradeoff: operation counts, accuracy against tests/contract.h, time, and the verdict.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
#include "oracle.hpp"
#include "parts.hpp"

namespace tb {
namespace {

// ---- Operation counts ----------------------------------------------------------------------

struct Claim {
    double mul, add;
};

std::string agreement(const OpCounts &c, Claim a)
{
    const double m = c.split_mul(), s = c.split_add();
    if (m == a.mul && s == a.add) return "agrees";
    std::string out = "differs:";
    if (m != a.mul) out += fmt(" %g mul, not %g", m, a.mul);
    if (m != a.mul && s != a.add) out += ";";
    if (s != a.add) out += fmt(" %g add, not %g", s, a.add);
    return out;
}

void print_counts(const View &v)
{
    const Claim full{20, 5}, table{8, 12};
    std::printf("\nOperation counts per sample, counted by running the code itself on a counting float "
                "(bench/vec_count.hpp\nover kernels/body_tmpl.h; the counted code matched the library's "
                "scalar kernels bit for bit before\nthis run started). Batched: per channel-sample. "
                "'as mul+add' splits each FMA. Catmull-Rom takes the\ncardinal kernel.\n");
    std::printf("  %-36s %5s %7s %5s %7s %5s %5s %6s | %11s | %-14s %s\n", "", "mul", "add/sub", "fma",
                "min/max", "cvt", "loads", "stores", "as mul+add", "article", "");
    auto row = [&](const char *label, const OpCounts &c, const Claim *a) {
        std::printf("  %-36s %5.4g %7.4g %5.4g %7.4g %5.4g %5.4g %6.4g | %4.4g + %-4.4g | ", label, c.mul, c.addsub, c.fma,
                    c.minmax, c.cvt, c.load, c.store, c.split_mul(), c.split_add());
        if (a)
            std::printf("%3g mul %3g add %s\n", a->mul, a->add, agreement(c, *a).c_str());
        else
            std::printf("\n");
    };
    row("full t*M*k, src/reference.c", v.model.reference, &full);
    for (const auto &d : v.model.direct)
        row(fmt("direct, %s kernel", tmk_kind_name(d.first)).c_str(), d.second, d.first == TMK_KIND_GENERAL ? &full : nullptr);
    row("table kernel", v.model.table, &table);
    for (const auto &b : v.model.batched)
        if (b.first.first == TMK_KIND_GENERAL || b.first.first == TMK_KIND_CARDINAL)
            row(fmt("batched %s, %zu ch", tmk_kind_name(b.first.first), b.first.second).c_str(), b.second, nullptr);
    if (v.model.glm.load > 0) row("glm::catmullRom, as written", v.model.glm, nullptr);
    for (tmk_kind k : {TMK_KIND_GENERAL, TMK_KIND_CARDINAL})
        row(fmt("spline_eval, %s kernel", tmk_kind_name(k)).c_str(), v.model.spline.at(k), nullptr);
    for (const auto &b : v.model.spline_batched)
        if (b.first.first == TMK_KIND_CARDINAL)
            row(fmt("spline_eval batched cardinal, %zu ch", b.first.second).c_str(), b.second, nullptr);
    for (const auto &p : v.model.sample) row(fmt("spline_sample, %zu per segment", p.first).c_str(), p.second, nullptr);
    for (const auto &c : v.model.curve)
        row(fmt("curve dim %zu, nderiv %d, per point%s", c.first.first, c.first.second, c.first.first > 1 ? " (quads)" : "")
                .c_str(),
            c.second, nullptr);
    std::printf("  The reference is counted as written: a compiler may drop its multiplies by the constant 1 "
                "and share t*t.\n  The FMA bound charges mul + fma (%g general direct, %g table per sample): adds, "
                "min/max and conversions\n  issue to other pipes. The table also pays %g loads per sample from "
                "its rows, the direct kernel none.\n  The curve kernel's counts for dim > 1 are quad operations (four "
                "coordinates each, the padded ones too).\n",
                v.model.direct.at(TMK_KIND_GENERAL).fma_class(), v.model.table.fma_class(),
                v.model.table.load - v.model.direct.at(TMK_KIND_GENERAL).load);
}

// ---- Accuracy --------------------------------------------------------------------------------

// Stratified t over [0,1] (one random point in each of N equal cells, so every table interval is
// sampled near its worst point), knots in [-1,1], Catmull-Rom; every ISA's error merged (the
// worst of them is what a user of any ISA can rely on).
Accuracy measure_accuracy(const Config &cfg)
{
    const size_t n = cfg.accuracy_samples;
    const tmk_basis m = tmk_basis_catmull_rom();
    Rng r(99);
    std::vector<float> t(n), k[4], out(n);
    std::vector<double> sumk(n);
    for (auto &kj : k) kj.resize(n);
    for (size_t i = 0; i < n; i++) {
        t[i] = std::min(1.0f, (float)(((double)i + r.unit()) / (double)n));
        for (int j = 0; j < 4; j++) k[j][i] = r.sym();
        sumk[i] = std::fabs(k[0][i]) + std::fabs(k[1][i]) + std::fabs(k[2][i]) + std::fabs(k[3][i]);
    }
    const tmk_knots_f32 kn = {{k[0].data(), k[1].data(), k[2].data(), k[3].data()}};
    // What tests/contract.h requires of every sample on one path, once for all the ISAs.
    auto expected = [&](tc_path path, double E) {
        std::vector<tc_expect> x(n);
        for (size_t i = 0; i < n; i++) {
            const long double kl[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};
            x[i] = tc_point(TC_F32, path, &m, path == TC_TABLE ? tc_table_t(t[i]) : t[i], kl, E);
        }
        return x;
    };
    auto errors = [&](const std::vector<tc_expect> &x) {
        Err er;
        for (size_t i = 0; i < n; i++) er.add(out[i], x[i].exact, sumk[i], tc_ok(out[i], &x[i]) != 0);
        return er;
    };
    Accuracy a;
    tmk_eval_reference_f32(&m, t.data(), kn, out.data(), n);
    a.reference = errors(expected(TC_REFERENCE, 0));
    const std::vector<tc_expect> direct = expected(TC_DIRECT, 0);
    for (tmk_isa isa : cfg.isas) {
        tmk_isa_select(isa);
        tmk_eval_f32(&m, t.data(), kn, out.data(), n);
        a.direct.merge(errors(direct));
    }
    for (size_t e : cfg.entries) {
        tmk_lut *lut = nullptr;
        if (tmk_lut_create(&m, e, &lut) != TMK_OK) continue;
        const double bound = tmk_lut_weight_error(lut);
        const std::vector<tc_expect> x = expected(TC_TABLE, bound);
        Err er;
        for (tmk_isa isa : cfg.isas) {
            tmk_isa_select(isa);
            tmk_eval_lut_f32(lut, t.data(), kn, out.data(), n);
            er.merge(errors(x));
        }
        tmk_lut_destroy(lut);
        a.table.push_back({e, er});
        a.bound.push_back(bound);
    }
    return a;
}

void print_accuracy(const Config &cfg, const Accuracy &a)
{
    std::printf("\nAccuracy, Catmull-Rom, %zu stratified t in [0,1], knots in [-1,1], the worst over ISAs", cfg.accuracy_samples);
    for (tmk_isa isa : cfg.isas) std::printf(" %s", tmk_isa_name(isa));
    std::printf(",\nagainst the exact value (long double). |err|/sum|k| is comparable with the weight error bound E.\n");
    std::printf("  %-14s %13s %13s %13s %10s %11s\n", "strategy", "E (bound)", "max |err|", "|err|/sum|k|",
                "vs direct", "violations");
    auto line = [&](const std::string &label, const std::string &e, const Err &er) {
        std::printf("  %-14s %13s %13.3e %13.3e %9.1fx %11ld\n", label.c_str(), e.c_str(), er.max_abs,
                    er.max_rel, er.max_abs / a.direct.max_abs, er.violations);
    };
    line("reference", "-", a.reference);
    line("direct", "-", a.direct);
    for (size_t i = 0; i < a.table.size(); i++)
        line(fmt("table %zu", a.table[i].first), fmt("%.3e", a.bound[i]), a.table[i].second);
    long bad = a.reference.violations + a.direct.violations;
    for (const auto &t : a.table) bad += t.second.violations;
    if (bad) std::printf("  CONTRACT VIOLATED: %ld samples are outside tmk.h's bound.\n", bad);
}

// ---- Time and verdict -------------------------------------------------------------------------

void print_time(const View &v)
{
    std::printf("\nTime, Catmull-Rom, ns per sample: table vs direct (as served: the cardinal kernel; and forced\n"
                "general, the weights by t*M) vs reference. best table/dir < 1: the table is faster.\n");
    for (tmk_isa isa : v.cfg.isas) {
        bool any = false;
        for (size_t n : v.cfg.sizes) {
            any = any || std::isfinite(v.ns(mk(Kind::direct, n, isa)));
            for (size_t e : v.cfg.entries) any = any || std::isfinite(v.ns(mk(Kind::table, n, isa, 1, e)));
        }
        if (!any) continue;
        std::printf("  %-8s %-14s", tmk_isa_name(isa), "n");
        for (size_t n : v.cfg.sizes) std::printf("%12zu", n);
        std::printf("\n");
        auto line = [&](const std::string &label, auto value) {
            std::printf("  %-8s %-14s", "", label.c_str());
            for (size_t n : v.cfg.sizes) std::printf("%12s", value(n).c_str());
            std::printf("\n");
        };
        line("reference", [&](size_t n) { return ns_str(v.ns(mk(Kind::reference, n))); });
        line("direct", [&](size_t n) { return ns_str(v.ns(mk(Kind::direct, n, isa))); });
        line("direct general", [&](size_t n) { return ns_str(v.ns(mk(Kind::direct_general, n, isa))); });
        for (size_t e : v.cfg.entries)
            line(fmt("table %zu", e), [&](size_t n) { return ns_str(v.ns(mk(Kind::table, n, isa, 1, e))); });
        line("best table/dir", [&](size_t n) {
            double best = INFINITY;
            for (size_t e : v.cfg.entries) best = std::min(best, v.ns(mk(Kind::table, n, isa, 1, e)));
            const double r = best / v.ns(mk(Kind::direct, n, isa));
            return std::isfinite(r) ? fmt("%.2f", r) : std::string("-");
        });
    }
}

struct Case {
    tmk_isa isa;
    size_t n, entries;
    double table_ns, direct_ns, ref_ns;
};

// Computed from the measurements above, never written by hand.
std::vector<std::string> verdict(const View &v, const Accuracy &acc)
{
    std::vector<std::string> out;
    // The smallest table whose error is within 2x the direct strategy's: where a table can stand
    // in for direct without a visible loss of accuracy.
    size_t e_acc = 0;
    for (const auto &t : acc.table)
        if (t.second.max_abs <= 2 * acc.direct.max_abs) {
            e_acc = t.first;
            break;
        }
    auto collect = [&](size_t min_entries, Kind direct = Kind::direct) {
        std::vector<Case> cs;
        for (tmk_isa isa : v.cfg.isas)
            for (size_t n : v.cfg.sizes) {
                Case c{isa, n, 0, INFINITY, v.ns(mk(direct, n, isa)), v.ns(mk(Kind::reference, n))};
                for (size_t e : v.cfg.entries) {
                    const double t = v.ns(mk(Kind::table, n, isa, 1, e));
                    if (e >= min_entries && t < c.table_ns) c.table_ns = t, c.entries = e;
                }
                if (std::isfinite(c.table_ns) && std::isfinite(c.direct_ns)) cs.push_back(c);
            }
        return cs;
    };
    auto describe = [&](const char *what, const std::vector<Case> &cs) {
        std::vector<std::string> wins;
        double lo = INFINITY, hi = 0;
        for (const Case &c : cs) {
            const double r = c.table_ns / c.direct_ns;
            lo = std::min(lo, r), hi = std::max(hi, r);
            if (r * tie < 1)
                wins.push_back(fmt("%s n=%zu (table %zu: %s vs %s ns/sample, %.2fx faster)", tmk_isa_name(c.isa), c.n,
                                   c.entries, ns_str(c.table_ns).c_str(), ns_str(c.direct_ns).c_str(), 1 / r));
        }
        if (cs.empty()) {
            out.push_back(fmt("%s: not measured in this run.", what));
        } else if (wins.empty()) {
            out.push_back(fmt("%s: the table never wins; in %zu (ISA, n) cases it takes %.2f to %.2f times "
                              "direct's time (within %.0f%% counts as a tie).",
                              what, cs.size(), lo, hi, 100 * (tie - 1)));
        } else {
            out.push_back(fmt("%s: the table wins in %zu of %zu (ISA, n) cases:", what, wins.size(), cs.size()));
            for (const std::string &w : wins) out.push_back("  " + w);
        }
        return wins.size();
    };
    const size_t any = describe("Fastest table at any size vs direct", collect(0));
    const std::vector<Case> general = collect(0, Kind::direct_general);
    const size_t vs_general = describe("Fastest table at any size vs direct forced general (weights computed by t*M)", general);
    size_t matched = 0;
    if (e_acc) {
        matched = describe(fmt("At direct's accuracy (tables of %zu+ entries, error within 2x direct's)", e_acc).c_str(),
                           collect(e_acc));
    } else {
        out.push_back("No table size in this run is within 2x of direct's error.");
    }
    double lo = INFINITY, hi = 0;
    for (const Case &c : collect(0)) {
        const double r = c.ref_ns / c.table_ns;
        if (std::isfinite(r)) lo = std::min(lo, r), hi = std::max(hi, r);
    }
    if (std::isfinite(lo))
        out.push_back(fmt("Against the scalar reference, the fastest table runs at %.1fx to %.1fx its speed.", lo, hi));
    const std::string also =
        vs_general ? fmt(" (Against the general kernel alone it wins %zu of %zu cases, listed above.)", vs_general, general.size())
                   : "";
    if (any == 0)
        out.push_back("Verdict: a precomputed t*M table does not pay off on this machine: no table size beats "
                      "direct evaluation, as the library serves it, at any ISA and size measured." + also);
    else if (matched == 0)
        out.push_back("Verdict: the table is faster only where its error is more than 2x direct's (coarse "
                      "tables); at equal accuracy direct is at least as fast everywhere measured." + also);
    else
        out.push_back(fmt("Verdict: the table pays off in the %zu case(s) listed above, at equal accuracy; "
                          "elsewhere direct is at least as fast.", matched));
    return out;
}

} // namespace

Tradeoff print_tradeoff(const View &v)
{
    std::printf("\n==== The lookup-table tradeoff: is a precomputed t*M table worth it?\n");
    print_counts(v);
    Tradeoff tr;
    tr.accuracy = measure_accuracy(v.cfg);
    print_accuracy(v.cfg, tr.accuracy);
    print_time(v);
    tr.verdict = verdict(v, tr.accuracy);
    std::printf("\n");
    for (const std::string &s : tr.verdict) std::printf("%s\n", s.c_str());
    return tr;
}

} // namespace tb
