// report.cpp -- the summary and the lookup-table tradeoff report: counts, accuracy, time, verdict.
#include <benchmark/benchmark.h>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>
#include "rows.hpp"

namespace tb {
namespace {

std::string fmt(const char *f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char *f, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, f);
    std::vsnprintf(buf, sizeof buf, f, ap);
    va_end(ap);
    return buf;
}

// ns with three significant digits, or "-" when not measured.
std::string ns_str(double ns)
{
    if (!std::isfinite(ns)) return "-";
    return ns < 1 ? fmt("%.3f", ns) : ns < 10 ? fmt("%.2f", ns) : fmt("%.1f", ns);
}

std::string bytes_str(double b)
{
    if (b < 1 << 20) return fmt("%.0f KiB", b / 1024);
    if (b < 1 << 30) return fmt("%.1f MiB", b / (1 << 20));
    return fmt("%.2f GiB", b / (1 << 30));
}

std::string cpu_model()
{
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0 || line.rfind("Hardware", 0) == 0) {
            const size_t c = line.find(':');
            if (c != std::string::npos) return line.substr(c + 2);
        }
    return "unknown CPU";
}

// Where a row's arrays live: their size, and the cache level they fit when the OS tells us.
std::string where(double bytes)
{
    std::string s = bytes_str(bytes);
    const auto &caches = benchmark::CPUInfo::Get().caches;
    if (caches.empty()) return s;
    for (const auto &c : caches)
        if (c.type != "Instruction" && bytes <= (double)c.size) return s + ", fits L" + std::to_string(c.level);
    return s + ", memory";
}

Row mk(Kind k, size_t n, tmk_isa isa = TMK_ISA_SCALAR, size_t nch = 1, size_t entries = 0,
       Basis b = Basis::catmull_rom)
{
    Row r{k};
    r.n = n, r.isa = isa, r.nch = nch, r.entries = entries, r.basis = b;
    return r;
}

struct View {
    const Config &cfg;
    const Model &model;
    const Results &res;

