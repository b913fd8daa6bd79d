#include "law_budget.hpp"

#include "pide/gains/generate.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/sim/input_line.hpp"
#include "pide/sim/loop_setup.hpp"
#include "pide/sim/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace pide::sim::budget {

namespace {

/// n when x/step is the whole number n (to 1e-9), else throws naming what.
std::size_t whole_steps(double x, double step, const char* what) {
    const double ratio = x / step;
    const double rounded = std::round(ratio);
    if (std::fabs(ratio - rounded) > 1e-9 * std::max(1.0, ratio))
        throw std::invalid_argument(std::string("law budget: ") + what + " is not a whole number of plant steps");
    return static_cast<std::size_t>(rounded);
}

constexpr double kGauss2 = 0.21132486540518713;  // (1 - 1/sqrt(3))/2
constexpr double kGauss4Nodes[4] = {0.06943184420297371, 0.33000947820757187, 0.6699905217924281, 0.9305681557970262};
constexpr double kGauss4Weights[4] = {0.17392742256872692, 0.32607257743127307, 0.32607257743127307,
                                      0.17392742256872692};

/// Weights of a 2-point Gauss rule for \int_a^{a+h} k(s) v(s) ds with v linear between v(a) and
/// v(a+h): returns {weight of v(a), weight of v(a+h)}.
template <class Kernel>
std::pair<double, double> linear_cell_weights(Kernel&& k, double a, double h) {
    const double k_low = k(a + kGauss2 * h), k_high = k(a + (1.0 - kGauss2) * h);
    return {0.5 * h * ((1.0 - kGauss2) * k_low + kGauss2 * k_high),
            0.5 * h * (kGauss2 * k_low + (1.0 - kGauss2) * k_high)};
}

/// The exact terms' fixed weights on the plant grid and the input's periods.
struct ExactWeights {
    std::vector<double> field_left, field_right;     // S: cell i from node i (right side) to node i+1
    std::vector<double> outlet_newer, outlet_older;  // O: cell p = [p h, (p+1) h] in s, ends s = p h, (p+1) h
    // I at t_k: period p covers s in [p T, (p+1) T] (U_{k-1-p}); at t_k + T/2: [0, T/2] is U_k,
    // then [T/2 + p T, T/2 + (p+1) T] (U_{k-1-p}), the last one cut at D1.
    std::vector<double> input_now, input_mid;
    double input_mid_implicit = 0.0;
};

template <class Kernel>
double gauss4(Kernel&& k, double a, double b) {
    double sum = 0.0;
    for (std::size_t g = 0; g < 4; ++g) sum += kGauss4Weights[g] * k(a + (b - a) * kGauss4Nodes[g]);
    return (b - a) * sum;
}

ExactWeights exact_weights(const pide::solver::KernelSolution& kernels, std::size_t grid, double period_s, double d1,
                           double d2) {
    ExactWeights w;
    const double h = 1.0 / static_cast<double>(grid);
    const auto j1 = [&](double y) { return kernels.j1(std::clamp(y, 0.0, 1.0)); };
    const auto outlet_kernel = [&](double s) { return kernels.g1(std::clamp(1.0 - s / d2, 0.0, 1.0)) / d2; };
    const auto input_kernel = [&](double s) { return kernels.j0(std::clamp(s / d1, 0.0, 1.0)); };
    for (std::size_t i = 0; i < grid; ++i) {
        const auto [left, right] = linear_cell_weights(j1, static_cast<double>(i) * h, h);
        w.field_left.push_back(left);
        w.field_right.push_back(right);
    }
    const std::size_t outlet_cells = whole_steps(d2, h, "D2");
    for (std::size_t p = 0; p < outlet_cells; ++p) {
        const auto [newer, older] = linear_cell_weights(outlet_kernel, static_cast<double>(p) * h, h);
        w.outlet_newer.push_back(newer);
        w.outlet_older.push_back(older);
    }
    const std::size_t periods = whole_steps(d1, period_s, "D1 over T");
    for (std::size_t p = 0; p < periods; ++p) {
        const double a = static_cast<double>(p) * period_s;
        w.input_now.push_back(gauss4(input_kernel, a, a + period_s));
        const double b = a + 0.5 * period_s;
        w.input_mid.push_back(gauss4(input_kernel, b, std::min(b + period_s, d1)));
    }
    w.input_mid_implicit = gauss4(input_kernel, 0.0, 0.5 * period_s);
    return w;
}

/// The plant's outlet at every plant step so far: u(1, t_n+) (the node's newer side) and u(1, t_n-).
struct OutletRecord {
    std::vector<double> right, left;
    void add(const Plant& plant) {
        right.push_back(plant.outlet());
        left.push_back(plant.outlet() - plant.jumps().back());
    }
};

void check_jumps_on_nodes(const Plant& plant) {
    const auto jumps = plant.jumps();
    const auto offsets = plant.jump_offsets();
    for (std::size_t i = 0; i < jumps.size(); ++i)
        if (std::fabs(offsets[i] + 0.5 * jumps[i]) > 1e-12 * (1.0 + std::fabs(jumps[i])))
            throw std::invalid_argument("law budget: a jump of the field is not on a plant node");
}

double exact_field(const ExactWeights& w, const Plant& plant) {
    check_jumps_on_nodes(plant);
    const auto u = plant.field();
    const auto jumps = plant.jumps();
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < u.size(); ++i)
        sum += w.field_left[i] * (u[i] - jumps[i]) + w.field_right[i] * u[i + 1];
    return sum;
}

