#include "pide/plot/decimate.hpp"

#include <algorithm>
#include <cmath>

namespace pide::plot {

std::vector<Point> decimate_by_column(const std::vector<Point>& points, double column_px) {
    std::vector<Point> out;
    std::size_t run_begin = 0;
    std::vector<Point> finite;
    finite.reserve(points.size());
    for (const Point& p : points) {
        if (std::isfinite(p.x) && std::isfinite(p.y)) finite.push_back(p);
    }
    const auto column_of = [column_px](const Point& p) { return std::floor(p.x / column_px); };
    while (run_begin < finite.size()) {
        std::size_t run_end = run_begin + 1;
        const double column = column_of(finite[run_begin]);
        while (run_end < finite.size() && column_of(finite[run_end]) == column) ++run_end;
        std::size_t lowest = run_begin;
        std::size_t highest = run_begin;
        for (std::size_t i = run_begin; i < run_end; ++i) {
            if (finite[i].y < finite[lowest].y) lowest = i;
            if (finite[i].y > finite[highest].y) highest = i;
        }
        std::size_t keep[] = {run_begin, lowest, highest, run_end - 1};
        std::sort(std::begin(keep), std::end(keep));
        for (std::size_t k = 0; k < 4; ++k) {
            if (k > 0 && keep[k] == keep[k - 1]) continue;
            out.push_back(finite[keep[k]]);
        }
        run_begin = run_end;
    }
    return out;
}

}  // namespace pide::plot
