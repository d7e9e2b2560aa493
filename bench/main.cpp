// main.cpp -- tmk_bench: google-benchmark rows for strategy x ISA x size, checked, against the limits.
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>
#include "../src/internal.h"
#include "peers.hpp"
#include "rows.hpp"

namespace tb {

namespace {
Config cfg;
Model model;
} // namespace

// ---- Rows ------------------------------------------------------------------------------------

const char *kind_name(Kind k)
{
    switch (k) {
    case Kind::fma_peak: return "limit/fma";
    case Kind::stream: return "limit/stream";
    case Kind::stream_nt: return "limit/stream_nt";
    case Kind::reference: return "reference";
    case Kind::direct: return "direct";
    case Kind::direct_general: return "direct_general";
    case Kind::batched: return "batched";
    case Kind::table: return "table";
    case Kind::naive_native: return "peer/naive_native";
    case Kind::naive_baseline: return "peer/naive_baseline";
    case Kind::glm: return "peer/glm";
    }
    return "?";
}

// Names read as a path, so --benchmark_filter can pick any slice: "direct/avx2", "/n:1024$",
// "table/.*/e:1000/", "^limit/".
std::string Row::name() const
{
    std::string s = kind_name(kind);
    if (kind == Kind::fma_peak) return std::string("limit/") + model.peaks[(size_t)peak].name;
    if (is_tmk()) s += std::string("/") + tmk_isa_name(isa);
    if (!is_limit()) s += std::string("/") + basis_name(basis);
    if (kind == Kind::batched || kind == Kind::stream || kind == Kind::stream_nt) s += "/c:" + std::to_string(nch);
    if (kind == Kind::table) s += "/e:" + std::to_string(entries);
    return s + "/n:" + std::to_string(n);
}

tmk_kind Model::kind_of(const Row &r) const
{
    if (r.kind != Kind::direct && r.kind != Kind::batched) return TMK_KIND_GENERAL;
    const tmk_basis m = basis_of(r.basis);
    return tmk_call_kind(&m, r.n * r.nch); // batched calls decide on their channel-samples
}

double Model::fma_ops(const Row &r) const
{
    switch (r.kind) {
    case Kind::direct:
    case Kind::direct_general: return direct.at(kind_of(r)).fma_class();
    case Kind::table: return table.fma_class();
    case Kind::batched: return batched.at({kind_of(r), r.nch}).fma_class();
    default: return NAN;
    }
}

int Model::peak_for(tmk_isa isa) const
{
    for (size_t i = 0; i < peaks.size(); i++)
        if (peaks[i].isa == isa) return (int)i;
    return peaks.empty() ? -1 : (int)peaks.size() - 1;
}

double Results::median(const std::string &name) const
{
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) {
        auto m = medians.find(name);
        if (m != medians.end()) return m->second;
        auto q = quick.find(name);
        return q == quick.end() ? NAN : q->second;
    }
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

double Results::lowest(const std::string &name) const
{
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) return median(name);
    return *std::min_element(it->second.begin(), it->second.end());
}

double Results::highest(const std::string &name) const
{
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) return median(name);
    return *std::max_element(it->second.begin(), it->second.end());
}

namespace {

// ---- Buffers -----------------------------------------------------------------------------------

// The arrays of one n at a time, 64-byte aligned, inputs fixed random: rows run grouped by n, so
// peak memory is one n's arrays (at most 1 + 5 * 8 of them), not the whole matrix's.
class Pool {
    size_t n_ = 0;
    std::vector<Buffer> in_, out_;
    void switch_to(size_t n)
    {
        if (n == n_) return;
        in_.clear();
        out_.clear();
        n_ = n;
    }

