#include "pide/solver/outlet_observer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pide/solver/tables.hpp"
#include "pide/law_tables.hpp"
#include "sampled_plant.hpp"
#include "whole_steps.hpp"

namespace pide::solver {
namespace {

bool same_delay(double a, double b) { return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(b)); }

}  // namespace

void SampleRing::clear() {
    std::fill(values_.begin(), values_.end(), 0.0);
    head_ = 0;
}

OutletObserver::OutletObserver(const KernelSolution& solution, const ObserverGain& gain, double period_s,
                               Quadrature rule, const ObserverOptions& options)
    : period_s_(period_s) {
    constexpr const char* who = "pide::solver::OutletObserver";
    if (!(period_s > 0.0) || !std::isfinite(period_s))
        throw std::invalid_argument("pide::solver::OutletObserver: period must be > 0");
    const double d1 = solution.input_delay_s();
    const double d2 = solution.state_delay_s();
    if (!same_delay(gain.plant().input_delay_s, d1) || !same_delay(gain.plant().state_delay_s, d2))
        throw std::invalid_argument("pide::solver::OutletObserver: the observer gain was solved for other delays");
    if (!gain.plant().c || !gain.plant().f)
        throw std::invalid_argument("pide::solver::OutletObserver: the gain's plant needs c and f");
    grid_ = detail::require_whole_steps(1.0, period_s, who, "1");
    if (grid_ < 2) throw std::invalid_argument("pide::solver::OutletObserver: 1/T must be at least 2");
    input_steps_ = detail::require_whole_steps(d1, period_s, who, "D1");
    state_steps_ = detail::require_whole_steps(d2, period_s, who, "D2");

    sample_law(solution, rule);
    sample_plant(gain, options);
    const std::size_t nodes = grid_ + 1;
    estimate_.assign(nodes, 0.0);
    estimate_next_.assign(nodes, 0.0);
    source_.assign(nodes, 0.0);
    source_next_.assign(nodes, 0.0);
    mean_.assign(nodes, 0.0);
    jump_.assign(nodes, 0.0);
    jump_next_.assign(nodes, 0.0);
    predicted_.assign(nodes, 0.0);
    predicted_mean_.assign(nodes, 0.0);
    predicted_source_.assign(nodes, 0.0);
    track_jumps_ = options.track_input_jumps;
    law_sampling_ = options.law;
    if (law_sampling_ == OutletLawSampling::hold && !track_jumps_)
        throw std::invalid_argument("pide::solver::OutletObserver: the hold law needs track_input_jumps");
    coordinates_ = options.outlet;
    law_on_means_ = options.law_on_outlet_means;
    if ((coordinates_ == OutletCoordinates::jump_corrected || law_on_means_) && !track_jumps_)
        throw std::invalid_argument(
            "pide::solver::OutletObserver: jump-corrected outlet samples and the law on the outlet's means need "
            "track_input_jumps");
    outlet_history_ = SampleRing(std::max(law_.outlet.size(), state_steps_ + 1));
    const std::size_t jump_lags = track_jumps_ ? state_steps_ + grid_ + input_steps_ + 2 : input_steps_ + 1;
    input_history_ = SampleRing(std::max(law_.input.size(), jump_lags));
}

void OutletObserver::sample_law(const KernelSolution& solution, Quadrature rule) {
    const std::size_t n = grid_;
    const std::size_t nodes = n + 1;
    const double d1 = solution.input_delay_s();
    const double d2 = solution.state_delay_s();
    const ControllerTables tables = sample_tables(solution, period_s_, nodes, 1);
    const LawShape shape = make_law_shape({.rule = rule,
                                           .sensor_count = nodes,
                                           .reconstruction_factor = 1,
                                           .period_s = period_s_,
                                           .input_delay_s = d1,
                                           .state_delay_s = d2});
    law_.spatial.resize(nodes);
    for (std::size_t i = 0; i < n; ++i) law_.spatial[i] = spatial_coefficient(shape.spatial, tables.j1.data(), 0, i);
    law_.spatial[n] = spatial_outlet_coefficient(shape.spatial, tables.j1.data());
    law_.outlet.resize(shape.outlet.history_length);
    for (std::size_t l = 0; l < law_.outlet.size(); ++l)
        law_.outlet[l] = delay_coefficient(shape.outlet, period_s_, 1.0 / d2, tables.g1.data(), l);
    law_.input.resize(shape.input.history_length);
    for (std::size_t l = 0; l < law_.input.size(); ++l)
        law_.input[l] = delay_coefficient(shape.input, period_s_, 1.0, tables.j0.data(), l);
}