/// O at plant step n_end, from the record (steps 0..) and, ahead of it, extra (steps past the record).
double exact_outlet(const ExactWeights& w, const OutletRecord& record, const OutletRecord& ahead, long n_end,
                    const std::function<double(double)>& history, double h) {
    const long recorded = static_cast<long>(record.right.size());
    const auto right = [&](long n) {
        if (n < 0) return history(static_cast<double>(n) * h);
        return n < recorded ? record.right[static_cast<std::size_t>(n)]
                            : ahead.right[static_cast<std::size_t>(n - recorded)];
    };
    const auto left = [&](long n) {
        if (n <= 0) return history(static_cast<double>(n) * h);
        return n < recorded ? record.left[static_cast<std::size_t>(n)]
                            : ahead.left[static_cast<std::size_t>(n - recorded)];
    };
    double sum = 0.0;
    for (std::size_t p = 0; p < w.outlet_newer.size(); ++p) {
        const long n = n_end - static_cast<long>(p);  // the cell [t_{n-1}, t_n]
        sum += w.outlet_newer[p] * left(n) + w.outlet_older[p] * right(n - 1);
    }
    return sum;
}

/// The controller's law in double on its own records of samples and inputs (absolute step
/// indices; before step 0: the preload, sensor rows primed with step 0's), or with one part
/// of the hold-midpoint law reverted (Variant).
class SampledLaw {
public:
    SampledLaw(const pide::LawTables<double>& t, const pide::LawShape& shape, const Variant& v,
               const InitialState& initial, double period_s, const std::vector<double>& j0, double end_gain)
        : t_(t),
          variant_(v),
          initial_(initial),
          period_s_(period_s),
          sensors_(shape.sensor_count()),
          input_(t.input_coefficients, t.input_coefficients + t.input_tap_count),
          implicit_gain_(t.implicit_gain),
          jumps_(t.jump_coefficients, t.jump_coefficients + (t.jump_slots - t.jump_end_lag)) {
        if (v.rule_input) {
            for (std::size_t l = 1; l <= t.input_tap_count; ++l)
                input_[l - 1] = pide::delay_coefficient(shape.input, period_s, 1.0, j0.data(), l);
            implicit_gain_ = 1.0 / (1.0 - pide::delay_coefficient(shape.input, period_s, 1.0, j0.data(), 0));
        }
        if (v.no_window_ends && !jumps_.empty()) {
            std::fill(jumps_.begin(), jumps_.end(), 0.0);
            jumps_[0] = end_gain;  // the source increment's (c) alone
        }
    }

    struct Sums {
        double spatial = 0.0, outlet = 0.0, input = 0.0;  ///< A_s, A_o + E, A_i
    };

