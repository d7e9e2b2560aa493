// matrix.hpp -- the rows of one run: each row family (a file each) adds the rows its part of the report reads.
#ifndef TMK_BENCH_MATRIX_HPP
#define TMK_BENCH_MATRIX_HPP
#include <set>
#include <string>
#include <vector>
#include "config.hpp"
#include "model.hpp"
#include "row.hpp"

namespace tb {

// Rows are collected first, each name once, then registered grouped by n and precision (the pool
// holds one group), each group in the order its rows were wanted: limits, references, tmk rows
// (a spline row after the direct row it quotes), peers; so a row finds what it quotes already
// measured.
class Matrix {
    std::vector<Row> rows_;
    std::set<std::string> names_;

  public:
    void want(const Row &r)
    {
        if (names_.insert(r.name()).second) rows_.push_back(r);
    }
    std::vector<Row> ordered() const;
};

// A row family: the rows one part of the report reads, for the run's configuration. The model
// holds the FMA peaks only at this point (its counts follow from the rows).
typedef void Family(Matrix &m, const Config &cfg, const Model &model);
Family strategy_rows; // family_strategies.cpp: limits and the strategy matrix (the summary's tables)
Family target_rows;   // family_targets.cpp: the rows a target line names that the matrix may lack
Family spline_rows;   // family_splines.cpp: whole splines, each after the direct row it is compared with
Family curve_rows;    // family_curves.cpp: curve objects (eval, create, peers, their streaming limits)
Family arclen_rows;   // family_arclen.cpp: arc length (u at length, sampling, create, the user's peer)

// A new family: family_NAME.cpp defining NAME_rows, declared above, listed in matrix.cpp's
// families and in bench/meson.build. A new kind of call also needs its Kind (row.hpp: the enum,
// kind_name and the is_/has_ predicates), its call in calls.hpp's with_call, its contract path
// in oracle.hpp (and its inputs in check.hpp's check_row), and for the roofline its counts in
// Model::kind_of and fma_ops; the report reads it by building the same Row (mk).

// The families' names, in the order they are asked (--families picks some).
extern const char *const family_names[5];
// Every family's rows (those cfg.families names, or all), ordered for registration.
std::vector<Row> wanted_rows(const Config &cfg, const Model &model);

} // namespace tb
#endif
