#include "pide/gains/header_writer.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

#include "pide/gains/digest.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains_format.hpp"
#include "pide/project_version.hpp"

namespace pide::gains {

namespace {

constexpr std::size_t kValuesPerLine = 4;

std::string table_literal(const std::vector<double>& table, bool as_double) {
    std::string text = "{\n";
    for (std::size_t i = 0; i < table.size(); ++i) {
        text += i % kValuesPerLine == 0 ? "    " : " ";
        text += as_double ? double_literal(table[i]) : float_literal(static_cast<float>(table[i]));
        text += ',';
        if (i % kValuesPerLine == kValuesPerLine - 1 || i + 1 == table.size()) text += '\n';
    }
    return text + "}";
}

struct Constant {
    std::string type;
    std::string name;
    std::string value;
    std::string comment;
};

/// The header's constants (the contract's settings and table lengths), in the contract's order.
std::vector<Constant> header_constants(const Generated& generated, std::uint64_t digest) {
    const pide::GainsSettings settings = gains_settings(generated);
    const pide::TableLengths lengths = pide::table_lengths(settings);
    auto length_constant = [&](const pide::GainsTableSpec& spec) {
        return Constant{"std::size_t", spec.length_name, std::to_string(lengths[spec.table]), spec.length_meaning};
    };

    std::vector<Constant> constants{
        {"std::uint32_t", "format_version", std::to_string(settings.format_version) + "U", "pide::kGainsFormatVersion"},
        {"const char*", "generator_version", std::string("\"") + pide::kProjectVersion + '"',
         "gains_gen that wrote this header"},
        {"std::uint64_t", "config_digest", hex_digest(digest) + "ULL", "FNV-1a 64 of the canonical configuration"},
        {"double", "input_delay_s", double_literal(settings.input_delay_s), "D1 [s]"},
        {"double", "state_delay_s", double_literal(settings.state_delay_s), "D2 [s]"},
        {"double", "period_s", double_literal(settings.period_s), "controller sample period T [s]"},
        {"std::size_t", "sensor_count", std::to_string(settings.sensor_count), "point sensors y_j = j/(M-1)"},
        {"::pide::Quadrature", "quadrature",
         std::string("::pide::Quadrature::") + pide::quadrature_name(settings.quadrature), ""},
        {"double", "output_filter_tau_s", double_literal(settings.output_filter_tau_s), "0: no output filter"},
        {"bool", "saturation_enabled", settings.saturation_enabled ? "true" : "false", ""},
        {"double", "saturation_lo", double_literal(settings.saturation_lo), ""},
        {"double", "saturation_hi", double_literal(settings.saturation_hi), ""},
        {"bool", "sensor_range_enabled", settings.sensor_range_enabled ? "true" : "false",
         "samples outside are faults"},
        {"double", "sensor_range_lo", double_literal(settings.sensor_range_lo), ""},
        {"double", "sensor_range_hi", double_literal(settings.sensor_range_hi), ""},
        {"bool", "command_limit_enabled", settings.command_limit_enabled ? "true" : "false", ""},
        {"double", "command_limit", double_literal(settings.command_limit), "|U_cmd| above it is flagged"},
        {"std::size_t", "reconstruction_factor", std::to_string(settings.reconstruction_factor),
         "fine nodes per sensor gap"},
    };
    auto length_constants = [&](pide::TableGroup group) {
        for (const pide::GainsTableSpec& spec : pide::kGainsTables)
            if (spec.group == group) constants.push_back(length_constant(spec));
    };
    length_constants(pide::TableGroup::kernel);
    constants.push_back({"bool", "source_correction", settings.source_correction ? "true" : "false",
                         "source-term correction of the reconstruction"});
    constants.push_back({"bool", "hold_midpoint", settings.hold_midpoint ? "true" : "false",
                         "spatial and outlet terms on the state at t_k + T/2"});
    length_constants(pide::TableGroup::correction);
    constants.push_back({"::pide::Feedback", "feedback",
                         std::string("::pide::Feedback::") + pide::feedback_name(settings.feedback),
                         "state: M sensors; outlet: y = u(1, t) alone"});
    constants.push_back({"std::size_t", "outlet_jump_lag", std::to_string(settings.outlet_jump_lag),
                         "M = (1 + D1)/T: k_y weighs y_k - (U_{k-M} - U_{k-M-1})/2 (outlet feedback), else 0"});
    length_constants(pide::TableGroup::filter);
    constants.push_back({"::pide::HistorySums", "history_sums",
                         std::string("::pide::HistorySums::") + pide::history_sums_name(settings.history_sums),
                         "outlet and input history sums: dot products, or exponential sums"});
    length_constants(pide::TableGroup::history);
    return constants;
}

/// The comment at the top: the format, the canonical configuration, the solve and the outlet filters.
void write_header_comment(std::ostream& out, const Generated& generated, std::uint64_t digest) {
    const Config& config = generated.config;
    out << "// Gain tables for " << (generated.outlet ? "pide::OutletController" : "pide::Controller")
        << ", generated by gains_gen. Do not edit.\n"
        << "// Format: pide/gains_format.hpp, version " << pide::kGainsFormatVersion << "; gains_gen "
        << pide::kProjectVersion << ".\n"
        << "// Configuration (canonical form, digest " << hex_digest(digest) << "):\n";
    std::istringstream canonical(canonical_form(config));
    for (std::string line; std::getline(canonical, line);) out << "//   " << line << '\n';
    out << "// Kernel solver: grid " << generated.solve.grid << ", estimated relative table error "
        << three_significant(generated.solve.error_estimate) << ", max |kernel| "
        << three_significant(generated.solve.max_abs) << ".\n";
    if (generated.outlet) {
        const OutletDesign& outlet = *generated.outlet;
        out << "// Outlet filters: observer grid " << outlet.observer_grid << ", observer gain grid "
            << outlet.gain.grid() << "; k_y " << outlet.y_window.length << " taps ("
            << three_significant(outlet.y_window.window_s) << " s, dropped tail "
            << three_significant(outlet.y_window.dropped_tail) << "), k_u " << outlet.u_window.length << " taps ("
            << three_significant(outlet.u_window.window_s) << " s, dropped tail "
            << three_significant(outlet.u_window.dropped_tail) << ").\n";
    }
}

/// The namespace's scalar, constants and tables.
void write_header_namespace(std::ostream& out, const Generated& generated, const std::vector<Constant>& constants) {
    const Config& config = generated.config;
    const std::string scalar = config.scalar_is_double ? "double" : "float";
    out << "#pragma once\n\n"
        << "#include <array>\n#include <cstddef>\n#include <cstdint>\n\n"
        << "#include \"pide/gains_format.hpp\"\n\n"
        << "namespace " << config.name_space << " {\n\n"
        << "using Scalar = " << scalar << ";\n";
    for (const Constant& constant : constants) {
        out << "inline constexpr " << constant.type << ' ' << constant.name << " = " << constant.value << ';';
        if (!constant.comment.empty()) out << "  // " << constant.comment;
        out << '\n';
    }
    for (const pide::GainsTableSpec& spec : pide::kGainsTables)
        out << "\n// " << spec.meaning << "\ninline constexpr std::array<Scalar, " << spec.length_name << "> "
            << spec.name << " = " << table_literal(generated.table(spec.table), config.scalar_is_double) << ";\n";
}

/// struct Gains, the namespace's constants and tables as the controller reads them, and the namespace's end.
void write_gains_struct(std::ostream& out, const Config& config, const std::vector<Constant>& constants) {
    const std::string qualified = "::" + config.name_space + "::";
    out << "\nstruct Gains {\n"
        << "    using Scalar = " << qualified << "Scalar;\n";
    for (const Constant& constant : constants)
        out << "    static constexpr " << constant.type << ' ' << constant.name << " = " << qualified << constant.name
            << ";\n";
    for (const pide::GainsTableSpec& spec : pide::kGainsTables)
        out << "    static constexpr std::array<Scalar, " << qualified << spec.length_name << "> " << spec.name << " = "
            << qualified << spec.name << ";\n";
    out << "};\n\n}  // namespace " << config.name_space << '\n';
}

}  // namespace

std::string header_text(const Generated& generated) {
    const std::uint64_t digest = config_digest(generated.config);
    const std::vector<Constant> constants = header_constants(generated, digest);
    std::ostringstream out;
    write_header_comment(out, generated, digest);
    write_header_namespace(out, generated, constants);
    write_gains_struct(out, generated.config, constants);
    return std::move(out).str();
}

}  // namespace pide::gains