    /// Records step k's samples (k = the steps recorded so far) and returns its sums.
    Sums take(const std::vector<double>& samples) {
        const long k = static_cast<long>(rows_.size());
        const std::size_t width = t_.sensor_row_width;
        std::vector<double> row(width);
        for (std::size_t j = 0; j < width; ++j)
            row[j] = samples[j] - half_jump(k - static_cast<long>(j * t_.jump_stride));
        rows_.push_back(row);
        outlet_means_.push_back(samples.back() - half_jump(k - outlet_jump_lag()));
        Sums sums;
        for (std::size_t l = 0; l < t_.sensor_row_count; ++l) {
            const std::vector<double>& r = rows_[static_cast<std::size_t>(std::max(k - static_cast<long>(l), 0L))];
            for (std::size_t j = 0; j < width; ++j) sums.spatial += t_.spatial_coefficients[l * width + j] * r[j];
        }
        for (std::size_t l = 0; l < t_.outlet_tap_count; ++l)
            sums.outlet += t_.outlet_coefficients[l] * outlet_mean_at(k - static_cast<long>(l));
        for (std::size_t m = t_.jump_end_lag; m < t_.jump_slots; ++m)
            sums.outlet += jumps_[m - t_.jump_end_lag] * half_jump(k - static_cast<long>(m));
        for (std::size_t l = 1; l <= t_.input_tap_count; ++l)
            sums.input += input_[l - 1] * applied_at(k - static_cast<long>(l));
        for (std::size_t m = 0; m < first_moment_.size(); ++m)
            (m < field_nodes_ ? sums.spatial : sums.outlet) += first_moment_[m] * half_jump(k - static_cast<long>(m));
        return sums;
    }
    void push_applied(double u) { applied_.push_back(u); }
    /// Adds weights[m] h_m on line node m (the field's first field_nodes, then the outlet's lags).
    void add_first_moment(std::vector<double> weights, std::size_t field_nodes) {
        first_moment_ = std::move(weights);
        field_nodes_ = field_nodes;
    }
    double implicit_gain() const { return implicit_gain_; }

    /// U_m; before step 0 the mean of each period of the continuous past (PastInput::continuous),
    /// or its samples when the past is read as held.
    double applied_at(long m) const {
        if (m >= 0) return applied_[static_cast<std::size_t>(m)];
        const double at = initial_.input_history(static_cast<double>(m) * period_s_);
        return variant_.past_held ? at : 0.5 * (at + initial_.input_history(static_cast<double>(m + 1) * period_s_));
    }

private:
    long outlet_jump_lag() const { return static_cast<long>((sensors_ - 1) * t_.jump_stride); }
    /// The half jump that entered the inlet at step m (none before U_0 from a continuous past).
    double half_jump(long m) const {
        const long n = static_cast<long>(t_.inlet_lag);
        if (t_.jump_slots == 0 || (!variant_.past_held && m - n < 0)) return 0.0;
        return 0.5 * (applied_at(m - n) - applied_at(m - n - 1));
    }
    double outlet_mean_at(long m) const {
        if (m >= 0) return outlet_means_[static_cast<std::size_t>(m)];
        return initial_.outlet_history(static_cast<double>(m) * period_s_) - half_jump(m - outlet_jump_lag());
    }

    const pide::LawTables<double>& t_;
    Variant variant_;
    InitialState initial_;
    double period_s_;
    std::size_t sensors_;
    std::vector<double> input_;
    double implicit_gain_;
    std::vector<double> jumps_;
    std::vector<std::vector<double>> rows_;
    std::vector<double> outlet_means_, applied_;
    std::vector<double> first_moment_;
    std::size_t field_nodes_ = 0;
};

/// A_m - B_m on the line's nodes m T, m < (1 + D2)/T - 1 (law_budget.hpp).
std::vector<double> first_moment_weights(const pide::solver::KernelSolution& kernels, double period_s, double d2) {
    const auto line_kernel = [&](double eta) {
        return eta <= 1.0 ? kernels.j1(std::clamp(eta, 0.0, 1.0))
                          : kernels.g1(std::clamp(1.0 - (eta - 1.0) / d2, 0.0, 1.0)) / d2;
    };
    const std::size_t nodes = whole_steps(1.0 + d2, period_s, "1 + D2 over T") - 1;
    std::vector<double> weights(nodes);
    for (std::size_t m = 0; m < nodes; ++m) {
        const double eta = static_cast<double>(m) * period_s, mid = eta + 0.5 * period_s;
        weights[m] = gauss4(line_kernel, eta, mid) - gauss4(line_kernel, mid, eta + period_s);
    }
    return weights;
}

}  // namespace