    // Medians over repetitions; for a limit its best (fma rows hold lane-FMAs per ns).
    double ns(const Row &r) const
    {
        if (r.kind == Kind::fma_peak) return 1.0 / res.highest(r.name());
        return r.is_limit() ? res.lowest(r.name()) : res.median(r.name());
    }
    double speedup(const Row &r) const
    {
        return ns(mk(Kind::reference, r.n, TMK_ISA_SCALAR, 1, 0, r.basis)) / ns(r);
    }
    double limit_frac(const Row &r, std::string &which) const
    {
        return roofline_ns(model, r, [this](const Row &x) { return ns(x); }, which) / ns(r);
    }
    // Whether any strategy or peer row ran at this n (limits do not count).
    bool any_row_at(size_t n) const
    {
        const std::string tail = "/n:" + std::to_string(n);
        std::vector<std::string> names;
        for (const auto &kv : res.values) names.push_back(kv.first);
        for (const auto &kv : res.medians) names.push_back(kv.first);
        for (const std::string &name : names) {
            if (name.rfind("limit/", 0) != 0 && name.size() >= tail.size() &&
                name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
                return true;
        }
        return false;
    }
    // "0.142  52.9x  97%" for one row, blank when it did not run.
    std::string cell(const Row &r) const
    {
        const double t = ns(r);
        if (!std::isfinite(t)) return "-";
        std::string which;
        const double f = limit_frac(r, which);
        std::string s = ns_str(t);
        if (r.kind != Kind::reference) s += fmt(" %5.1fx", speedup(r));
        if (std::isfinite(f)) s += fmt(" %3.0f%%%s", 100 * f, which == "bw" ? "" : "*");
        return s;
    }
};

// ---- Summary ---------------------------------------------------------------------------------

void print_limits(const View &v)
{
    std::printf("\nMachine limits, measured in this run (the best of each limit's measurements)\n");
    const OpCounts &general = v.model.direct.at(TMK_KIND_GENERAL);
    for (size_t p = 0; p < v.model.peaks.size(); p++) {
        Row f{Kind::fma_peak};
        f.peak = (int)p;
        const double rate = 1.0 / v.ns(f);
        if (!std::isfinite(rate)) continue;
        std::printf("  %s, register-only FMA loop: %6.1f lane-FMA/ns (%6.1f GFLOP/s) -> %s ns/sample for the\n"
                    "          general kernel's %g FMA-class ops a sample\n",
                    v.model.peaks[p].name, rate, 2 * rate, ns_str(general.fma_class() / rate).c_str(),
                    general.fma_class());
    }
    std::printf("  streaming the bytes of a direct call (5 arrays in, 1 out, %s loads), ns/sample and GB/s:\n",
                stream_isa_name());
    for (size_t n : v.cfg.sizes) {
        const double o = v.ns(mk(Kind::stream, n)), nt = v.ns(mk(Kind::stream_nt, n));
        if (!std::isfinite(o) && !std::isfinite(nt)) continue;
        auto both = [](double ns) { return std::isfinite(ns) ? fmt("%7s (%6.1f GB/s)", ns_str(ns).c_str(), 24 / ns) : "-"; };
        std::printf("    n=%-9zu %-22s ordinary %s   non-temporal %s\n", n, where(24.0 * (double)n).c_str(),
                    both(o).c_str(), both(nt).c_str());
    }
}

void print_matrix(const View &v)
{
    std::printf("\nStrategies, Catmull-Rom unless named: ns per sample (batched: per channel-sample), "
                "speed-up vs the\nreference at the same n, %% of the binding limit (streaming bandwidth "
                "for the same bytes, or * the FMA\npeak of the ISA's width: avx2 fma256, avx512 fma512, "
                "narrower ISAs the widest peak)\n");
    const int w = 22;
    for (size_t n : v.cfg.sizes) {
        if (!v.any_row_at(n)) continue;
        std::printf("\nn = %zu (%s)\n  %-30s", n, where(24.0 * (double)n).c_str(), "strategy");
        for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, tmk_isa_name(isa));
        std::printf("\n");
        auto line = [&](const std::string &label, auto row_of) {
            bool any = false;
            for (tmk_isa isa : v.cfg.isas) any = any || std::isfinite(v.ns(row_of(isa)));
            if (!any) return;
            std::printf("  %-30s", label.c_str());
            for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, v.cell(row_of(isa)).c_str());
            std::printf("\n");
        };
        // Speed ratios (time of the other / time of this row: above 1, this row is faster).
        auto ratio = [&](const std::string &label, auto ratio_of) {
            bool any = false;
            for (tmk_isa isa : v.cfg.isas) any = any || std::isfinite(ratio_of(isa));
            if (!any) return;
            std::printf("  %-30s", label.c_str());
            for (tmk_isa isa : v.cfg.isas) {
                const double r = ratio_of(isa);
                std::printf("%-*s", w, std::isfinite(r) ? fmt("%.2fx", r).c_str() : "-");
            }
            std::printf("\n");
        };
        auto single = [&](const std::string &label, const Row &r) {
            if (std::isfinite(v.ns(r))) std::printf("  %-30s%s\n", label.c_str(), v.cell(r).c_str());
        };
        single("reference", mk(Kind::reference, n));
        auto bases = [&](Basis b) {
            const std::string suffix = b == Basis::catmull_rom ? "" : std::string(" ") + basis_name(b);
            if (b != Basis::catmull_rom) single("reference" + suffix, mk(Kind::reference, n, TMK_ISA_SCALAR, 1, 0, b));
            line("direct" + suffix, [&](tmk_isa i) { return mk(Kind::direct, n, i, 1, 0, b); });
            line("  forced general", [&](tmk_isa i) { return mk(Kind::direct_general, n, i, 1, 0, b); });
            ratio("  gain vs general", [&](tmk_isa i) {
                return v.ns(mk(Kind::direct_general, n, i, 1, 0, b)) / v.ns(mk(Kind::direct, n, i, 1, 0, b));
            });
        };
        bases(Basis::catmull_rom);
        ratio("  gain vs glm", [&](tmk_isa i) { return v.ns(mk(Kind::glm, n)) / v.ns(mk(Kind::direct, n, i)); });
        for (size_t c : v.cfg.nchannels)
            line(fmt("batched %zu ch", c), [&](tmk_isa i) { return mk(Kind::batched, n, i, c); });
        for (size_t e : v.cfg.entries)
            line(fmt("table %zu", e), [&](tmk_isa i) { return mk(Kind::table, n, i, 1, e); });
        if (n == v.cfg.sizes.front())
            for (Basis b : other_bases) bases(b);
        single("peer naive -march=native", mk(Kind::naive_native, n));
        single("peer naive baseline", mk(Kind::naive_baseline, n));
        single("peer glm::catmullRom", mk(Kind::glm, n));
    }
}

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
        std::printf("  %-36s %5g %7g %5g %7g %5g %5g %6g | %4g + %-4g | ", label, c.mul, c.addsub, c.fma,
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
    std::printf("  The reference is counted as written: a compiler may drop its multiplies by the constant 1 "
                "and share t*t.\n  The FMA bound charges mul + fma (%g general direct, %g table per sample): adds, "
                "min/max and conversions\n  issue to other pipes. The table also pays %g loads per sample from "
                "its rows, the direct kernel none.\n",
                v.model.direct.at(TMK_KIND_GENERAL).fma_class(), v.model.table.fma_class(),
                v.model.table.load - v.model.direct.at(TMK_KIND_GENERAL).load);
}

