// interleave.hpp -- the target comparisons timed as interleaved rounds, apart from the google-benchmark rows.
#ifndef TMK_BENCH_INTERLEAVE_HPP
#define TMK_BENCH_INTERLEAVE_HPP
#include <vector>
#include "calls.hpp"
#include "config.hpp"
#include "results.hpp"
#include "row.hpp"

namespace tb {

// The variants of each contest (what one target line compares); rows are the registered rows
// (the spline variants come from them).
std::vector<std::vector<Row>> contests(const Config &cfg, const std::vector<Row> &rows);
// Issue 14's yardstick and layout rows at n = 1024 (interleaved rounds only).
std::vector<Row> yard_rows(const Config &cfg);
// Times the contests' variants in turn, round after round, into res.rounds, each variant
// checked first; the arrays come from session.pool, emptied after.
void run_interleaved(const Config &cfg, Session &session, const std::vector<Row> &rows, Results &res);

} // namespace tb
#endif
