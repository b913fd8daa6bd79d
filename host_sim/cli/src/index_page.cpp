#include "pide/cli/index_page.hpp"

#include <cmath>

#include "pide/plot/text_format.hpp"

namespace pide::cli {

namespace {

using pide::plot::compact_number;
using pide::plot::escape_xml;

std::string number(double v) { return std::isnan(v) ? "-" : compact_number(v, 3); }
std::string time_value(double t_s) { return std::isnan(t_s) ? "-" : compact_number(t_s, 6); }

std::string figure(const std::string& file, const std::string& caption) {
    return "<figure><a href=\"" + escape_xml(file) + "\"><img src=\"" + escape_xml(file) + "\" alt=\"" +
           escape_xml(caption) + "\"></a><figcaption>" + escape_xml(caption) + "</figcaption></figure>\n";
}

}  // namespace

std::string index_html(const std::string& intro, const std::vector<IndexRun>& runs,
                       const std::vector<IndexFigure>& comparisons) {
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<title>Delay-compensated backstepping: the paper's experiments</title>\n<style>\n"
        "body{font-family:Helvetica,Arial,sans-serif;margin:24px auto;max-width:1700px;color:#222}\n"
        "table{border-collapse:collapse;margin:12px 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}\n"
        "td:first-child,th:first-child,td:nth-child(2),th:nth-child(2){text-align:left}th{background:#f2f2f2}\n"
        ".grid{display:grid;grid-template-columns:repeat(2,minmax(0,1fr));gap:12px}\n"
        "figure{margin:0}img{width:100%;border:1px solid #ddd}figcaption{font-size:14px;color:#444}\n"
        "</style>\n</head>\n<body>\n<h1>Delay-compensated backstepping: the paper's experiments</h1>\n<p>" +
        escape_xml(intro) + "</p>\n<h2>Key numbers</h2>\n<table>\n<tr><th>run</th><th>settings</th><th>peak ||u||</th>"
        "<th>peak at t</th><th>||u|| one period after t_F</th><th>/ peak</th><th>||u|| at the end</th><th>/ peak</th>"
        "<th>max |U|</th></tr>\n";
    for (const IndexRun& run : runs) {
        const RunSummary& s = run.summary;
        html += "<tr><td><a href=\"#" + escape_xml(run.folder) + "\">" + escape_xml(run.caption) + "</a></td><td>" +
                escape_xml(run.settings) + "</td><td>" + number(s.peak_norm) + "</td><td>" + time_value(s.peak_time_s) +
                "</td><td>" + number(s.after_tf_norm) + " (t = " + time_value(s.after_tf_time_s) + ")</td><td>" +
                number(s.after_tf_ratio()) + "</td><td>" + number(s.end_norm) + " (t = " + time_value(s.end_time_s) +
                ")</td><td>" + number(s.end_ratio()) + "</td><td>" + number(s.max_abs_input) + "</td></tr>\n";
    }
    html += "</table>\n";
    if (!comparisons.empty()) {
        html += "<h2>Comparisons</h2>\n<div class=\"grid\">\n";
        for (const IndexFigure& f : comparisons) html += figure(f.file, f.caption);
        html += "</div>\n";
    }
    for (const IndexRun& run : runs) {
        html += "<h2 id=\"" + escape_xml(run.folder) + "\">" + escape_xml(run.caption) + "</h2>\n<p>" +
                escape_xml(run.settings) + ". Files: <a href=\"" + escape_xml(run.folder) +
                "/trace.csv\">trace.csv</a>, <a href=\"" + escape_xml(run.folder) +
                "/field.csv\">field.csv</a>, <a href=\"" + escape_xml(run.folder) +
                "/summary.txt\">summary.txt</a>.</p>\n<div class=\"grid\">\n";
        html += figure(run.folder + "/field_surface.svg", "u(x,t), " + run.caption + " (surface)");
        html += figure(run.folder + "/field_map.svg", "u(x,t), " + run.caption + " (colour map, t_F dashed)");
        html += figure(run.folder + "/norm.svg", "||u(t)||, " + run.caption + " (log axis, t_F dashed)");
        html += figure(run.folder + "/input.svg", "U(t), " + run.caption);
        html += "</div>\n";
    }
    html += "</body>\n</html>\n";
    return html;
}

}  // namespace pide::cli
