// report.cpp -- the summary and the lookup-table tradeoff report: counts, accuracy, time, verdict.
#include <benchmark/benchmark.h>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <set>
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
       Basis b = Basis::catmull_rom, Prec p = Prec::f32)
{
    Row r{k};
    r.n = n, r.isa = isa, r.nch = nch, r.entries = entries, r.basis = b, r.prec = p;
    return r;
}

// "10^6" for powers of ten and "2^22" for powers of two past 1000, else the number.
std::string count_str(size_t n)
{
    int e = 0;
    for (size_t x = n; x >= 10 && x % 10 == 0; x /= 10) e++;
    if (n >= 1000 && std::pow(10.0, e) == (double)n) return fmt("10^%d", e);
    if (n >= 65536 && (n & (n - 1)) == 0) return fmt("2^%d", (int)std::log2((double)n));
    return fmt("%zu", n);
}

struct View {
    const Config &cfg;
    const Model &model;
    const std::vector<Row> &rows;
    const Results &res;

    // Medians over repetitions; for a limit its best (fma rows hold lane-FMAs per ns).
    double ns(const Row &r) const
    {
        if (r.kind == Kind::fma_peak) return 1.0 / res.highest(r.name());
        return r.is_limit() ? res.lowest(r.name()) : res.median(r.name());
    }
    // The interleaved rounds' median (limits included: every variant is treated alike), or when
    // the rounds did not run, the row's own value.
    double nsi(const Row &r) const
    {
        const double m = res.round_median(r.name());
        return std::isfinite(m) ? m : ns(r);
    }
    // a's time over b's, both from the rounds when both ran there, else both from the rows.
    double ratio(const Row &a, const Row &b) const
    {
        return res.rounds.count(a.name()) && res.rounds.count(b.name()) ? nsi(a) / nsi(b) : ns(a) / ns(b);
    }
    bool interleaved() const { return !res.rounds.empty(); }
    double speedup(const Row &r) const { return ns(reference_of(r)) / ns(r); }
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
    for (size_t n : v.cfg.matrix_sizes) {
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
        for (size_t c : v.cfg.nchannels) {
            line(fmt("batched %zu ch", c), [&](tmk_isa i) { return mk(Kind::batched, n, i, c); });
            line("  forced general", [&](tmk_isa i) { return mk(Kind::batched_general, n, i, c); });
        }
        for (size_t e : v.cfg.entries)
            line(fmt("table %zu", e), [&](tmk_isa i) { return mk(Kind::table, n, i, 1, e); });
        // float64 beside float32: the same lines with the f64 entry points.
        const Prec d = Prec::f64;
        single("reference f64", mk(Kind::reference, n, TMK_ISA_SCALAR, 1, 0, Basis::catmull_rom, d));
        line("direct f64", [&](tmk_isa i) { return mk(Kind::direct, n, i, 1, 0, Basis::catmull_rom, d); });
        ratio("  f64/f32 samples per s", [&](tmk_isa i) {
            return v.ns(mk(Kind::direct, n, i)) / v.ns(mk(Kind::direct, n, i, 1, 0, Basis::catmull_rom, d));
        });
        for (size_t c : v.cfg.f64_channels)
            line(fmt("batched f64 %zu ch", c), [&](tmk_isa i) { return mk(Kind::batched, n, i, c, 0, Basis::catmull_rom, d); });
        for (size_t e : v.cfg.f64_entries)
            line(fmt("table f64 %zu", e), [&](tmk_isa i) { return mk(Kind::table, n, i, 1, e, Basis::catmull_rom, d); });
        if (n == v.cfg.sizes.front())
            for (Basis b : other_bases) bases(b);
        single("peer naive -march=native", mk(Kind::naive_native, n));
        single("peer naive baseline", mk(Kind::naive_baseline, n));
        single("peer glm::catmullRom", mk(Kind::glm, n));
    }
}

// ---- Whole splines ---------------------------------------------------------------------------