void OutletObserver::sample_plant(const ObserverGain& gain, const ObserverOptions& options) {
    const std::size_t n = grid_;
    const std::size_t nodes = n + 1;
    const double h = 1.0 / static_cast<double>(n);  // = T
    auto x = [h](std::size_t i) { return static_cast<double>(i) * h; };
    c_nodes_.resize(nodes);
    injection_.resize(nodes);
    const bool gain_on_nodes = gain.grid() % n == 0;
    for (std::size_t i = 0; i < nodes; ++i) {
        c_nodes_[i] = gain.plant().c(x(i));
        injection_[i] = gain_on_nodes ? gain.injection_node(i * (gain.grid() / n)) : gain.injection(x(i));
    }

    std::vector<double> by_y(nodes * nodes);  // by_y[j (N+1) + i] = f(x_i, y_j)
    for (std::size_t j = 0; j < nodes; ++j)
        for (std::size_t i = 0; i < nodes; ++i) by_y[j * nodes + i] = gain.plant().f(x(i), x(j));
    if (options.allow_low_rank) low_rank_ = low_rank_factor_samples(by_y, n, options.low_rank_tolerance);
    f_diagonal_.resize(nodes);
    if (low_rank_) {
        for (std::size_t i = 0; i < nodes; ++i) {
            double value = 0.0;
            for (std::size_t r = 0; r < low_rank_->rank; ++r) value += low_rank_->a[r][i] * low_rank_->b[r][i];
            f_diagonal_[i] = value;
        }
    } else {
        f_rows_.resize(nodes * nodes);
        for (std::size_t i = 0; i < nodes; ++i)
            for (std::size_t j = 0; j < nodes; ++j) f_rows_[i * nodes + j] = by_y[j * nodes + i];
        for (std::size_t i = 0; i < nodes; ++i) f_diagonal_[i] = f_rows_[i * nodes + i];
    }
    implicit_factor_.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) implicit_factor_[i] = 1.0 / (1.0 - 0.25 * h * h * f_diagonal_[i]);
}

void OutletObserver::reset() {
    std::fill(estimate_.begin(), estimate_.end(), 0.0);
    std::fill(source_.begin(), source_.end(), 0.0);
    outlet_history_.clear();
    input_history_.clear();
}

void OutletObserver::preload(const std::function<double(std::size_t lag)>& input,
                             const std::function<double(std::size_t lag)>& outlet) {
    reset();
    for (std::size_t lag = input_history_.length(); lag >= 1; --lag) input_history_.push(input(lag));
    for (std::size_t lag = outlet_history_.length(); lag >= 1; --lag) outlet_history_.push(outlet(lag));
    // outlet_history_.at(l) = y_{-1-l} until y_0 is pushed.
    const double newest = outlet_history_.at(0);
    const double delayed = outlet_history_.at(state_steps_);
    for (std::size_t i = 0; i <= grid_; ++i) source_[i] = c_nodes_[i] * delayed + injection_[i] * newest;
}

