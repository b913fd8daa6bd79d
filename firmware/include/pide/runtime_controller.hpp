// pide/runtime_controller.hpp - HOST ONLY: the controller for tables known at
// run time (host_sim, tools). Same law builders and the same step code as
// pide::Controller (controller_core.hpp); coefficients and histories live in
// std::vector, allocated once in the constructor, never in step().
//
//     pide::RuntimeParameters p;
//     p.j1 = ...;  // J(1, y_i), (sensor_count-1)*reconstruction_factor + 1 values
//     p.g1 = ...;  // G(1, 1 - lag_m/D2), layout::delay_grid(state_delay_s, period_s).node_count values
//     p.j0 = ...;  // J(lag_m/D1, 0),     layout::delay_grid(input_delay_s, period_s).node_count values
//     p.period_s = 0.01; p.input_delay_s = 1; p.state_delay_s = 2; p.sensor_count = 101;
//     pide::RuntimeController<double> c(p);          // throws std::invalid_argument on bad parameters
//     double u = c.step(samples.data());             // samples: sensor_count values, last = u(1, t_k)
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "pide/controller_core.hpp"
#include "pide/gains_format.hpp"
#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "pide/status.hpp"

namespace pide {

/// Everything a generated gains header holds, as run-time values.
struct RuntimeParameters {
    std::vector<double> j1;  ///< J(1, y_i) at the spatial nodes (pide/layout.hpp)
    std::vector<double> g1;  ///< G(1, 1 - lag_m/D2) at the outlet history lags
    std::vector<double> j0;  ///< J(lag_m/D1, 0) at the input history lags
    double period_s = 0.0;          ///< controller sample period T [s]
    double input_delay_s = 0.0;     ///< D1 [s]
    double state_delay_s = 0.0;     ///< D2 [s]
    std::size_t sensor_count = 0;   ///< M point sensors y_j = j/(M-1), the last is the outlet
    std::size_t reconstruction_factor = 1;  ///< R, layout::reconstruction_factor(M, T, enabled)
    bool source_correction = false;  ///< needs R > 1 and the two tables below
    std::vector<double> spatial_correction;  ///< build_source_correction(...).spatial
    std::vector<double> outlet_correction;   ///< build_source_correction(...).outlet
    Quadrature quadrature = Quadrature::simpson_alt;
    double output_filter_tau_s = 0.0;  ///< 0: no output filter
    bool saturation_enabled = false;
    double saturation_lo = 0.0;
    double saturation_hi = 0.0;
    std::uint32_t max_bad_outlet_steps = FaultPolicy<double>{}.max_bad_outlet_steps;
    double safe_output = 0.0;
};

template <class Scalar>
class RuntimeController {
public:
    explicit RuntimeController(const RuntimeParameters& p) : shape_(validated_shape(p)) {
        spatial_.assign(ring_coefficient_words(shape_.spatial_size()), Scalar(0));
        outlet_coefficients_.assign(ring_coefficient_words(shape_.outlet_size()), Scalar(0));
        input_coefficients_.assign(ring_coefficient_words(shape_.input_size()), Scalar(0));
        build_spatial_coefficients(shape_, p.j1.data(), spatial_.data(), p.spatial_correction.data());
        build_outlet_coefficients(shape_, p.g1.data(), p.j1.data(), outlet_coefficients_.data(),
                                  p.outlet_correction.data());
        build_input_coefficients(shape_, p.j0.data(), input_coefficients_.data());
        tables_.spatial = spatial_.data();
        tables_.sensor_width = shape_.spatial.row_width;
        tables_.sensor_rows = shape_.spatial.history_rows;
        tables_.outlet = outlet_coefficients_.data();
        tables_.outlet_length = shape_.outlet_size();
        tables_.input = input_coefficients_.data();
        tables_.input_length = shape_.input_size();
        tables_.implicit_gain = static_cast<Scalar>(implicit_input_gain(shape_, p.j0.data()));
        tables_.output.filter_gain = static_cast<Scalar>(p.period_s / (p.output_filter_tau_s + p.period_s));
        tables_.output.hold_gain = static_cast<Scalar>(p.output_filter_tau_s / (p.output_filter_tau_s + p.period_s));
        tables_.output.saturation_enabled = p.saturation_enabled;
        tables_.output.saturation_lo = static_cast<Scalar>(p.saturation_lo);
        tables_.output.saturation_hi = static_cast<Scalar>(p.saturation_hi);
        require(all_representable(spatial_) && all_representable(outlet_coefficients_) &&
                    all_representable(input_coefficients_) && std::isfinite(tables_.implicit_gain),
                "a law coefficient or the implicit gain overflows the controller's scalar type");
        sensor_rows_.assign(ring_storage_words(shape_.spatial_size()), Scalar(0));
        outlet_.assign(ring_storage_words(shape_.outlet_size()), Scalar(0));
        input_.assign(ring_storage_words(shape_.input_size()), Scalar(0));
        FaultPolicy<Scalar> policy;
        policy.max_bad_outlet_steps = p.max_bad_outlet_steps;
        policy.safe_output = static_cast<Scalar>(p.safe_output);
        core_.set_fault_policy(policy);
        reset();
    }

    // The tables point into this object's vectors.
    RuntimeController(const RuntimeController&) = delete;
    RuntimeController& operator=(const RuntimeController&) = delete;

