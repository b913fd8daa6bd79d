// pide/plot/decimate.hpp - thinning a long polyline without changing its look.
//
// Points (already in pixels, in drawing order) are grouped into runs that
// fall into the same column of width `column_px`; each run is replaced by its
// first, lowest, highest and last point, in their original order. The drawn
// envelope is unchanged to within a column, and a series of any length costs
// at most 4 points per column. Non-finite points are dropped.
#pragma once

#include <vector>

#include "pide/plot/svg_document.hpp"

namespace pide::plot {

std::vector<Point> decimate_by_column(const std::vector<Point>& points, double column_px = 1.0);

}  // namespace pide::plot