std::string spline_label(const Row &r)
{
    const char *b = r.basis == Basis::catmull_rom ? "" : r.basis == Basis::bezier ? " bezier" : basis_name(r.basis);
    const char *d = r.prec == Prec::f64 ? " f64" : "";
    if (r.kind == Kind::spline_sample) return fmt("sample%s%s %zu seg x %zu", d, b, r.nseg(), r.per_segment);
    const std::string ch = r.kind == Kind::spline_batched ? fmt(" %zu ch", r.nch) : "";
    return fmt("eval%s%s%s %s p=%s", d, ch.c_str(), b, r.sorted ? "sorted" : "random", count_str(r.npoints).c_str());
}

void print_splines(const View &v)
{
    // One line per configuration, in the order the rows were registered, ISAs as columns.
    std::vector<Row> configs;
    std::set<std::string> seen;
    for (const Row &r : v.rows) {
        if (!r.is_spline()) continue;
        Row c = r;
        c.isa = TMK_ISA_SCALAR;
        if (seen.insert(c.name()).second) configs.push_back(c);
    }
    if (configs.empty()) return;
    std::printf("\nWhole splines, Catmull-Rom unless named (p = control values; eval: 10^6 parameters u): ns per\n"
                "sample (batched: per channel-sample), speed-up vs the reference per sample at the same n, %% of the\n"
                "binding limit (bandwidth of the same bytes, or * the FMA peak); below, direct's time per sample at\n"
                "the same n over this row's (spline_sample: at n = segments x per_segment; interleaved medians where\n"
                "the rounds ran): above 1, faster than direct\n");
    const int w = 22;
    std::printf("  %-30s", "");
    for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, tmk_isa_name(isa));
    std::printf("\n");
    for (const Row &c : configs) {
        auto at = [&](tmk_isa isa) {
            Row r = c;
            r.isa = isa;
            return r;
        };
        std::printf("  %-30s", spline_label(c).c_str());
        for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, v.cell(at(isa)).c_str());
        std::printf("\n  %-30s", "  x direct's speed");
        for (tmk_isa isa : v.cfg.isas) {
            const double r = v.ratio(direct_of_spline(at(isa)), at(isa));
            std::printf("%-*s", w, std::isfinite(r) ? fmt("%.2fx", r).c_str() : "-");
        }
        std::printf("\n");
    }
}

// ---- Basis-aware kernels, interleaved -------------------------------------------------------------

const Basis all_bases[] = {Basis::catmull_rom, Basis::bezier, Basis::bspline, Basis::hermite, Basis::catmull_rom_deriv};

void print_interleaved(const View &v)
{
    if (!v.interleaved()) return;
    std::printf("\nBasis-aware kernels through the public entry points (argument checks and recognition "
                "included):\nmedians of %d interleaved rounds, each timing every variant of one n in turn for "
                "about %.1f ms of\nCPU time, the order rotated every round. ns per sample; gain = forced "
                "general's time / served's.\n",
                v.cfg.rounds, v.cfg.round_ms);
    const size_t big = (size_t)1 << 24;
    for (tmk_isa isa : v.cfg.contest_isas) {
        std::printf("  %s, n = 1024      %10s %10s %7s | kernels alone: %7s %7s %7s | %s\n", tmk_isa_name(isa),
                    "served", "general", "gain", "served", "general", "gain", "kernel");
        for (Basis b : all_bases) {
            auto at = [&](Kind k) { return v.nsi(mk(k, 1024, isa, 1, 0, b)); };
            const double d = at(Kind::direct), g = at(Kind::direct_general), kd = at(Kind::kernel), kg = at(Kind::kernel_general);
            std::printf("    %-20s %10s %10s %6.2fx |                %7s %7s %6.2fx | %s\n", basis_name(b), ns_str(d).c_str(),
                        ns_str(g).c_str(), g / d, ns_str(kd).c_str(), ns_str(kg).c_str(), kg / kd,
                        tmk_kind_name(v.model.kind_of(mk(Kind::direct, 1024, isa, 1, 0, b))));
        }
        // The entry point's cost: a served call's time over its kernel's, per call.
        std::printf("    entry point cost per call at n = 1024 (served call - its kernel alone), ns:");
        for (Basis b : all_bases)
            std::printf(" %s %.1f", basis_name(b),
                        1024 * (v.nsi(mk(Kind::direct, 1024, isa, 1, 0, b)) - v.nsi(mk(Kind::kernel, 1024, isa, 1, 0, b))));
        std::printf("\n");
        const double glm = v.nsi(mk(Kind::glm, 1024));
        if (std::isfinite(glm))
            std::printf("    glm::catmullRom loop %10s: Catmull-Rom served is %.2fx as fast\n", ns_str(glm).c_str(),
                        glm / v.nsi(mk(Kind::direct, 1024, isa)));
        std::printf("    n <= 16 (both general: below TMK_SPECIALIZE_MIN_N = %d), ns per call, on / off:", TMK_SPECIALIZE_MIN_N);
        for (size_t n : {(size_t)1, (size_t)4, (size_t)16}) {
            const double on = v.nsi(mk(Kind::direct, n, isa)) * (double)n, off = v.nsi(mk(Kind::direct_general, n, isa)) * (double)n;
            std::printf("  n=%zu %s/%s", n, ns_str(on).c_str(), ns_str(off).c_str());
        }
        const double d = v.nsi(mk(Kind::direct, big, isa)), o = v.nsi(mk(Kind::stream, big)), nt = v.nsi(mk(Kind::stream_nt, big));
        std::printf("\n    n = 2^24: direct %s, streaming the same bytes %s (ordinary) %s (non-temporal): %.0f%% of the best\n",
                    ns_str(d).c_str(), ns_str(o).c_str(), ns_str(nt).c_str(), 100 * std::min(o, nt) / d);
    }
}

