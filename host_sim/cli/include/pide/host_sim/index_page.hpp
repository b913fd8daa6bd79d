// pide/host_sim/index_page.hpp - DIR/index.html of the paper experiment set.
//
// A self-contained HTML page: a short description of the plant and settings
// with links (the configurations relative to the page, the gain tables), a contents line, a
// table of the key numbers of every run (peak ||u||, ||u|| one period after t_F
// and at the end, absolute and relative to the peak, max |U|), the comparison
// figures, further sections (the gains: text, links, figures), then every
// run's four plots with a caption. All text is HTML-escaped; images and
// links are relative paths.
#pragma once

#include <string>
#include <vector>

#include "pide/host_sim/run_summary.hpp"

namespace pide::host_sim {

struct IndexRun {
    std::string folder;
    std::string caption;
    std::string settings;  ///< e.g. "D1 = 1, D2 = 2 (design), plant grid 1000, t_end 30"
    RunSummary summary;
    bool marks_finite_time = false;  ///< its plots draw t_F (compensated runs)
};

struct IndexFigure {
    std::string file;
    std::string caption;
};

struct IndexLink {
    std::string href;
    std::string text;
};

/// "label: a, b, c." (in a paragraph) or one list item (in a section).
struct IndexLinkGroup {
    std::string label;
    std::vector<IndexLink> links;
};

struct IndexSection {
    std::string id;
    std::string heading;
    std::string text;
    std::vector<IndexLinkGroup> links;  ///< a list under the text, one item per group
    std::vector<IndexFigure> figures;
};

struct IndexPage {
    std::string intro;
    std::vector<IndexLinkGroup> sources;  ///< after the intro: the configurations, the gain tables
    std::vector<IndexRun> runs;
    std::vector<IndexFigure> comparisons;
    std::vector<IndexSection> sections;  ///< after the comparisons
};

std::string index_html(const IndexPage& page);

}  // namespace pide::host_sim