// ---- Accuracy --------------------------------------------------------------------------------

struct Err {
    double max_abs = 0, max_rel = 0; // |out - exact|, and that over sum |k_j|
    long violations = 0;             // samples outside tmk.h's contract
    void add(double got, long double exact, double sumk, double bound)
    {
        const double d = (double)std::fabs((long double)got - exact);
        max_abs = std::max(max_abs, d);
        max_rel = std::max(max_rel, d / sumk);
        if (!(d <= bound)) violations++;
    }
    void merge(const Err &o)
    {
        max_abs = std::max(max_abs, o.max_abs);
        max_rel = std::max(max_rel, o.max_rel);
        violations += o.violations;
    }
};

struct Accuracy {
    Err direct, reference;
    std::vector<std::pair<size_t, Err>> table; // by entries
    std::vector<double> bound;                 // tmk_lut_weight_error, same order
};

// Stratified t over [0,1] (one random point in each of N equal cells, so every table interval is
// sampled near its worst point), knots in [-1,1], Catmull-Rom; every ISA's error merged (the
// worst of them is what a user of any ISA can rely on).
Accuracy measure_accuracy(const Config &cfg)
{
    const size_t n = cfg.accuracy_samples;
    const tmk_basis m = tmk_basis_catmull_rom();
    Rng r(99);
    std::vector<float> t(n), k[4], out(n);
    std::vector<long double> exact(n);
    std::vector<double> sumk(n);
    for (auto &kj : k) kj.resize(n);
    for (size_t i = 0; i < n; i++) {
        t[i] = std::min(1.0f, (float)(((double)i + r.unit()) / (double)n));
        float kf[4];
        for (int j = 0; j < 4; j++) k[j][i] = kf[j] = r.sym();
        exact[i] = exact_value(m, t[i], kf);
        sumk[i] = std::fabs(kf[0]) + std::fabs(kf[1]) + std::fabs(kf[2]) + std::fabs(kf[3]);
    }
    const tmk_knots_f32 kn = {{k[0].data(), k[1].data(), k[2].data(), k[3].data()}};
    auto errors = [&](double e_lut) {
        Err er;
        for (size_t i = 0; i < n; i++) {
            const double kd[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};
            er.add(out[i], exact[i], sumk[i], e_lut >= 0 ? table_bound(m, e_lut, kd) : direct_bound(m, t[i], kd));
        }
        return er;
    };
    Accuracy a;
    tmk_eval_reference_f32(&m, t.data(), kn, out.data(), n);
    a.reference = errors(-1);
    for (tmk_isa isa : cfg.isas) {
        tmk_isa_select(isa);
        tmk_eval_f32(&m, t.data(), kn, out.data(), n);
        a.direct.merge(errors(-1));
    }
    for (size_t e : cfg.entries) {
        tmk_lut *lut = nullptr;
        if (tmk_lut_create(&m, e, &lut) != TMK_OK) continue;
        const double bound = tmk_lut_weight_error(lut);
        Err er;
        for (tmk_isa isa : cfg.isas) {
            tmk_isa_select(isa);
            tmk_eval_lut_f32(lut, t.data(), kn, out.data(), n);
            er.merge(errors(bound));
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

// Within this factor either way, two timings on a shared machine are called a tie.
const double tie = 1.05;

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

// ---- JSON ------------------------------------------------------------------------------------

std::string jstr(const std::string &s)
{
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        if ((unsigned char)c < 0x20) {
            o += fmt("\\u%04x", c);
            continue;
        }
        o += c;
    }
    return o + "\"";
}
std::string jnum(double x) { return std::isfinite(x) ? fmt("%.6g", x) : "null"; }
std::string jcounts(const OpCounts &c)
{
    return fmt("{\"mul\": %g, \"addsub\": %g, \"fma\": %g, \"minmax\": %g, \"cvt\": %g, \"load\": %g, \"store\": %g}",
               c.mul, c.addsub, c.fma, c.minmax, c.cvt, c.load, c.store);
}
std::string jerr(const Err &e)
{
    return fmt("\"max_abs\": %s, \"max_rel\": %s, \"violations\": %ld", jnum(e.max_abs).c_str(),
               jnum(e.max_rel).c_str(), e.violations);
}

void write_json(const View &v, const Accuracy &acc, const std::vector<std::string> &ver,
                const std::string &date)
{
    std::ofstream f(v.cfg.report_out);
    if (!f) {
        std::fprintf(stderr, "tmk_bench: cannot write %s\n", v.cfg.report_out.c_str());
        return;
    }
    f << "{\n  \"cpu\": " << jstr(cpu_model()) << ",\n  \"date\": " << jstr(date) << ",\n  \"isas\": [";
    for (size_t i = 0; i < v.cfg.isas.size(); i++) f << (i ? ", " : "") << jstr(tmk_isa_name(v.cfg.isas[i]));
    f << "],\n  \"sizes\": [";
    for (size_t i = 0; i < v.cfg.sizes.size(); i++) f << (i ? ", " : "") << v.cfg.sizes[i];
    f << "],\n  \"counts\": {\"reference\": " << jcounts(v.model.reference) << ", \"table\": " << jcounts(v.model.table)
      << ", \"glm\": " << jcounts(v.model.glm);
    for (const auto &d : v.model.direct) f << ",\n    \"direct_" << tmk_kind_name(d.first) << "\": " << jcounts(d.second);
    f << "},\n";
    f << "  \"accuracy\": {\"samples\": " << v.cfg.accuracy_samples << ", \"reference\": {" << jerr(acc.reference)
      << "}, \"direct\": {" << jerr(acc.direct) << "}, \"table\": [";
    for (size_t i = 0; i < acc.table.size(); i++)
        f << (i ? ", " : "") << "\n    {\"entries\": " << acc.table[i].first << ", \"bound\": " << jnum(acc.bound[i])
          << ", " << jerr(acc.table[i].second) << "}";
    f << "]},\n  \"ns_per_sample\": {";
    bool first = true;
    std::map<std::string, double> all = v.res.medians;
    for (const auto &kv : v.res.values) all[kv.first] = v.res.median(kv.first);
    for (const auto &kv : all) {
        f << (first ? "" : ",") << "\n    " << jstr(kv.first) << ": " << jnum(kv.second);
        first = false;
    }
    f << "},\n  \"verdict\": [";
    for (size_t i = 0; i < ver.size(); i++) f << (i ? "," : "") << "\n    " << jstr(ver[i]);
    f << "]\n}\n";
}

} // namespace

void print_report(const Config &cfg, const Model &model, const Results &res)
{
    const View v{cfg, model, res};
    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::printf("\n==== tmk %s bench summary: %s, %d logical CPUs; %s; min_time %s, repetitions %s (medians)\n",
                tmk_version(), cpu_model().c_str(), benchmark::CPUInfo::Get().num_cpus, date,
                cfg.min_time.c_str(), cfg.repetitions.c_str());
    // The load average includes this run itself (about 1).
    const std::vector<double> &load = benchmark::CPUInfo::Get().load_avg;
    const int ncpu = benchmark::CPUInfo::Get().num_cpus;
    const bool busy = !load.empty() && load[0] > 1 + 0.25 * ncpu;
    const std::string noise = busy ? fmt("Note: the machine was busy (load average %.1f on %d CPUs, this run "
                                         "included): timings are noisy,\nmost of all at memory sizes; rerun "
                                         "with repetitions (scripts/bench.sh --long) for steadier medians.",
                                         load[0], ncpu)
                                   : "";
    if (busy) std::printf("%s\n", noise.c_str());
    print_limits(v);
    print_matrix(v);

    std::printf("\n==== The lookup-table tradeoff: is a precomputed t*M table worth it?\n");
    print_counts(v);
    const Accuracy acc = measure_accuracy(cfg);
    print_accuracy(cfg, acc);
    print_time(v);
    std::vector<std::string> ver = verdict(v, acc);
    if (busy) ver.push_back(noise);
    std::printf("\n");
    for (const std::string &s : ver) std::printf("%s\n", s.c_str());
    if (!cfg.report_out.empty()) write_json(v, acc, ver, date);
    std::fflush(stdout);
}

} // namespace tb