// ---- Targets ------------------------------------------------------------------------------------

// Within this factor either way, two timings on a shared machine are called a tie.
const double tie = 1.05;

enum class Unit { ratio, times, percent, ns };

struct Target {
    std::string issue, what;
    double value, goal;
    bool at_most; // value <= goal passes; else value >= goal
    Unit unit;
    const char *source; // "rounds": interleaved medians; "rows": the google-benchmark rows
    bool measured() const { return std::isfinite(value); }
    bool pass() const { return at_most ? value <= goal : value >= goal; }
};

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

// Every target of issues 3, 6 and 8, computed from this run's measurements. The issue-8 ratios
// (and the n = 2^24 bandwidth share) come from the interleaved rounds when they ran.
std::vector<Target> targets(const View &v)
{
    std::vector<Target> t;
    const tmk_isa best = v.cfg.best();
    const std::string b = tmk_isa_name(best);
    // Lines computed with values() or ratio() name the rows they compare, so the table can say
    // where the values came from; the others read the google-benchmark rows.
    std::vector<Row> used;
    auto add = [&](const char *issue, const std::string &what, double value, double goal, bool at_most, Unit u) {
        bool rounds = !used.empty();
        for (const Row &r : used) rounds = rounds && v.res.rounds.count(r.name());
        t.push_back({issue, what, value, goal, at_most, u, rounds ? "rounds" : "rows"});
        used.clear();
    };
    // One kind of measurement a line: the interleaved rounds when every row the line compares ran
    // there, else the google-benchmark rows for all of them (never one of each: the two are taken
    // minutes apart on a shared machine, so a mixed ratio measures the machine as much as tmk).
    auto values = [&](std::initializer_list<Row> rows) {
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

    // Issue 3: the general-matrix kernel (tmk_specialize(0)) against the FMA peak of its width
    // and the reference; the served kernels against bandwidth and each other.
    auto fma_share = [&](tmk_isa isa) {
        const int p = v.model.peak_for(isa);
        if (p < 0) return (double)NAN;
        Row f{Kind::fma_peak};
        f.peak = p;
        return v.model.direct.at(TMK_KIND_GENERAL).fma_class() * v.ns(f) / v.ns(mk(Kind::direct_general, 1024, isa));
    };
    auto peak_name = [&](tmk_isa isa) {
        const int p = v.model.peak_for(isa);
        return p < 0 ? std::string("FMA") : std::string(v.model.peaks[(size_t)p].name);
    };
    std::vector<tmk_isa> fma_isas = {best};
    if (best != TMK_ISA_AVX2 && has(TMK_ISA_AVX2)) fma_isas.push_back(TMK_ISA_AVX2);
    for (tmk_isa isa : fma_isas) {
        add("3", fmt("direct forced general, %s, n=1024: share of the %s bound (general formula)", tmk_isa_name(isa),
                     peak_name(isa).c_str()),
            fma_share(isa), 0.85, false, Unit::percent);
    }
    add("3", fmt("direct forced general, %s, n=1024: speed-up vs the reference", b.c_str()),
        v.ns(ref) / v.ns(mk(Kind::direct_general, 1024, best)), 40, false, Unit::times);
    if (has(TMK_ISA_SSE2))
        add("3", "direct forced general, sse2, n=1024: speed-up vs the reference",
            v.ns(ref) / v.ns(mk(Kind::direct_general, 1024, TMK_ISA_SSE2)), 3, false, Unit::times);
    const size_t big = (size_t)1 << 24;
    {
        const Row so = mk(Kind::stream, big), snt = mk(Kind::stream_nt, big), dr = mk(Kind::direct, big, best);
        const auto val = values({so, snt, dr});
        add("3,8", fmt("direct Catmull-Rom as served, %s, n=2^24: share of the streaming limit (same bytes)", b.c_str()),
            std::min(val(so), val(snt)) / val(dr), 0.9, false, Unit::percent);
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
                add("3", fmt("batched 4 ch %s, %s, n=512: time per channel-sample / direct's", how.c_str(), b.c_str()), r,
                    0.6, true, Unit::ratio);
            else
                add("3", fmt("batched 4 ch %s, %s, n=%s: time per channel-sample / direct's (not slower; %.0f%% tie)",
                             how.c_str(), b.c_str(), count_str(n).c_str(), 100 * (tie - 1)),
                    r, tie, true, Unit::ratio);
        }
    add("3", fmt("table 1000 entries, %s, n=1024: time per sample", b.c_str()), v.ns(mk(Kind::table, 1024, best, 1, 1000)),
        0.7, true, Unit::ns);

    // Issue 6: splines against direct SoA per sample, f64 against f32.
    for (const Row &r : v.rows) {
        if (!r.is_spline() || r.isa != best || r.prec != Prec::f32 || r.basis != Basis::catmull_rom) continue;
        used.clear();
        const double d_over_s = ratio(direct_of_spline(r), r);
        if (r.kind != Kind::spline_sample && r.sorted)
            add("6", fmt("spline_eval%s sorted u, %s points, %s: throughput / direct's at n=%s",
                         r.kind == Kind::spline_batched ? fmt(" %zu ch", r.nch).c_str() : "", count_str(r.npoints).c_str(),
                         b.c_str(), count_str(r.n).c_str()),
                d_over_s, 0.5, false, Unit::ratio);
        if (r.kind == Kind::spline_sample && r.per_segment == 256)
            add("6", fmt("spline_sample 256 per segment, %zu segments, %s: time per output / direct's at n=%s", r.nseg(),
                         b.c_str(), count_str(direct_of_spline(r).n).c_str()),
                1 / d_over_s, 0.25, true, Unit::ratio);
    }
    // "At L1": n = 512 fits both precisions' arrays (12 and 24 KiB); n = 1024's f64 arrays are 48 KiB.
    for (size_t n : v.cfg.f64_sizes) {
        if (n > 1024) continue;
        const Row d64 = mk(Kind::direct, n, best, 1, 0, Basis::catmull_rom, Prec::f64);
        add("6", fmt("direct f64, %s, n=%zu (%s of f64 arrays): samples per second / f32's", b.c_str(), n,
                     bytes_str(d64.bytes()).c_str()),
            ratio(mk(Kind::direct, n, best), d64), 0.45, false, Unit::ratio);
    }

    // Issue 8: served kernels against the same call forced general, and glm.
    for (Basis bs : all_bases) {
        const Row d = mk(Kind::direct, 1024, best, 1, 0, bs), g = mk(Kind::direct_general, 1024, best, 1, 0, bs);
        add("8", fmt("%s as served (%s) / forced general, %s, n=1024: speed", basis_name(bs),
                     tmk_kind_name(v.model.kind_of(d)), b.c_str()),
            ratio(g, d), bs == Basis::catmull_rom ? 1.6 : 1.3, false, Unit::times);
    }
    add("8", fmt("catmull_rom as served / glm::catmullRom loop, %s, n=1024: speed", b.c_str()),
        ratio(mk(Kind::glm, 1024), mk(Kind::direct, 1024, best)), 1.2, false, Unit::times);
    for (size_t n : {(size_t)1, (size_t)4, (size_t)16})
        add("8", fmt("n=%zu, %s: time with specialisation on / off (not slower; %.0f%% tie)", n, b.c_str(), 100 * (tie - 1)),
            ratio(mk(Kind::direct, n, best), mk(Kind::direct_general, n, best)), tie, true, Unit::ratio);
    return t;
}

void print_targets(const std::vector<Target> &ts, const View &v)
{
    std::printf("\n==== Targets (issues 3, 6, 8), computed from this run (rounds: medians of the %d interleaved rounds;\n"
                "rows: the google-benchmark rows above)\n",
                v.cfg.rounds);
    size_t pass = 0, miss = 0;
    for (const Target &t : ts) {
        const char *verdict = !t.measured() ? "not measured" : t.pass() ? "PASS" : "MISS";
        if (t.measured()) (t.pass() ? pass : miss)++;
        std::printf("  [%-3s] %-96s %9s  %s %-8s %-6s %s\n", t.issue.c_str(), t.what.c_str(), unit_str(t.value, t.unit).c_str(),
                    t.at_most ? "<=" : ">=", unit_str(t.goal, t.unit).c_str(), t.source, verdict);
    }
    std::printf("  %zu PASS, %zu MISS, %zu not measured\n", pass, miss, ts.size() - pass - miss);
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
                const std::vector<Target> &ts, const std::string &date)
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
    f << "},\n  \"interleaved_median_ns\": {";
    first = true;
    for (const auto &kv : v.res.rounds) {
        f << (first ? "" : ",") << "\n    " << jstr(kv.first) << ": " << jnum(v.res.round_median(kv.first));
        first = false;
    }
    f << "},\n  \"targets\": [";
    for (size_t i = 0; i < ts.size(); i++)
        f << (i ? "," : "") << "\n    {\"issue\": " << jstr(ts[i].issue) << ", \"what\": " << jstr(ts[i].what)
          << ", \"source\": " << jstr(ts[i].source) << ", \"value\": " << jnum(ts[i].value) << ", \"goal\": " << jnum(ts[i].goal) << ", \"at_most\": "
          << (ts[i].at_most ? "true" : "false") << ", \"result\": "
          << jstr(!ts[i].measured() ? "not measured" : ts[i].pass() ? "PASS" : "MISS") << "}";
    f << "],\n  \"verdict\": [";
    for (size_t i = 0; i < ver.size(); i++) f << (i ? "," : "") << "\n    " << jstr(ver[i]);
    f << "]\n}\n";
}

} // namespace

void print_report(const Config &cfg, const Model &model, const std::vector<Row> &rows, const Results &res)
{
    const View v{cfg, model, rows, res};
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
    print_splines(v);
    print_interleaved(v);

    std::printf("\n==== The lookup-table tradeoff: is a precomputed t*M table worth it?\n");
    print_counts(v);
    const Accuracy acc = measure_accuracy(cfg);
    print_accuracy(cfg, acc);
    print_time(v);
    std::vector<std::string> ver = verdict(v, acc);
    std::printf("\n");
    for (const std::string &s : ver) std::printf("%s\n", s.c_str());
    const std::vector<Target> ts = targets(v);
    print_targets(ts, v);
    if (busy) {
        std::printf("%s\n", noise.c_str());
        ver.push_back(noise);
    }
    if (!cfg.report_out.empty()) write_json(v, acc, ver, ts, date);
    std::fflush(stdout);
}

} // namespace tb
