#include "pide/gains/history_sums.hpp"

#include <chrono>

#include "pide/gains/generate.hpp"
#include "pide/gains/history_cost.hpp"
#include "pide/law_tables.hpp"

namespace pide::gains {

HistoryCoefficients history_coefficients(const Generated& generated) {
    const Config& config = generated.config;
    HistoryCoefficients c;
    if (config.feedback == pide::Feedback::outlet) {
        c.outlet = generated.filter.k_y;
        c.input.assign(generated.filter.k_u.begin() + 1, generated.filter.k_u.end());
        return c;
    }
    const pide::LawShape shape = law_shape(generated);
    c.outlet.assign(shape.outlet_tap_count(), 0.0);
    c.input.assign(shape.input_tap_count(), 0.0);
    // The midpoint law's correction replaces the plain outlet weights of the stored tables: built
    // on those, the plain part cancels exactly and leaves the smooth midpoint weights.
    const bool replaced = shape.jump_slots > 0;
    const std::vector<double> g1 = replaced ? as_stored(config, generated.tables.g1) : generated.tables.g1;
    const std::vector<double> j1 = replaced ? as_stored(config, generated.tables.j1) : generated.tables.j1;
    pide::build_outlet_coefficients(shape, g1.data(), j1.data(), c.outlet.data(), generated.correction.outlet.data());
    pide::build_input_coefficients(shape, generated.tables.j0.data(), c.input.data());
    return c;
}

std::vector<double> encode_history_sums(const ExponentialFit& fit) {
    std::vector<double> words{static_cast<double>(fit.segments.size()), static_cast<double>(fit.direct_lags.size())};
    for (const FittedSegment& s : fit.segments) {
        const pide::ExponentialSegment g = firmware_segment(s);
        words.insert(words.end(), {static_cast<double>(g.first_lag), static_cast<double>(g.tap_count),
                                   static_cast<double>(g.block_length), static_cast<double>(g.real_mode_count),
                                   static_cast<double>(g.pair_mode_count)});
    }
    for (const FittedSegment& s : fit.segments)
        for (const FittedPole& p : s.poles) {
            if (p.real)
                words.insert(words.end(), {p.z.real(), p.a.real()});
            else
                words.insert(words.end(), {p.z.real(), p.z.imag(), p.a.real(), p.a.imag()});
        }
    for (std::size_t l : fit.direct_lags) words.push_back(static_cast<double>(l));
    return words;
}

HistorySumsDesign design_history_sums(const Generated& generated) {
    const auto start = std::chrono::steady_clock::now();
    const HistoryCoefficients c = history_coefficients(generated);
    ExponentialFitOptions options;
    options.tolerance = generated.config.history_fit_tolerance();
    options.scalar_is_double = generated.config.scalar_is_double;
    HistorySumsDesign design;
    design.outlet_fit = fit_exponential_history(c.outlet, options);
    design.input_fit = fit_exponential_history(c.input, options);
    design.fitted = true;
    const bool automatic = generated.config.history_sums == HistorySumsSetting::automatic;
    if (automatic) {
        keep_cheaper_segments(design.outlet_fit);
        keep_cheaper_segments(design.input_fit);
    }
    // auto with no segment kept in either ring: the dot products (the header's history_sums = direct).
    if (!automatic || !design.outlet_fit.segments.empty() || !design.input_fit.segments.empty()) {
        design.outlet = encode_history_sums(design.outlet_fit);
        design.input = encode_history_sums(design.input_fit);
    }
    design.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return design;
}

}  // namespace pide::gains
