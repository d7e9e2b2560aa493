// report.cpp -- the summary's frame: the header (the CPU by vendor, family, model and name), the load note, the parts in order, the JSON.
#include "report.hpp"
#include <benchmark/benchmark.h>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>
#include "cpu.hpp"
#include "parts.hpp"

namespace tb {

void print_report(const Config &cfg, const Model &model, const std::vector<Row> &rows, const Results &res)
{
    const View v{cfg, model, rows, res};
    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::printf("\n==== tmk %s bench summary: %s, %d logical CPUs; %s; min_time %s, repetitions %s (medians)\n",
                tmk_version(), cpu_id().line().c_str(), benchmark::CPUInfo::Get().num_cpus, date,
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
    print_tables(v);
    print_curves(v);
    print_arclen(v);
    print_yardsticks(v);
    const Tradeoff tr = print_tradeoff(v);
    std::vector<std::string> ver = tr.verdict;
    const std::vector<Target> ts = targets(v);
    print_targets(ts, v);
    if (busy) {
        std::printf("%s\n", noise.c_str());
        ver.push_back(noise);
    }
    if (!cfg.report_out.empty()) write_json(v, tr.accuracy, ver, ts, date);
    std::fflush(stdout);
}

} // namespace tb
