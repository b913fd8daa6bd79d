#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <utility>

#include "eno_interpolation.hpp"
#include "kink_lines.hpp"
#include "kink_quadrature.hpp"
#include "marching.hpp"
#include "pide/quadrature.hpp"
#include "uniform_interpolation.hpp"

namespace pide::solver::detail {
namespace {

constexpr double kNodeSlack = 1e-9;  // [cells or levels]

// Wavefront over up to kWavefrontDepth levels without kink masses (one sweep of t): level
// L+q computes node t - q, which needs level L+q-1 at node t - q + 1, done earlier in the
// same sweep. Each f row (dense path) is read by the block's levels within a few nodes of
// each other (from cache), and the running sums of consecutive levels (separable path) are
// independent chains. Every node is computed exactly as in the level-by-level march.
constexpr std::size_t kWavefrontDepth = 8;

/// The rows of one level step: J and I = \int_0^y J f dth on the level below and on the new one.
struct LevelRows {
    const std::vector<double>& below;
    const std::vector<double>& integral_below;
    std::vector<double>& here;
    std::vector<double>& integral_here;
};

// Levels s_k = k h/D1: the characteristic through (s_{k+1}, y_j) starts at
// (s_k, y_{j+1}), so J is transported without interpolation; only the last,
// partial step to s = 1 (when N D1 is not whole) interpolates along the level,
// on the smooth piece of the foot between the kinks of kink_lines.hpp. The
// integrals in y carry the kink masses of kink_quadrature.hpp.
//
// The inflow J(s,1) = Gam(s - D2/D1)/D2 (branch s > D2/D1) reads Gam at
// t = s/level_step - N D2 [levels]. When t is past the last finished level
// (N D2 < 1, or the partial step with D1 (1 - s_K) > D2) the level in progress
// is a node of the interpolation: its Gam = Gam_rest + D2 (h/2) c(1) J(s,1),
// Gam_rest from the row without y = 1, so with the stencil weight w on it
//     J(s,1) = (sum_known w_m Gam_m + w Gam_rest) / (D2 - w D2 (h/2) c(1)).
//
// Stages: level 0 = K(0,.) (start), the whole levels (wavefront blocks where no
// level has kink masses, else one level at a time), the partial step.
template <std::size_t Rank, bool Dense>
class JMarcher {
public:
    JMarcher(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s, bool surfaces)
        : plant_(plant),
          k_(k),
          input_delay_s_(input_delay_s),
          state_delay_s_(state_delay_s),
          surfaces_(surfaces),
          n_(plant.grid),
          nodes_(plant.grid + 1),
          h_(plant.step),
          cells_(static_cast<double>(plant.grid)),
          level_step_(plant.step / input_delay_s),
          levels_exact_(cells_ * input_delay_s),
          whole_levels_(static_cast<std::size_t>(levels_exact_ + kNodeSlack)),
          remainder_(1.0 - static_cast<double>(whole_levels_) * level_step_),
          half_(0.5 * plant.step),
          gamma_top_weight_(state_delay_s * 0.5 * plant.step * plant.c_nodes[plant.grid]),
          gamma_shift_(state_delay_s * cells_),
          constants_(j_kink_constants(state_delay_s)),
          j_below_(k.k_table.begin(), k.k_table.begin() + static_cast<std::ptrdiff_t>(nodes_)),
          j_here_(nodes_, 0.0),
          integral_below_(nodes_, 0.0),
          integral_here_(nodes_, 0.0),
          block_rows_(kWavefrontDepth + 1, std::vector<double>(nodes_, 0.0)),
          block_integrals_(kWavefrontDepth + 1, std::vector<double>(nodes_, 0.0)) {
        if (remainder_ < kNodeSlack * level_step_) remainder_ = 0.0;
        // Every row is written (without surfaces only the last, into the only row).
        result_.j_table.resize(surfaces ? nodes_ * nodes_ : nodes_);
        result_.level_s.reserve(whole_levels_ + 2);
    }