void OutletObserver::sweep(const SweepInput& in, const double* old_estimate, const double* old_source, double* next,
                           double* mean, double* source) const {
    const std::size_t n = grid_;
    const double h = 1.0 / static_cast<double>(n);
    const double half = 0.5 * h;
    const double* jump = in.jump;
    const std::size_t rank = this->rank();
    std::array<double, kMaxLowRank> running{};

    next[0] = in.inlet;
    const double outlet_known = old_estimate[n - 1] + half * (old_source[n - 1] + c_nodes_[n] * in.delayed);
    next[n] = in.zero_innovation
                  ? outlet_known
                  : (outlet_known + half * injection_[n] * in.outlet_sample) / (1.0 + half * injection_[n]);
    mean[n] = next[n];
    const double innovation = in.zero_innovation ? 0.0 : in.outlet_sample - next[n];
    source[n] = c_nodes_[n] * in.delayed + injection_[n] * innovation;
    for (std::size_t r = 0; r < rank; ++r) running[r] = half * low_rank_->b[r][n] * next[n];

    for (std::size_t i = n; i-- > 0;) {
        double integral = 0.0;  // without the node's own cell side
        if (rank == 0) {
            const double* row = f_rows_.data() + i * (n + 1);
            integral = h * (detail::dot(row + i + 1, mean + i + 1, n - 1 - i) + 0.5 * row[n] * next[n]);
        } else {
            for (std::size_t r = 0; r < rank; ++r) integral += low_rank_->a[r][i] * running[r];
        }
        const double known =
            c_nodes_[i] * in.delayed + injection_[i] * innovation + integral - half * f_diagonal_[i] * jump[i];
        if (i > 0) next[i] = (old_estimate[i - 1] + half * (old_source[i - 1] + known)) * implicit_factor_[i];
        source[i] = known + half * f_diagonal_[i] * next[i];
        mean[i] = next[i] - 0.5 * jump[i];
        for (std::size_t r = 0; r < rank; ++r) running[r] += h * low_rank_->b[r][i] * mean[i];
    }
}

// During step k (y_k pushed, U_k not yet): input_history_.at(j) = U_{k-1-j}, outlet_history_.at(l) = y_{k-l}.
double OutletObserver::past_input(std::size_t lag) const { return input_history_.at(lag - 1); }

double OutletObserver::input_jump(std::size_t lag) const {
    return track_jumps_ ? past_input(lag) - past_input(lag + 1) : 0.0;
}

double OutletObserver::law_outlet(std::size_t history_lag, std::size_t jump_lag) const {
    return outlet_history_.at(history_lag) - (law_on_means_ ? 0.5 * input_jump(jump_lag) : 0.0);
}

void OutletObserver::step_estimate(double outlet_sample) {
    const std::size_t n = grid_;
    const std::size_t d1 = input_steps_;
    const double measured =
        coordinates_ == OutletCoordinates::jump_corrected ? outlet_sample + 0.5 * input_jump(n + d1) : outlet_sample;
    outlet_history_.push(measured);
    for (std::size_t i = 0; i <= n; ++i) jump_[i] = input_jump(i + d1);
    SweepInput in;
    in.inlet = past_input(d1);
    in.jump = jump_.data();
    in.delayed = outlet_history_.at(state_steps_) - 0.5 * input_jump(state_steps_ + n + d1);
    in.outlet_sample = measured;
    sweep(in, estimate_.data(), source_.data(), estimate_next_.data(), mean_.data(), source_next_.data());
    std::swap(estimate_, estimate_next_);
    std::swap(source_, source_next_);
}

double OutletObserver::firmware_law_without_input_lag0() const {
    double sum = detail::dot(law_.spatial.data(), estimate_.data(), grid_ + 1);
    for (std::size_t l = 0; l < law_.outlet.size(); ++l)
        sum += law_.outlet[l] * law_outlet(l, l + grid_ + input_steps_);
    for (std::size_t l = 1; l < law_.input.size(); ++l) sum += law_.input[l] * past_input(l);
    return sum;
}