    Scalar step(const Scalar* samples) noexcept { return core_.step(tables_, buffers(), samples); }
    Scalar step(const std::vector<Scalar>& samples) noexcept { return step(samples.data()); }
    void reset() noexcept { core_.reset(tables_, buffers()); }
    template <class InputAtLag, class OutletAtLag>
    void preload(InputAtLag&& input_at_lag, OutletAtLag&& outlet_at_lag) noexcept {
        core_.preload(tables_, buffers(), input_at_lag, outlet_at_lag);
    }
    const StepStatus& last_status() const noexcept { return core_.last_status(); }
    void set_fault_policy(const FaultPolicy<Scalar>& policy) noexcept { core_.set_fault_policy(policy); }
    Scalar last_applied() const noexcept { return core_.last_applied(); }

    std::size_t sensor_count() const noexcept { return shape_.sensor_count(); }
    std::size_t input_history_length() const noexcept { return shape_.input_size(); }
    std::size_t outlet_history_length() const noexcept { return shape_.outlet_size(); }
    std::size_t tap_count() const noexcept { return shape_.tap_count(); }
    const LawShape& shape() const noexcept { return shape_; }
    /// The coefficient tables the step reads (zero-padded, history_ring.hpp), for inspection.
    const LawTables<Scalar>& tables() const noexcept { return tables_; }

private:
    static void require(bool ok, const std::string& what) {
        if (!ok) throw std::invalid_argument("pide::RuntimeController: " + what);
    }
    static LawShape validated_shape(const RuntimeParameters& p) {
        require(std::isfinite(p.period_s) && p.period_s > 0.0, "period_s = " + std::to_string(p.period_s) + " must be > 0");
        require(std::isfinite(p.input_delay_s) && p.input_delay_s > 0.0,
                "input_delay_s = " + std::to_string(p.input_delay_s) + " must be > 0");
        require(std::isfinite(p.state_delay_s) && p.state_delay_s > 0.0,
                "state_delay_s = " + std::to_string(p.state_delay_s) + " must be > 0");
        require(p.sensor_count >= 2, "sensor_count = " + std::to_string(p.sensor_count) + " must be >= 2");
        require(p.reconstruction_factor >= 1,
                "reconstruction_factor = " + std::to_string(p.reconstruction_factor) + " must be >= 1");
        require(p.output_filter_tau_s >= 0.0,
                "output_filter_tau_s = " + std::to_string(p.output_filter_tau_s) + " must be >= 0");
        require(!p.saturation_enabled || p.saturation_lo <= p.saturation_hi,
                "saturation_lo = " + std::to_string(p.saturation_lo) + " exceeds saturation_hi = " +
                    std::to_string(p.saturation_hi));
        const std::size_t nodes = layout::spatial_node_count(p.sensor_count, p.reconstruction_factor);
        require(p.j1.size() == nodes, "j1 has " + std::to_string(p.j1.size()) + " values, expected " +
                                          std::to_string(nodes) + " ((sensor_count-1)*reconstruction_factor+1)");
        const std::size_t outlet_nodes = layout::delay_grid(p.state_delay_s, p.period_s).node_count;
        require(p.g1.size() == outlet_nodes,
                "g1 has " + std::to_string(p.g1.size()) + " values, expected " + std::to_string(outlet_nodes));
        const std::size_t input_nodes = layout::delay_grid(p.input_delay_s, p.period_s).node_count;
        require(p.j0.size() == input_nodes,
                "j0 has " + std::to_string(p.j0.size()) + " values, expected " + std::to_string(input_nodes));
        auto all_finite = [](const std::vector<double>& v) {
            for (double x : v)
                if (!std::isfinite(x)) return false;
            return true;
        };
        require(all_finite(p.j1) && all_finite(p.g1) && all_finite(p.j0), "a gain table holds a non-finite value");
        require(!p.source_correction || p.reconstruction_factor > 1,
                "source_correction needs reconstruction_factor > 1");
        const LawShape shape = make_law_shape(p.quadrature, p.sensor_count, p.reconstruction_factor, p.period_s,
                                              p.input_delay_s, p.state_delay_s, p.source_correction);
        require(shape.input_size() >= 1, "input_delay_s = " + std::to_string(p.input_delay_s) +
                                             " is below 1e-9 period_s: the input history has no lag");
        require(p.spatial_correction.size() == shape.spatial_correction_size(),
                "spatial_correction has " + std::to_string(p.spatial_correction.size()) + " values, expected " +
                    std::to_string(shape.spatial_correction_size()));
        require(p.outlet_correction.size() == shape.outlet_correction_length,
                "outlet_correction has " + std::to_string(p.outlet_correction.size()) + " values, expected " +
                    std::to_string(shape.outlet_correction_length));
        require(all_finite(p.spatial_correction) && all_finite(p.outlet_correction),
                "a correction table holds a non-finite value");
        require(std::isfinite(implicit_input_gain(shape, p.j0.data())),
                "1 - w0 J(0,0) is zero: the implicit input term cannot be solved");
        return shape;
    }
    static bool all_representable(const std::vector<Scalar>& v) {
        for (Scalar x : v)
            if (!std::isfinite(x)) return false;
        return true;
    }
    LawBuffers<Scalar> buffers() noexcept {
        return LawBuffers<Scalar>{sensor_rows_.data(), outlet_.data(), input_.data()};
    }

    LawShape shape_;
    std::vector<Scalar> spatial_, outlet_coefficients_, input_coefficients_;
    std::vector<Scalar> sensor_rows_, outlet_, input_;
    LawTables<Scalar> tables_{};
    ControllerCore<Scalar> core_{};
};

}  // namespace pide
