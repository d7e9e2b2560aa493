// report.hpp -- the summary tmk_bench --report prints after the rows and the interleaved rounds.
#ifndef TMK_BENCH_REPORT_HPP
#define TMK_BENCH_REPORT_HPP
#include <vector>
#include "config.hpp"
#include "model.hpp"
#include "results.hpp"
#include "row.hpp"

namespace tb {

// The summary on stdout: the tables (tables.cpp), the lookup-table tradeoff (tradeoff.cpp), the
// targets (targets.cpp); with cfg.report_out also the JSON for plot.py (json.cpp).
void print_report(const Config &cfg, const Model &model, const std::vector<Row> &rows, const Results &res);

} // namespace tb
#endif