double OutletObserver::hold_law_without_input_now() {
    const std::size_t n = grid_;
    const std::size_t d1 = input_steps_;
    const std::size_t d2 = state_steps_;
    const std::vector<double>& s = law_.spatial;
    const std::vector<double>& o = law_.outlet;
    const std::vector<double>& c = law_.input;
    // The outlet jumps at t_{k-l}: J_out = U_{k-l-N-d1} - U_{k-l-N-d1-1}.
    auto outlet_jump = [&](std::size_t l) { return input_jump(l + n + d1); };

    // At t_k^-: x = 0+ holds the older side, inner nodes their means, x = 1- the newer side;
    // u(1, t_k^-) the older side, u(1, t_{k-d2}^+) the newer (or its mean); U(t_k^-) = U_{k-1}.
    double now = s[0] * past_input(d1 + 1) + s[n] * estimate_[n];
    now += detail::dot(s.data() + 1, mean_.data() + 1, n - 1);
    now += o[0] * (outlet_history_.at(0) - outlet_jump(0)) + o[d2] * law_outlet(d2, d2 + n + d1);
    for (std::size_t l = 1; l < d2; ++l) now += o[l] * (outlet_history_.at(l) - 0.5 * outlet_jump(l));
    now += c[0] * past_input(1) + c[d1] * past_input(d1);
    for (std::size_t l = 1; l < d1; ++l) now += 0.5 * c[l] * (past_input(l) + past_input(l + 1));

    // The estimate at t_{k+1} with zero innovation (y_{k+1} = its own outlet value); node 0
    // (U_{k+1-d1}, possibly U_k) feeds no other node and is not read below.
    for (std::size_t i = 1; i <= n; ++i) jump_next_[i] = input_jump(i + d1 - 1);
    jump_next_[0] = 0.0;
    SweepInput in;
    in.inlet = 0.0;
    in.jump = jump_next_.data();
    in.delayed = outlet_history_.at(d2 - 1) - 0.5 * input_jump(d2 + n + d1 - 1);
    in.zero_innovation = true;
    sweep(in, estimate_.data(), source_.data(), predicted_.data(), predicted_mean_.data(), predicted_source_.data());
    const double predicted_outlet = predicted_[n];
    // At t_{k+1}^-, lag l counted from t_{k+1}: y_{k+1-l} = outlet_history_.at(l - 1), U_{k+1-l} = past_input(l - 1).
    auto outlet_jump_next = [&](std::size_t l) { return input_jump(l + n + d1 - 1); };
    double next = s[0] * past_input(d1) + s[n] * predicted_outlet;
    next += detail::dot(s.data() + 1, predicted_mean_.data() + 1, n - 1);
    next += o[0] * (predicted_outlet - outlet_jump_next(0)) + o[d2] * law_outlet(d2 - 1, d2 + n + d1 - 1);
    for (std::size_t l = 1; l < d2; ++l) next += o[l] * (outlet_history_.at(l - 1) - 0.5 * outlet_jump_next(l));
    if (d1 > 1) next += c[d1] * past_input(d1 - 1) + 0.5 * c[1] * past_input(1);
    for (std::size_t l = 2; l < d1; ++l) next += 0.5 * c[l] * (past_input(l - 1) + past_input(l));
    return 0.5 * (now + next);
}

double OutletObserver::implicit_weight() const {
    if (law_sampling_ == OutletLawSampling::firmware) return law_.input[0];
    const std::size_t d1 = input_steps_;
    return 0.5 * (law_.input[0] + (d1 > 1 ? 0.5 : 1.0) * law_.input[1]);
}

double OutletObserver::law_without_input_now() {
    return law_sampling_ == OutletLawSampling::firmware ? firmware_law_without_input_lag0()
                                                        : hold_law_without_input_now();
}

double OutletObserver::advance(double outlet_sample, double input) {
    step_estimate(outlet_sample);
    const double value = law_without_input_now() + implicit_weight() * input;
    input_history_.push(input);
    return value;
}

double OutletObserver::control(double outlet_sample) {
    step_estimate(outlet_sample);
    const double value = law_without_input_now() / (1.0 - implicit_weight());
    input_history_.push(value);
    return value;
}

}  // namespace pide::solver
