// pide/sim/input_line.hpp - the applied input U(t) under a zero-order hold.
//
//     U(t) = U_k            for t in [k T, (k+1) T),  k = 0, 1, ...  (pushed by the loop)
//     U(t) = history(t)     for t < 0                                (initial input history)
//
// The plant reads it at t - D1 (any true D1, no interpolation needed: the hold is exact).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace pide::sim {

class InputLine {
public:
    InputLine(double period_s, std::function<double(double)> history);

    /// Appends U_k for the next period (the first push is k = 0).
    void push(double value);
    double value_at(double t_s) const;
    void scale(double factor);
    /// \int_{t_now - window}^{t_now} U^2 dt over the held values, t_now = count T.
    double energy_over_window(double window_s) const;
    std::size_t count() const { return values_.size(); }

private:
    double period_s_;
    std::function<double(double)> history_;
    double history_scale_ = 1.0;
    std::vector<double> values_;
};

}  // namespace pide::sim
