#include "pide/host_sim/csv_output.hpp"

#include <cstdio>
#include <stdexcept>

namespace pide::host_sim {

namespace {

void append_row(std::string& out, std::initializer_list<double> values) {
    char buffer[40];
    bool first = true;
    for (const double v : values) {
        if (!first) out += ',';
        first = false;
        std::snprintf(buffer, sizeof buffer, "%.9g", v);
        out += buffer;
    }
    out += '\n';
}

}  // namespace

std::string trace_csv(const pide::sim::RunResult& result) {
    std::string out = result.has_observer_error ? "t,u_norm,U,u_outlet,status,bad_samples,e_norm"
                                                : "t,u_norm,U,u_outlet,status,bad_samples";
    const std::vector<std::uint32_t>* instructions = result.pil ? &result.pil->step_instructions : nullptr;
    out += instructions ? ",instructions\n" : "\n";
    out.reserve(out.size() + result.trace.size() * 76);
    char e_norm[40];
    for (const pide::sim::TraceRow& row : result.trace) {
        append_row(out, {row.t_s, row.u_norm, row.input, row.outlet});
        out.pop_back();  // the newline: the counts follow
        out += ',';
        out += std::to_string(row.status);
        out += ',';
        out += std::to_string(row.bad_samples);
        if (result.has_observer_error) {
            std::snprintf(e_norm, sizeof e_norm, ",%.9g", row.e_norm);
            out += e_norm;
        }
        if (instructions) {
            const auto row_index = static_cast<std::size_t>(&row - result.trace.data());
            out += ',';
            out += std::to_string(row_index < instructions->size() ? (*instructions)[row_index] : 0u);
        }
        out += '\n';
    }
    return out;
}

std::string field_csv(const pide::sim::Field& field) {
    if (field.u.size() != field.t_s.size() * field.x.size()) {
        throw std::invalid_argument("field has " + std::to_string(field.u.size()) + " values for " +
                                    std::to_string(field.t_s.size()) + " x " + std::to_string(field.x.size()) +
                                    " nodes");
    }
    std::string out = "t,x,u\n";
    out.reserve(out.size() + field.u.size() * 36);
    for (std::size_t r = 0; r < field.t_s.size(); ++r) {
        for (std::size_t q = 0; q < field.x.size(); ++q) {
            append_row(out, {field.t_s[r], field.x[q], field.u[r * field.x.size() + q]});
        }
    }
    return out;
}

std::string field_matrix_csv(const pide::sim::Field& field) {
    if (field.u.size() != field.t_s.size() * field.x.size()) return field_csv(field);  // names the mismatch
    std::string out = "t";
    char buffer[40];
    for (const double x : field.x) {
        std::snprintf(buffer, sizeof buffer, ",%.9g", x);
        out += buffer;
    }
    out += '\n';
    out.reserve(out.size() + field.u.size() * 17);
    for (std::size_t r = 0; r < field.t_s.size(); ++r) {
        std::snprintf(buffer, sizeof buffer, "%.9g", field.t_s[r]);
        out += buffer;
        for (std::size_t q = 0; q < field.x.size(); ++q) {
            std::snprintf(buffer, sizeof buffer, ",%.9g", field.u[r * field.x.size() + q]);
            out += buffer;
        }
        out += '\n';
    }
    return out;
}

}  // namespace pide::host_sim