  public:
    // Input 0 is t in [0,1); input 1 + 4c + j is knot j of channel c, in [-1,1).
    const float *input(size_t n, size_t idx)
    {
        switch_to(n);
        if (in_.size() <= idx) in_.resize(idx + 1);
        if (!in_[idx]) {
            in_[idx] = Buffer(n, idx);
            Rng r(1000 + idx);
            float *p = in_[idx].get();
            for (size_t i = 0; i < n; i++) p[i] = idx == 0 ? r.unit() : r.sym();
        }
        return in_[idx].get();
    }
    float *output(size_t n, size_t c)
    {
        switch_to(n);
        if (out_.size() <= c) out_.resize(c + 1);
        if (!out_[c]) {
            out_[c] = Buffer(n, 40 + c); // past the 33 inputs of 8 channels: 64 distinct offsets
            std::fill(out_[c].get(), out_[c].get() + n, 0.0f); // touch every page before timing
        }
        return out_[c].get();
    }
} pool;

struct Io {
    const float *t = nullptr;
    std::vector<tmk_knots_f32> ch;
    std::vector<float *> out;
};

Io io_for(const Row &r)
{
    Io io;
    if (r.kind == Kind::fma_peak) return io;
    io.t = pool.input(r.n, 0);
    for (size_t c = 0; c < r.nch; c++) {
        tmk_knots_f32 k;
        for (int j = 0; j < 4; j++) k.k[j] = pool.input(r.n, 1 + 4 * c + (size_t)j);
        io.ch.push_back(k);
        io.out.push_back(pool.output(r.n, c));
    }
    return io;
}

std::map<std::pair<int, size_t>, tmk_lut *> luts; // by basis and entries, kept for the whole run

const tmk_lut *lut_for(Basis b, size_t entries)
{
    tmk_lut *&l = luts[{(int)b, entries}];
    if (!l) {
        const tmk_basis m = basis_of(b);
        if (tmk_lut_create(&m, entries, &l) != TMK_OK) {
            std::fprintf(stderr, "tmk_bench: tmk_lut_create(%zu entries) failed\n", entries);
            std::exit(2);
        }
    }
    return l;
}

// ---- Calls -------------------------------------------------------------------------------------

void expect_ok(tmk_status s, const Row &r)
{
    if (s == TMK_OK) return;
    std::fprintf(stderr, "tmk_bench: %s returned %s\n", r.name().c_str(), tmk_status_string(s));
    std::exit(2);
}

// Builds row r's call (returning its tmk_status) and hands it to visit, so that the timed loop,
// the correctness check and a dependency's quick measurement all run exactly the same code,
// inlined into each loop.
template <class Visit> void with_call(const Row &r, const Io &io, Visit &&visit)
{
    const tmk_basis m = basis_of(r.basis);
    float mf[16];
    tmk_basis_to_float(&m, mf);
    const size_t n = r.n;
    const float *t = io.t;
    const tmk_knots_f32 k = io.ch.empty() ? tmk_knots_f32{} : io.ch[0];
    float *out = io.out.empty() ? nullptr : io.out[0];
    switch (r.kind) {
    case Kind::fma_peak: {
        const FmaPeak p = model.peaks[(size_t)r.peak];
        visit([p] {
            benchmark::DoNotOptimize(p.run(1 << 12));
            return TMK_OK;
        });
        break;
    }
    case Kind::stream:
    case Kind::stream_nt: {
        const bool nt = r.kind == Kind::stream_nt;
        const size_t nch = r.nch;
        visit([&, nt, nch] {
            stream_channels(t, io.ch.data(), io.out.data(), nch, n, nt);
            return TMK_OK;
        });
        break;
    }
    case Kind::reference: visit([&] { return tmk_eval_reference_f32(&m, t, k, out, n); }); break;
    case Kind::direct: visit([&] { return tmk_eval_f32(&m, t, k, out, n); }); break;
    case Kind::direct_general: {
        const int was = tmk_specialize(0);
        visit([&] { return tmk_eval_f32(&m, t, k, out, n); });
        tmk_specialize(was);
        break;
    }
    case Kind::batched: {
        const size_t nch = r.nch;
        visit([&, nch] { return tmk_eval_batched_f32(&m, t, io.ch.data(), io.out.data(), nch, n); });
        break;
    }
    case Kind::table: {
        const tmk_lut *lut = lut_for(r.basis, r.entries);
        visit([&, lut] { return tmk_eval_lut_f32(lut, t, k, out, n); });
        break;
    }
    case Kind::naive_native:
        visit([&] {
            tmk_peer_naive_native(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
            return TMK_OK;
        });
        break;
    case Kind::naive_baseline:
        visit([&] {
            tmk_peer_naive_baseline(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
            return TMK_OK;
        });
        break;
    case Kind::glm:
#ifdef TMK_BENCH_HAVE_GLM
        visit([&] {
            tmk_peer_glm(mf, t, k.k[0], k.k[1], k.k[2], k.k[3], out, n);
            return TMK_OK;
        });
#endif
        break;
    }
}

// ---- Correctness ---------------------------------------------------------------------------------

[[noreturn]] void wrong(const Row &r, size_t c, size_t i, const float *t, const tmk_knots_f32 &k,
                        double got, double want, double tol, const char *against)
{
    std::fprintf(stderr,
                 "\ntmk_bench: %s is WRONG: channel %zu, sample %zu (t=%.9g, knots %.9g %.9g %.9g %.9g):\n"
                 "  got %.9g, %s %.9g, distance %.3g > %.3g allowed by tmk.h's contract.\n"
                 "  A benchmark of a wrong kernel is worthless: fix the kernel, then measure.\n",
                 r.name().c_str(), c, i, (double)t[i], (double)k.k[0][i], (double)k.k[1][i],
                 (double)k.k[2][i], (double)k.k[3][i], got, against, want, std::fabs(got - want), tol);
    std::exit(3);
}

// One call on outputs poisoned with NaN (so a call that writes nothing cannot pass on what an
// earlier row left there), then every output sample against the reference (the reference itself
// against the exact value), within the distance tmk.h's contract allows both of them.
void check_row(const Row &r, const Io &io)
{
    for (float *o : io.out) std::fill(o, o + r.n, NAN);
    with_call(r, io, [&](auto &&call) { expect_ok(call(), r); });
    const tmk_basis m = basis_of(r.basis);
    const double e = r.kind == Kind::table ? tmk_lut_weight_error(lut_for(r.basis, r.entries)) : 0;
    const size_t block = 4096;
    std::vector<float> ref(block);
    for (size_t c = 0; c < io.ch.size(); c++) {
        const tmk_knots_f32 &k = io.ch[c];
        for (size_t b = 0; b < r.n; b += block) {
            const size_t len = std::min(block, r.n - b);
            const tmk_knots_f32 kb = {{k.k[0] + b, k.k[1] + b, k.k[2] + b, k.k[3] + b}};
            expect_ok(tmk_eval_reference_f32(&m, io.t + b, kb, ref.data(), len), r);
            for (size_t i = b; i < b + len; i++) {
                const double kd[4] = {k.k[0][i], k.k[1][i], k.k[2][i], k.k[3][i]};
                const double got = io.out[c][i];
                const double own = r.kind == Kind::table ? table_bound(m, e, kd) : direct_bound(m, io.t[i], kd);
                if (r.kind == Kind::reference) {
                    const float kf[4] = {k.k[0][i], k.k[1][i], k.k[2][i], k.k[3][i]};
                    const double want = (double)exact_value(m, io.t[i], kf);
                    if (!(std::fabs(got - want) <= own)) wrong(r, c, i, io.t, k, got, want, own, "exact value");
                } else {
                    const double tol = own + direct_bound(m, io.t[i], kd);
                    if (!(std::fabs(got - ref[i - b]) <= tol)) wrong(r, c, i, io.t, k, got, ref[i - b], tol, "reference");
                }
            }
        }
    }
}

// ---- Timing ----------------------------------------------------------------------------------------

// CPU time of the process, the clock google-benchmark's rates use by default: on a shared
// machine it leaves out the time other jobs held the core.
double cpu_seconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double per_item_units(const Row &r)
{
    return r.kind == Kind::fma_peak ? model.peaks[(size_t)r.peak].lane_fmas(1 << 12) : r.items();
}

// ns per item of each row as last measured in this process, so a row can quote its reference
// and its limits from the same run.
std::map<std::string, double> latest_ns;

// A dependency's time: the value its own row measured, or, when it has not run (filtered out, or
// shuffled after this row), a short measurement of the same call here.
double dependency_ns(const Row &dep)
{
    const std::string name = dep.name();
    auto it = latest_ns.find(name);
    if (it != latest_ns.end()) return it->second;
    double best = INFINITY;
    const Io io = io_for(dep);
    with_call(dep, io, [&](auto &&call) {
        // Batches of k calls, k doubled until a batch takes 5 ms, so that reading the clock
        // (a system call) stays out of the measurement; then the best of three such batches.
        auto batch = [&](long k) {
            const double t0 = cpu_seconds();
            for (long i = 0; i < k; i++) call();
            return cpu_seconds() - t0;
        };
        long k = 1;
        while (batch(k) < 0.005) k *= 2;
        for (int rep = 0; rep < 3; rep++) best = std::min(best, batch(k) / (double)k);
    });
    return latest_ns[name] = best * 1e9 / per_item_units(dep);
}

// Which kernel served the call: its kind, as the library picks it.
std::string kernel_label(const Row &r)
{
    return r.is_tmk() && r.kind != Kind::table ? tmk_kind_name(model.kind_of(r)) : "";
}

std::set<std::string> checked;

void run_row(benchmark::State &st, const Row &r)
{
    if (r.is_tmk() && tmk_isa_select(r.isa) != TMK_OK) {
        st.SkipWithError("ISA not available");
        return;
    }
    const Io io = io_for(r);
    if (!r.is_limit() && checked.insert(r.name()).second) check_row(r, io);

    double ref = NAN, bound = NAN;
    std::string which;
    if (!r.is_limit()) {
        Row ref_row{Kind::reference};
        ref_row.basis = r.basis;
        ref_row.n = r.n;
        ref = r.kind == Kind::reference ? NAN : dependency_ns(ref_row);
        bound = roofline_ns(model, r, dependency_ns, which);
    }

    double t0 = 0, t1 = 0;
    with_call(r, io, [&](auto &&call) {
        t0 = cpu_seconds();
        for (auto _ : st) {
            call();
            benchmark::ClobberMemory();
        }
        t1 = cpu_seconds();
    });
    const double units = per_item_units(r), iters = (double)st.iterations();
    const double ns = (t1 - t0) * 1e9 / (iters * units);
    // A limit is what the machine can do: keep its best measurement (google-benchmark calls a
    // row several times while it sizes the run), so noise cannot lower the bar.
    auto it = latest_ns.find(r.name());
    latest_ns[r.name()] = r.is_limit() && it != latest_ns.end() ? std::min(it->second, ns) : ns;

    using C = benchmark::Counter;
    st.SetItemsProcessed((int64_t)(iters * units));
    if (r.kind == Kind::fma_peak) {
        st.counters["lane_fma_per_ns"] = C(units * 1e-9, C::kIsIterationInvariantRate);
        return;
    }
    st.SetBytesProcessed((int64_t)(iters * r.bytes()));
    st.counters["ns_per_sample"] = C(units * 1e-9, C::kIsIterationInvariantRate | C::kInvert);
    if (r.is_limit()) return;
    st.counters["speedup"] = r.kind == Kind::reference ? 1.0 : ref / ns;
    st.counters["limit_frac"] = bound / ns;
    const std::string k = kernel_label(r);
    st.SetLabel("vs " + which + (k.empty() ? "" : " " + k));
}

// ---- The matrix ----------------------------------------------------------------------------------

void add(const Row &r)
{
    if (r.bytes() > cfg.max_bytes) {
        std::fprintf(stderr, "tmk_bench: leaving out %s: its arrays need %.2f GiB (--max_gib)\n",
                     r.name().c_str(), r.bytes() / (1ull << 30));
        return;
    }
    benchmark::RegisterBenchmark(r.name().c_str(), [r](benchmark::State &st) { run_row(st, r); });
}

// Grouped by n (the pool holds one n), each group in dependency order: limits, references, tmk,
// peers; so a row finds what it quotes already measured.
void register_rows()
{
    for (size_t p = 0; p < model.peaks.size(); p++) {
        Row r{Kind::fma_peak};
        r.peak = (int)p;
        add(r);
    }
    for (size_t n : cfg.sizes) {
        const bool basis_rows = n == cfg.sizes.front();
        std::set<size_t> stream_ch(cfg.nchannels.begin(), cfg.nchannels.end());
        stream_ch.insert(1);
        for (size_t c : stream_ch)
            for (Kind k : {Kind::stream, Kind::stream_nt}) {
                if (k == Kind::stream_nt && !stream_nontemporal_supported()) continue;
                Row r{k};
                r.n = n;
                r.nch = c;
                add(r);
            }
        Row ref{Kind::reference};
        ref.n = n;
        add(ref);
        if (basis_rows)
            for (Basis b : other_bases) {
                ref.basis = b;
                add(ref);
            }
        for (tmk_isa isa : cfg.isas) {
            // Each basis as the library serves it, then forced through the general kernel.
            for (Kind k : {Kind::direct, Kind::direct_general}) {
                Row r{k};
                r.isa = isa;
                r.n = n;
                add(r);
                if (basis_rows)
                    for (Basis b : other_bases) {
                        r.basis = b;
                        add(r);
                    }
            }
            Row r{Kind::batched};
            r.isa = isa;
            r.n = n;
            for (size_t c : cfg.nchannels) {
                r.nch = c;
                add(r);
            }
            r.kind = Kind::table;
            r.nch = 1;
            for (size_t e : cfg.entries) {
                r.entries = e;
                add(r);
            }
        }
        Kind peers[] = {Kind::naive_native, Kind::naive_baseline, Kind::glm};
        for (Kind k : peers) {
#ifndef TMK_BENCH_HAVE_GLM
            if (k == Kind::glm) continue;
#endif
            Row r{k};
            r.n = n;
            add(r);
        }
    }
}

// ---- Display -------------------------------------------------------------------------------------

// Records every repetition for the report, and shows the rows either as google-benchmark's table
// or, in report mode, as one short line each on stderr (the summary goes to stdout).
class Recorder : public benchmark::ConsoleReporter {
  public:
    Results results;
    bool compact;
    explicit Recorder(bool compact_, OutputOptions o) : ConsoleReporter(o), compact(compact_) {}

    void ReportRuns(const std::vector<Run> &runs) override
    {
        for (const Run &run : runs) {
            const std::string name = run.run_name.function_name;
            if (run.error_occurred && compact)
                GetOutputStream() << "  " << name << ": " << run.error_message << "\n";
            // Repetitions are kept one by one; of the aggregates only the median, for runs with
            // --benchmark_report_aggregates_only.
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            if ((run.run_type != Run::RT_Iteration && !median) || run.error_occurred) continue;
            auto get = [&](const char *c) {
                auto it = run.counters.find(c);
                return it == run.counters.end() ? NAN : it->second.value;
            };
            const bool fma = name.rfind("limit/fma", 0) == 0;
            const double value = fma ? get("lane_fma_per_ns") : get("ns_per_sample");
            if (median)
                results.medians[name] = value;
            else
                results.values[name].push_back(value);
            results.labels[name] = run.report_label;
            if (compact) {
                std::ostream &o = GetOutputStream();
                char line[256];
                if (fma)
                    std::snprintf(line, sizeof line, "  %-44s %9.2f lane-FMA/ns\n", name.c_str(), get("lane_fma_per_ns"));
                else if (name.rfind("limit/", 0) == 0)
                    std::snprintf(line, sizeof line, "  %-44s %9.4f ns/sample %8.2f GB/s\n", name.c_str(),
                                  get("ns_per_sample"), get("bytes_per_second") * 1e-9);
                else
                    std::snprintf(line, sizeof line, "  %-44s %9.4f ns/sample %8.1fx %6.1f%% %s\n",
                                  name.c_str(), get("ns_per_sample"), get("speedup"),
                                  100 * get("limit_frac"), run.report_label.c_str());
                o << line << std::flush;
            }
        }
        if (!compact) ConsoleReporter::ReportRuns(runs);
    }
};

// ---- Command line ----------------------------------------------------------------------------------

void usage(const char *argv0)
{
    std::printf(
        "usage: %s [google-benchmark flags] [options]\n"
        "  --report            after the rows, print the summary and the lookup-table tradeoff report\n"
        "  --report_out=FILE   also write the report as JSON (for plot.py)\n"
        "  --full              the whole matrix (default: the documented subset, see below)\n"
        "  --isa=LIST          tmk ISAs to time, e.g. avx2,avx512 (default: every available one)\n"
        "  --sizes=LIST        n values, e.g. 1024,2^22 (default 1024,65536,2^24; full: 256,1024,\n"
        "                      4096,65536,2^22,2^24); the other bases' rows use the smallest\n"
        "  --channels=LIST     batched channel counts (default 1,4,8; full: 1,2,3,4,8)\n"
        "  --entries=LIST      table sizes (default and full: 16,64,256,1000,4096,65536)\n"
        "  --accuracy_samples=N t values for the accuracy table (default 2^20)\n"
        "  --max_gib=X         leave out rows whose arrays exceed X GiB (default 3.5)\n"
        "  --rows=compact|full how to show rows (default: compact with --report, else full)\n"
        "google-benchmark flags work as usual: --benchmark_filter, --benchmark_repetitions,\n"
        "--benchmark_min_time (1.7.1: seconds, no suffix), --benchmark_out, --benchmark_out_format.\n"
        "Rows are grouped by n; a shuffled order (--benchmark_enable_random_interleaving) works but\n"
        "rebuilds the input arrays whenever n changes.\n\n",
        argv0);
}

[[noreturn]] void bad_arg(const std::string &a, const char *why)
{
    std::fprintf(stderr, "tmk_bench: %s: %s (see --help)\n", a.c_str(), why);
    std::exit(2);
}

std::vector<std::string> split(const std::string &s)
{
    std::vector<std::string> v;
    size_t p = 0;
    while (p <= s.size()) {
        size_t q = s.find(',', p);
        if (q == std::string::npos) q = s.size();
        if (q > p) v.push_back(s.substr(p, q - p));
        p = q + 1;
    }
    return v;
}

// "4096", "2^22", "64k", "16M".
size_t parse_count(const std::string &s, const std::string &arg)
{
    char *end = nullptr;
    unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (end == s.c_str()) bad_arg(arg, "not a number");
    if (*end == '^') {
        const unsigned long long e = std::strtoull(end + 1, &end, 10);
        if (e > 40) bad_arg(arg, "exponent too large");
        unsigned long long p = 1;
        for (unsigned long long i = 0; i < e; i++) p *= v;
        v = p;
    } else if (*end == 'k' || *end == 'K') {
        v <<= 10, end++;
    } else if (*end == 'M') {
        v <<= 20, end++;
    }
    if (*end || v == 0) bad_arg(arg, "not a positive count");
    return (size_t)v;
}

std::vector<size_t> parse_counts(const std::string &list, const std::string &arg)
{
    std::vector<size_t> v;
    for (const std::string &s : split(list)) v.push_back(parse_count(s, arg));
    if (v.empty()) bad_arg(arg, "empty list");
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

std::vector<tmk_isa> parse_isas(const std::string &list, const std::string &arg)
{
    std::vector<tmk_isa> v;
    for (const std::string &s : split(list)) {
        int found = -1;
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (s == tmk_isa_name((tmk_isa)i)) found = i;
        if (found < 0) bad_arg(arg, ("unknown ISA " + s).c_str());
        if (!tmk_isa_available((tmk_isa)found)) bad_arg(arg, (s + " is not available on this machine").c_str());
        v.push_back((tmk_isa)found);
    }
    return v;
}

bool value_of(const std::string &a, const char *flag, std::string &v)
{
    const size_t l = std::strlen(flag);
    if (a.compare(0, l, flag) != 0 || a.size() <= l || a[l] != '=') return false;
    v = a.substr(l + 1);
    return true;
}

} // namespace
} // namespace tb

int main(int argc, char **argv)
{
    using namespace tb;
    // google-benchmark consumes its own flags; note the two the summary should quote first.
    bool listing = false;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i], v;
        if (value_of(a, "--benchmark_min_time", v)) cfg.min_time = v;
        if (value_of(a, "--benchmark_repetitions", v)) cfg.repetitions = v;
        if (a.rfind("--benchmark_list_tests", 0) == 0) listing = a.find("=false") == std::string::npos;
        // google-benchmark answers --help with its own flags and exits: ours first.
        if (a == "--help" || a == "-h") usage(argv[0]);
    }
    benchmark::Initialize(&argc, argv);