std::string term_name(Term term) {
    switch (term) {
    case Term::sampled: return "sampled";
    case Term::exact_now: return "exact at t_k";
    case Term::exact_mid: return "exact at t_k + T/2";
    }
    return "?";
}

BudgetRun run_budget(const pide::gains::Config& given, const Variant& variant, double t_end_s,
                     std::optional<std::size_t> plant_grid, bool record_terms) {
    pide::gains::Config config = given;
    config.scalar_is_double = true;
    config.history_sums =
        pide::gains::HistorySumsSetting::direct;  // the budget's copy of the law reads the dot products
    const pide::gains::Generated generated = pide::gains::generate(config);
    pide::RuntimeParameters parameters = runtime_parameters(generated);
    pide::RuntimeController<double> controller(parameters);
    const pide::LawTables<double>& tables = controller.law_tables();
    if (tables.output.filter_gain != 1.0 || tables.output.saturation_enabled)
        throw std::invalid_argument("law budget: the law needs no output filter and no saturation");

    RunSettings settings;
    settings.t_end_s = t_end_s;
    settings.field_times = 2;
    LoopSpec spec = make_loop_spec(config, settings);
    const double period = config.period_s;
    std::size_t grid = plant_grid ? *plant_grid : spec.plant_grid;
    if (!plant_grid)
        while (std::fabs(std::round(0.5 * period * static_cast<double>(grid)) -
                         0.5 * period * static_cast<double>(grid)) > 1e-9)
            grid *= 2;
    spec.plant_grid = grid;
    const double h = 1.0 / static_cast<double>(grid);
    const double d1 = spec.plant.input_delay_s, d2 = spec.plant.state_delay_s;
    const std::size_t half_steps = whole_steps(0.5 * period, h, "T/2");
    whole_steps(d1, h, "D1");
    const ExactWeights weights = exact_weights(generated.solve.solution, grid, period, d1, d2);

    Plant plant(spec.plant, grid, spec.initial.u0, spec.initial.outlet_history);
    InputLine input(period, spec.initial.input_history);
    const auto advance = [&](Plant& p) { step_plant(p, input, d1); };
    OutletRecord outlet;
    outlet.add(plant);

    preload_histories(controller, spec.initial, period);
    SampledLaw law(tables, controller.law_shape(), variant, spec.initial, period, parameters.j0,
                   0.5 * period * generated.solve.solution.g1(0.0) / d2);
    if (variant.first_moment)
        law.add_first_moment(first_moment_weights(generated.solve.solution, period, d2),
                             whole_steps(1.0, period, "1 over T"));
    const std::size_t sensors = config.sensor_count;

    BudgetRun run;
    const std::size_t steps = static_cast<std::size_t>(std::floor(t_end_s / period + 1e-9)) + 1;
    const std::size_t steps_per_period = whole_steps(period, h, "T");
    const double t_quiet = 1.0 + d1 + d2 + 1.0, t_input_quiet = 1.0 + d2;
    double peak = 0.0, late = 0.0, max_input = 0.0, late_input = 0.0, copy_error = 0.0;
    std::vector<double> samples(sensors);
    for (std::size_t k = 0; k < steps; ++k) {
        const long kk = static_cast<long>(k);
        const double t_k = static_cast<double>(k) * period;
        read_sensors(plant, samples);
        const SampledLaw::Sums sums = law.take(samples);
        double spatial = sums.spatial, outlet_sum = sums.outlet;
        const double input_sum = sums.input;

        // Exact terms.
        const bool mid = record_terms || variant.spatial == Term::exact_mid || variant.outlet == Term::exact_mid;
        std::optional<Plant> ahead_plant;
        OutletRecord ahead;
        if (mid) {
            ahead_plant.emplace(plant);
            for (std::size_t s = 0; s < half_steps; ++s) {
                advance(*ahead_plant);
                ahead.add(*ahead_plant);
            }
        }
        const long n_now = static_cast<long>(plant.steps_done());
        TermRow terms;
        terms.t_s = t_k;
        terms.spatial = spatial;
        terms.outlet = outlet_sum;
        if (record_terms || variant.spatial == Term::exact_now) terms.spatial_now = exact_field(weights, plant);
        if (mid) terms.spatial_mid = exact_field(weights, *ahead_plant);
        if (record_terms || variant.outlet == Term::exact_now)
            terms.outlet_now = exact_outlet(weights, outlet, ahead, n_now, spec.initial.outlet_history, h);
        if (mid)
            terms.outlet_mid = exact_outlet(weights, outlet, ahead, n_now + static_cast<long>(half_steps),
                                            spec.initial.outlet_history, h);
        if (variant.spatial != Term::sampled)
            spatial = variant.spatial == Term::exact_mid ? terms.spatial_mid : terms.spatial_now;
        if (variant.outlet != Term::sampled)
            outlet_sum = variant.outlet == Term::exact_mid ? terms.outlet_mid : terms.outlet_now;
        const auto held_before = [&](std::size_t p) { return law.applied_at(kk - 1 - static_cast<long>(p)); };
        // \int_from^to J(s/D1, 0) U(t_e - s) ds over a period before t = 0 (the history is not held).
        const auto history_cell = [&](double t_e, double from_s, double to_s) {
            return gauss4(
                [&](double s) {
                    return generated.solve.solution.j0(std::clamp(s / d1, 0.0, 1.0)) *
                           spec.initial.input_history(t_e - s);
                },
                from_s, to_s);
        };
        double input_now = 0.0, input_mid_rest = 0.0;
        for (std::size_t p = 0; p < weights.input_now.size(); ++p) {
            const bool held = kk - 1 - static_cast<long>(p) >= 0;
            const double a = static_cast<double>(p) * period, b = a + 0.5 * period;
            input_now += held ? weights.input_now[p] * held_before(p) : history_cell(t_k, a, a + period);
            input_mid_rest += held ? weights.input_mid[p] * held_before(p)
                                   : history_cell(t_k + 0.5 * period, b, std::min(b + period, d1));
        }
        double u_k = 0.0;
        if (variant.input == Term::sampled)
            u_k = law.implicit_gain() * (spatial + outlet_sum + input_sum);
        else if (variant.input == Term::exact_now)
            u_k = spatial + outlet_sum + input_now;
        else
            u_k = (spatial + outlet_sum + input_mid_rest) / (1.0 - weights.input_mid_implicit);
        if (!variant.changes_the_law() && variant.spatial == Term::sampled && variant.outlet == Term::sampled &&
            variant.input ==
                Term::sampled) {  // the loop applies the controller's U, so that both keep the same input history
            const double from_controller = controller.step(samples.data());
            copy_error = std::max(copy_error, std::fabs(from_controller - u_k));
            u_k = from_controller;
        }
        if (record_terms) {
            terms.applied = u_k;
            terms.input = input_sum + (1.0 - 1.0 / law.implicit_gain()) * u_k;
            terms.input_now = input_now;
            terms.input_mid = input_mid_rest + weights.input_mid_implicit * u_k;
            run.terms.push_back(terms);
        }
        law.push_applied(u_k);
        input.push(u_k);

        const double norm = plant.l2_norm();
        peak = std::max(peak, norm);
        if (t_k >= t_quiet - 1e-12) late = std::max(late, norm);
        max_input = std::max(max_input, std::fabs(u_k));
        if (t_k >= t_input_quiet - 1e-12) late_input = std::max(late_input, std::fabs(u_k));
        for (std::size_t s = 0; s < steps_per_period; ++s) {
            advance(plant);
            outlet.add(plant);
        }
    }
    run.m1 = late / peak;
    run.input_residual = late_input / max_input;
    run.copy_error = copy_error / max_input;
    run.plant_grid = grid;
    return run;
}

}  // namespace pide::sim::budget
