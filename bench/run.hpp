// run.hpp -- the rows as google-benchmark runs them: registration, each row's check and timed loop, the rows it quotes.
#ifndef TMK_BENCH_RUN_HPP
#define TMK_BENCH_RUN_HPP
#include <map>
#include <string>
#include <vector>
#include "calls.hpp"
#include "config.hpp"
#include "model.hpp"
#include "results.hpp"
#include "row.hpp"

namespace benchmark {
class State;
}

namespace tb {

// Holds what the rows share while google-benchmark runs them; the registered rows call back
// into it, so it must outlive run().
class Runner {
  public:
    Runner(Config &cfg, const Model &model, Session &session) : cfg_(cfg), model_(model), session_(session) {}
    Runner(const Runner &) = delete;
    Runner &operator=(const Runner &) = delete;
    // Registers the rows whose arrays fit cfg.max_bytes, notes every n a strategy row runs at in
    // cfg.matrix_sizes, and returns the rows registered.
    std::vector<Row> register_rows(const std::vector<Row> &rows);
    // Runs what google-benchmark's flags select; compact: one short line a row on stderr, else
    // google-benchmark's table on stdout. Returns every value seen, and the rows measured only as
    // another row's reference or limit.
    Results run(bool compact);

  private:
    Config &cfg_;
    const Model &model_;
    Session &session_;
    // ns per item of each row as last measured in this run, so a row can quote its reference
    // and its limits from the same run.
    std::map<std::string, double> latest_ns_;

    double dependency_ns(const Row &dep);
    std::string kernel_label(const Row &r) const;
    template <class S> void run_row_as(benchmark::State &st, const Row &r);
};

} // namespace tb
#endif