    JMarch run() {
        start();
        for (std::size_t level = 0; level < whole_levels_;) {
            std::size_t depth = 0;
            while (depth < kWavefrontDepth && level + depth < whole_levels_ && without_masses(level + depth)) ++depth;
            if (depth >= 2) {
                wavefront(level, depth);
                level += depth;
            } else {
                single_level(level);
                ++level;
            }
        }
        if (remainder_ > 0.0) partial_step();
        return std::move(result_);
    }

private:
    using Integral = RowIntegral<Rank, Dense>;

    /// Kinks of the row at level position p = s/level_step [cells]: N c - p.
    KinkList row_kinks(double position) const {
        KinkList list;
        for (double constant : constants_) {
            const double at = cells_ * constant - position;
            if (at > 0.0 && at < cells_) list.add(at);
        }
        return list;
    }

    /// Gam = D2 \int_0^1 J c dy (trapezoid and kink masses).
    double gamma(const std::vector<double>& row, const KinkMasses& masses) const {
        const double* c = plant_.c_nodes.data();
        auto c_at = [c](std::size_t m) { return c[m]; };
        return state_delay_s_ * (trapezoid_with_c(plant_, row.data()) + masses.sum_below(n_, c_at));
    }
    /// Gam without the node y = 1.
    double gamma_rest(const std::vector<double>& row, const KinkMasses& masses) const {
        return gamma(row, masses) - gamma_top_weight_ * row[n_];
    }

    /// J(s,1) at level position `position`, Gam finished on the uniform levels 0..known,
    /// rest() = Gam_rest of the level in progress (needed when `position` is past `known`).
    template <class Rest>
    double j_top(double s, double position, std::size_t known, Rest rest) const {
        const double f_argument = state_delay_s_ - input_delay_s_ * s;  // D2 (1 - r s)
        if (f_argument >= 0.0) {
            if (f_argument * cells_ > cells_ + kNodeSlack) return 0.0;
            return interpolate(k_.f_boundary.data(), 0, n_, f_argument * cells_) / state_delay_s_;
        }
        const double t = position - gamma_shift_;
        if (t <= static_cast<double>(known) + kNodeSlack)
            return interpolate(result_.gamma_levels.data(), 0, known, t) / state_delay_s_;
        // Nodes known-2..known and the level in progress at `position`.
        const std::size_t count = std::min<std::size_t>(3, known + 1);
        double node_at[4];
        for (std::size_t m = 0; m < count; ++m) node_at[m] = static_cast<double>(known + 1 - count + m);
        node_at[count] = position;
        double sum = 0.0;
        for (std::size_t m = 0; m < count; ++m)
            sum += pide::quadrature::lagrange_value(node_at, count + 1, m, t) *
                   result_.gamma_levels[known + 1 - count + m];
        const double own = pide::quadrature::lagrange_value(node_at, count + 1, count, t);
        return (sum + own * rest()) / (state_delay_s_ - own * gamma_top_weight_);
    }

    /// Records a finished level, and the table rows n/N up to s (linear in s from the level before).
    void finish_level(double s, const std::vector<double>& row, const std::vector<double>& row_before,
                      double gamma_value) {
        const double s_before = result_.level_s.empty() ? s : result_.level_s.back();
        result_.level_s.push_back(s);
        result_.j0_levels.push_back(row[0]);
        result_.gamma_levels.push_back(gamma_value);
        while (rows_written_ <= n_ && static_cast<double>(rows_written_) * h_ <= s + kNodeSlack * level_step_) {
            const double weight =
                s > s_before ? (static_cast<double>(rows_written_) * h_ - s_before) / (s - s_before) : 1.0;
            if (!surfaces_ && rows_written_ < n_) {
                ++rows_written_;
                continue;
            }
            double* out = result_.j_table.data() + (surfaces_ ? rows_written_ * nodes_ : 0);
            for (std::size_t j = 0; j < nodes_; ++j) out[j] = row_before[j] + weight * (row[j] - row_before[j]);
            ++rows_written_;
        }
    }

    /// The level after `level` is the last one (s = 1) when N D1 is whole.
    bool reaches_end(std::size_t level) const { return remainder_ == 0.0 && level + 1 == whole_levels_; }
    double level_position(std::size_t level) const {
        return reaches_end(level) ? levels_exact_ : static_cast<double>(level + 1);
    }
    double level_s_next(std::size_t level) const {
        return reaches_end(level) ? 1.0 : static_cast<double>(level + 1) * level_step_;
    }

