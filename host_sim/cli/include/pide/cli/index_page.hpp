// pide/cli/index_page.hpp - DIR/index.html of the paper experiment set.
//
// A self-contained HTML page: a short description of the plant and settings,
// a table of the key numbers of every run (peak ||u||, ||u|| one period
// after t_F and at the end, absolute and relative to the peak, max |U|), the
// comparison figures, then every run's four plots with a caption. All text is
// HTML-escaped; images are referenced by relative path.
#pragma once

#include <string>
#include <vector>

#include "pide/cli/run_summary.hpp"

namespace pide::cli {

struct IndexRun {
    std::string folder;
    std::string caption;
    std::string settings;  ///< e.g. "D1 = 1, D2 = 2 (design), plant grid 1000, t_end 30"
    RunSummary summary;
};

struct IndexFigure {
    std::string file;
    std::string caption;
};

std::string index_html(const std::string& intro, const std::vector<IndexRun>& runs,
                       const std::vector<IndexFigure>& comparisons);

}  // namespace pide::cli
