// parts.hpp -- the report's parts (a file each) and what they share: one run's results as they read them, the types they hand on.
#ifndef TMK_BENCH_PARTS_HPP
#define TMK_BENCH_PARTS_HPP
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>
#include "config.hpp"
#include "format.hpp"
#include "model.hpp"
#include "results.hpp"
#include "row.hpp"

namespace tb {

// Within this factor either way, two timings on a shared machine are called a tie.
constexpr double tie = 1.05;

// One run's results as the parts read them.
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
// tables.cpp: machine limits, strategies x ISAs per n, whole splines, the basis-aware kernels in
// interleaved rounds.
void print_tables(const View &v);
// tables_curves.cpp: curve objects (issue 12): eval per point against the spline, the peers and
// the streaming limit, derivatives, shapes, create; issue 14's intrinsics yardsticks and the
// layouts of 4 KiB aliasing.
void print_curves(const View &v);
void print_yardsticks(const View &v);
// tables_arclen.cpp: arc length (issue 13): u at length and sampling per point against the
// curve's eval, the user's peer and its measured accuracy, create, and the spacing of uniform-u
// sampling against sampling by length.
void print_arclen(const View &v);

// tradeoff.cpp: is a precomputed t*M table worth it? Operation counts, accuracy against
// tests/contract.h, time, and the verdict computed from them.
struct Err {
    double max_abs = 0, max_rel = 0; // |out - exact|, and that over sum |k_j|
    long violations = 0;             // samples outside tmk.h's contract
    // ok: the oracle's verdict on got.
    void add(double got, long double exact, double sumk, bool ok)
    {
        const double d = (double)std::fabs((long double)got - exact);
        max_abs = std::max(max_abs, d);
        max_rel = std::max(max_rel, d / sumk);
        if (!ok) violations++;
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
struct Tradeoff {
    Accuracy accuracy;
    std::vector<std::string> verdict; // the lines printed
};
Tradeoff print_tradeoff(const View &v);

// targets.cpp: every target of the issues, PASS or MISS, computed from this run.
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
std::vector<Target> targets(const View &v);
void print_targets(const std::vector<Target> &ts, const View &v);

// json.cpp: everything above as JSON, in cfg.report_out.
void write_json(const View &v, const Accuracy &acc, const std::vector<std::string> &verdict, const std::vector<Target> &ts,
                const std::string &date);

} // namespace tb
#endif