    /// A level whose kinks all sit on nodes (or outside) has no kink masses, so
    /// it needs nothing of the level below but the nodes of its characteristics.
    bool without_masses(std::size_t level) const {
        for (double t : row_kinks(level_position(level))) {
            const double fraction = t - std::floor(t);
            if (fraction >= kKinkSlack && fraction <= 1.0 - kKinkSlack) return false;
        }
        return true;
    }

    /// Level 0: J(0,.) = K(0,.), with the K march's kink masses of row 0 (K's kink y = D2, D2 < 1).
    void start() {
        const KinkMasses& masses = k_.row0_masses;
        Integral integral(plant_, j_below_.data(), 0);
        for (std::size_t j = 0; j < nodes_; ++j) {
            auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
            integral_below_[j] =
                integral.explicit_part(j) + masses.sum_below(j, f_column) + integral.diagonal(j) * j_below_[j];
            integral.commit(j, j_below_[j]);
        }
        finish_level(0.0, j_below_, j_below_, gamma(j_below_, masses));
        kinks_below_ = row_kinks(0.0);
    }

    /// Node j < N of the new level: trapezoid along the characteristic from (s_k, y_{j+1}),
    /// implicit in J(s_{k+1}, y_j) (scale 1/(1 - half diagonal)).
    void interior_node(Integral& integral, const KinkMasses& masses, const LevelRows& rows, std::size_t j) const {
        auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
        const double explicit_part = integral.explicit_part(j) + masses.sum_below(j, f_column);
        const double diagonal = integral.diagonal(j);
        const double scale = j == 0 ? 1.0 : plant_.implicit_inverse[j];
        const double value = (rows.below[j + 1] + half_ * (rows.integral_below[j + 1] + explicit_part)) * scale;
        rows.here[j] = value;
        integral.commit(j, value);
        rows.integral_here[j] = explicit_part + diagonal * value;
    }

    /// Node y = 1 of the level after `level`: the characteristic enters exactly there.
    void top_node(Integral& integral, const KinkMasses& masses, const LevelRows& rows, std::size_t level) const {
        rows.here[n_] = 0.0;
        auto rest = [&] { return gamma_rest(rows.here, masses); };
        const double value = j_top(level_s_next(level), level_position(level), level, rest);
        auto f_column = [&](std::size_t m) { return integral.f_at(m, n_); };
        rows.here[n_] = value;
        rows.integral_here[n_] =
            integral.explicit_part(n_) + masses.sum_below(n_, f_column) + integral.diagonal(n_) * value;
    }

    /// Levels first+1 .. first+depth, none with kink masses, in one sweep (kWavefrontDepth).
    void wavefront(std::size_t first, std::size_t depth) {
        std::swap(block_rows_[0], j_below_);
        std::swap(block_integrals_[0], integral_below_);
        std::array<std::optional<Integral>, kWavefrontDepth> integrals;
        for (std::size_t q = 0; q < depth; ++q) integrals[q].emplace(plant_, block_rows_[q + 1].data(), 0);
        for (std::size_t t = 0; t < n_ + depth; ++t) {
            for (std::size_t q = 0; q < depth && q <= t; ++q) {
                const std::size_t j = t - q;
                if (j > n_) continue;
                const LevelRows rows{block_rows_[q], block_integrals_[q], block_rows_[q + 1], block_integrals_[q + 1]};
                if (j < n_) {
                    interior_node(*integrals[q], no_masses_, rows, j);
                    continue;
                }
                const std::size_t level = first + q;
                top_node(*integrals[q], no_masses_, rows, level);
                finish_level(level_s_next(level), rows.here, rows.below, gamma(rows.here, no_masses_));
            }
        }
        std::swap(block_rows_[depth], j_below_);
        std::swap(block_integrals_[depth], integral_below_);
        kinks_below_ = row_kinks(level_position(first + depth - 1));
    }