    bool report = false;
    std::string rows_mode, isas, sizes, channels, entries;
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        std::string v;
        if (a == "--report") {
            report = true;
        } else if (a == "--full") {
            cfg.full = true;
        } else if (value_of(a, "--report_out", v)) {
            cfg.report_out = v;
        } else if (value_of(a, "--isa", v)) {
            isas = v;
        } else if (value_of(a, "--sizes", v)) {
            sizes = v;
        } else if (value_of(a, "--channels", v)) {
            channels = v;
        } else if (value_of(a, "--entries", v)) {
            entries = v;
        } else if (value_of(a, "--accuracy_samples", v)) {
            cfg.accuracy_samples = parse_count(v, a);
        } else if (value_of(a, "--max_gib", v)) {
            cfg.max_bytes = std::atof(v.c_str()) * (1ull << 30);
        } else if (value_of(a, "--rows", v) && (v == "compact" || v == "full")) {
            rows_mode = v;
        } else {
            bad_arg(a, "unknown option");
        }
    }
    if (isas.empty()) {
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (tmk_isa_available((tmk_isa)i)) cfg.isas.push_back((tmk_isa)i);
    } else {
        cfg.isas = parse_isas(isas, "--isa");
    }
    cfg.sizes = parse_counts(!sizes.empty() ? sizes : cfg.full ? "256,1024,4096,65536,2^22,2^24" : "1024,65536,2^24", "--sizes");
    cfg.nchannels = parse_counts(!channels.empty() ? channels : cfg.full ? "1,2,3,4,8" : "1,4,8", "--channels");
    cfg.entries = parse_counts(!entries.empty() ? entries : "16,64,256,1000,4096,65536", "--entries");
    for (size_t e : cfg.entries)
        if (e < 2 || e > TMK_LUT_MAX_ENTRIES) bad_arg("--entries", "a table has 2 .. 2^20 entries");

    // The counts must come from the code the library runs: refuse to go on if they drifted.
    const std::string drift = check_counted_code();
    if (!drift.empty()) {
        std::fprintf(stderr, "tmk_bench: the counted code no longer matches the library:\n%s", drift.c_str());
        return 2;
    }
    model.reference = count_reference();
    model.table = count_table();
    model.glm = count_glm();
    for (int k = 0; k < TMK_KIND_COUNT; k++) {
        model.direct[(tmk_kind)k] = count_direct((tmk_kind)k);
        for (size_t c : cfg.nchannels) model.batched[{(tmk_kind)k, c}] = count_batched((tmk_kind)k, c);
    }
    model.peaks = available_fma_peaks();

    register_rows();
    const bool compact = !listing && (rows_mode.empty() ? report : rows_mode == "compact");
    Recorder rec(compact, isatty(1) ? benchmark::ConsoleReporter::OO_ColorTabular
                                    : benchmark::ConsoleReporter::OO_Tabular);
    if (compact) rec.SetOutputStream(&std::cerr);
    benchmark::RunSpecifiedBenchmarks(&rec);
    for (const auto &kv : latest_ns)
        if (!rec.results.values.count(kv.first) && !rec.results.medians.count(kv.first))
            rec.results.quick[kv.first] = kv.first.rfind("limit/fma", 0) == 0 ? 1.0 / kv.second : kv.second;
    if (report && !listing) print_report(cfg, model, rec.results);
    benchmark::Shutdown();
    for (auto &l : luts) tmk_lut_destroy(l.second);
    return 0;
}
