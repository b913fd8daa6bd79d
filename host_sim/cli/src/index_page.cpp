#include "pide/host_sim/index_page.hpp"

#include <cmath>

#include "pide/plot/text_format.hpp"

namespace pide::host_sim {

namespace {

using pide::plot::compact_number;
using pide::plot::escape_xml;

std::string number(double v) { return std::isnan(v) ? "-" : compact_number(v, 3); }
std::string time_value(double t_s) { return std::isnan(t_s) ? "-" : compact_number(t_s, 6); }

std::string figure(const std::string& file, const std::string& caption) {
    return "<figure><a href=\"" + escape_xml(file) + "\"><img src=\"" + escape_xml(file) + "\" alt=\"" +
           escape_xml(caption) + "\"></a><figcaption>" + escape_xml(caption) + "</figcaption></figure>\n";
}

std::string link(const IndexLink& l) { return "<a href=\"" + escape_xml(l.href) + "\">" + escape_xml(l.text) + "</a>"; }

std::string link_list(const IndexLinkGroup& group) {
    std::string html = escape_xml(group.label) + ":";
    for (std::size_t k = 0; k < group.links.size(); ++k) html += (k == 0 ? " " : ", ") + link(group.links[k]);
    return html;
}

std::string figure_grid(const std::vector<IndexFigure>& figures) {
    if (figures.empty()) return {};
    std::string html = "<div class=\"grid\">\n";
    for (const IndexFigure& f : figures) html += figure(f.file, f.caption);
    return html + "</div>\n";
}

}  // namespace

std::string index_html(const IndexPage& page) {
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<title>Delay-compensated backstepping: the paper's experiments</title>\n<style>\n"
        "body{font-family:Helvetica,Arial,sans-serif;margin:24px auto;padding:0 16px;max-width:1700px;color:#222}\n"
        "*,*::before,*::after{box-sizing:border-box}\n"
        "table{border-collapse:collapse;margin:12px 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}\n"
        "td:first-child,th:first-child,td:nth-child(2),th:nth-child(2){text-align:left}th{background:#f2f2f2}\n"
        ".grid{display:grid;grid-template-columns:repeat(auto-fit,minmax(min(100%,620px),1fr));gap:12px}\n"
        "figure{margin:0}img{display:block;width:100%;height:auto;border:1px solid #ddd}"
        "figcaption{font-size:14px;color:#444;margin:4px 0 8px}\n"
        "</style>\n</head>\n<body>\n<h1>Delay-compensated backstepping: the paper's experiments</h1>\n<p>" +
        escape_xml(page.intro);
    for (const IndexLinkGroup& group : page.sources) {
        // Appended piece by piece: GCC 12 -O3 reports a false -Wrestrict for " " + std::string&&.
        html += ' ';
        html += link_list(group);
        html += '.';
    }
    html += "</p>\n<p>Contents: <a href=\"#key-numbers\">key numbers</a>";
    if (!page.comparisons.empty()) html += ", <a href=\"#comparisons\">comparisons</a>";
    for (const IndexSection& s : page.sections)
        html += ", <a href=\"#" + escape_xml(s.id) + "\">" + escape_xml(s.heading) + "</a>";
    html += ", the runs:";
    for (std::size_t k = 0; k < page.runs.size(); ++k)
        html += std::string(k == 0 ? " " : ", ") + "<a href=\"#" + escape_xml(page.runs[k].folder) + "\">" +
                escape_xml(page.runs[k].folder) + "</a>";
    html +=
        ".</p>\n<h2 id=\"key-numbers\">Key numbers</h2>\n<table>\n<tr><th>run</th><th>settings</th><th>peak ||u||</th>"
        "<th>peak at t [s]</th><th>||u|| one period after t_F (1 + t_F for outlet feedback)</th><th>/ "
        "peak</th><th>||u|| at the end</th>"
        "<th>/ peak</th><th>max |U|</th><th>max ||u|| after t_F + 1 (2 + t_F), / peak</th>"
        "<th>max |U| after 1 + D2 (2 + D2), / max |U|</th></tr>\n";
    for (const IndexRun& run : page.runs) {
        const RunSummary& s = run.summary;
        html += "<tr><td><a href=\"#" + escape_xml(run.folder) + "\">" + escape_xml(run.caption) + "</a></td><td>" +
                escape_xml(run.settings) + "</td><td>" + number(s.peak_norm) + "</td><td>" + time_value(s.peak_time_s) +
                "</td><td>" + number(s.after_tf_norm) + " (t = " + time_value(s.after_tf_time_s) + ")</td><td>" +
                number(s.after_tf_ratio()) + "</td><td>" + number(s.end_norm) + " (t = " + time_value(s.end_time_s) +
                ")</td><td>" + number(s.end_ratio()) + "</td><td>" + number(s.max_abs_input) + "</td><td>" +
                number(s.after_transit_ratio()) + "</td><td>" + number(s.input_after_ratio()) + "</td></tr>\n";
    }
    html += "</table>\n";
    if (!page.comparisons.empty()) {
        html += "<h2 id=\"comparisons\">Comparisons</h2>\n" + figure_grid(page.comparisons);
    }
    for (const IndexSection& s : page.sections) {
        html += "<h2 id=\"" + escape_xml(s.id) + "\">" + escape_xml(s.heading) + "</h2>\n";
        if (!s.text.empty()) html += "<p>" + escape_xml(s.text) + "</p>\n";
        if (!s.links.empty()) {
            html += "<ul>\n";
            for (const IndexLinkGroup& group : s.links) html += "<li>" + link_list(group) + "</li>\n";
            html += "</ul>\n";
        }
        html += figure_grid(s.figures);
    }
    for (const IndexRun& run : page.runs) {
        const std::string marked = run.marks_finite_time ? ", t_F dashed" : "";
        html += "<h2 id=\"" + escape_xml(run.folder) + "\">" + escape_xml(run.caption) + "</h2>\n<p>" +
                escape_xml(run.settings) + ". Files: <a href=\"" + escape_xml(run.folder) +
                "/trace.csv\">trace.csv</a>, <a href=\"" + escape_xml(run.folder) +
                "/field.csv\">field.csv</a>, <a href=\"" + escape_xml(run.folder) +
                "/summary.txt\">summary.txt</a>.</p>\n";
        html += figure_grid(
            {{run.folder + "/field_surface.svg", "u(x,t), " + run.caption + " (surface)"},
             {run.folder + "/field_map.svg", "u(x,t), " + run.caption + " (colour map" + marked + ")"},
             {run.folder + "/norm.svg", "||u(t)||, " + run.caption + " (log axis" + marked + ")"},
             {run.folder + "/input.svg", "U(t), " + run.caption + (run.marks_finite_time ? " (t_F dashed)" : "")}});
    }
    html += "</body>\n</html>\n";
    return html;
}

}  // namespace pide::host_sim
