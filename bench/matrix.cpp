// matrix.cpp -- the row families of a run, in the order they are asked, and the order rows run in.
#include "matrix.hpp"
#include <algorithm>

namespace tb {

std::vector<Row> Matrix::ordered() const
{
    std::vector<Row> v = rows_;
    std::stable_sort(v.begin(), v.end(), [](const Row &a, const Row &b) {
        return a.n != b.n ? a.n < b.n : a.prec < b.prec;
    });
    return v;
}

// A family asked earlier places its rows first within each (n, precision) group; a row a later
// family wants again keeps its first place.
const char *const family_names[5] = {"strategies", "targets", "splines", "curves", "arclen"};

std::vector<Row> wanted_rows(const Config &cfg, const Model &model)
{
    static Family *const families[] = {strategy_rows, target_rows, spline_rows, curve_rows, arclen_rows};
    Matrix m;
    for (size_t i = 0; i < sizeof families / sizeof families[0]; i++)
        if (cfg.families.empty() ||
            std::find(cfg.families.begin(), cfg.families.end(), family_names[i]) != cfg.families.end())
            families[i](m, cfg, model);
    return m.ordered();
}

} // namespace tb