    /// The level after `level`, with the kink masses of its row.
    void single_level(std::size_t level) {
        const KinkedRow row_here{.kinks = row_kinks(level_position(level)), .lo = 0, .hi = n_};
        const SlopeSource source{
            .values = j_below_.data(), .row = {.kinks = kinks_below_, .lo = 0, .hi = n_}, .shift = 1.0};
        const KinkMasses masses = kink_masses(row_here, source, h_);
        Integral integral(plant_, j_here_.data(), 0);
        const LevelRows rows{j_below_, integral_below_, j_here_, integral_here_};
        for (std::size_t j = 0; j < n_; ++j) interior_node(integral, masses, rows, j);
        top_node(integral, masses, rows, level);
        std::swap(integral_below_, integral_here_);
        std::swap(j_below_, j_here_);
        kinks_below_ = row_here.kinks;
        finish_level(level_s_next(level), j_below_, j_here_, gamma(j_below_, masses));
    }

    /// The partial step of length 1 - s_K to s = 1: feet at y_j + D1 remainder, between
    /// nodes j and j+1 (ENO cubic on the foot's piece).
    void partial_step() {
        const double offset = input_delay_s_ * remainder_ * cells_;  // [cells] in (0, 1)
        const double partial_half = 0.5 * remainder_ * input_delay_s_;
        const std::size_t known = result_.gamma_levels.size() - 1;
        const KinkedRow row_here{.kinks = row_kinks(levels_exact_), .lo = 0, .hi = n_};
        const SlopeSource source{
            .values = j_below_.data(), .row = {.kinks = kinks_below_, .lo = 0, .hi = n_}, .shift = offset};
        const KinkMasses masses = kink_masses(row_here, source, h_);
        std::vector<double> node_cells(nodes_);
        for (std::size_t j = 0; j < nodes_; ++j) node_cells[j] = static_cast<double>(j);
        Integral integral(plant_, j_here_.data(), 0);
        for (std::size_t j = 0; j < n_; ++j) {
            auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
            const double explicit_part = integral.explicit_part(j) + masses.sum_below(j, f_column);
            const double diagonal = integral.diagonal(j);
            const Weights foot =
                kinked_weights(node_cells, j_below_.data(), static_cast<double>(j) + offset, kinks_below_);
            const double j_foot = foot.apply(j_below_.data());
            const double i_foot = foot.apply(integral_below_.data());
            const double value = (j_foot + partial_half * (i_foot + explicit_part)) / (1.0 - partial_half * diagonal);
            j_here_[j] = value;
            integral.commit(j, value);
        }
        j_here_[n_] = 0.0;
        auto rest = [&] { return gamma_rest(j_here_, masses); };
        j_here_[n_] = j_top(1.0, levels_exact_, known, rest);
        finish_level(1.0, j_here_, j_below_, gamma(j_here_, masses));
    }

    const SampledPlant& plant_;
    const KMarch& k_;
    const double input_delay_s_;
    const double state_delay_s_;
    const bool surfaces_;
    const std::size_t n_;
    const std::size_t nodes_;
    const double h_;
    const double cells_;
    const double level_step_;    ///< [s] between uniform levels, h/D1
    const double levels_exact_;  ///< N D1 [levels]: the position of s = 1
    const std::size_t whole_levels_;
    double remainder_;               ///< [s] of the partial step (0 when N D1 is whole)
    const double half_;              ///< (level_step D1)/2 = h/2
    const double gamma_top_weight_;  ///< D2 (h/2) c(1): the weight of J(s,1) in Gam
    const double gamma_shift_;       ///< D2/D1 [levels]
    const std::array<double, 3> constants_;
    const KinkMasses no_masses_{};
    JMarch result_;
    std::size_t rows_written_ = 0;  ///< table rows n/N < rows_written_ are filled
    std::vector<double> j_below_, j_here_;
    std::vector<double> integral_below_;                             ///< I(s_k, y_j)
    std::vector<double> integral_here_;                              ///< I(s_{k+1}, y_j)
    KinkList kinks_below_;                                           ///< kinks of the level below
    std::vector<std::vector<double>> block_rows_, block_integrals_;  ///< the wavefront's levels
};

}  // namespace

JMarch march_j(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s, bool surfaces) {
    return with_row_integral(plant, [&]<std::size_t Rank, bool Dense>() {
        return JMarcher<Rank, Dense>(plant, k, input_delay_s, state_delay_s, surfaces).run();
    });
}

}  // namespace pide::solver::detail
