// pide/sim/outlet_line.hpp - the state-delay line: u(1, tau) for tau in [t - D2 - h, t].
//
// Ring of the outlet values at the plant steps t_n = n h, read with linear
// interpolation at any time in the window (second order); times before 0 come
// from the initial outlet history function. A sample taken exactly at a jump
// of the held input's staircase is stored as the mean of the two sides, with
// the jump beside it (newer - older), so that a step can read either side.
//
//     slots:  value(t_{n-K+1}) ... value(t_n)     K = ceil(D2/h) + 2
//             oldest_index_ = n - K + 1 (mod K)    newest written by push()
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace pide::sim {

class OutletLine {
public:
    OutletLine(double step_s, double window_s, std::function<double(double)> history);

    /// Appends u(1, t_n) for the next plant step n (the first push is n = 0): the mean of the two
    /// sides and the jump newer - older when a jump sits exactly at t_n, else the value and 0.
    void push(double value, double jump = 0.0);
    /// u(1, t): linear interpolation of the stored samples, history for t < 0.
    double value_at(double t_s) const;
    /// The jump stored with the sample at t (newer - older); 0 between samples and before t = 0.
    double jump_at(double t_s) const;
    /// Multiplies every stored sample and the history by factor (renormalisation).
    void scale(double factor);
    /// Sum of squares of the samples at t_n, t_n - h, ... down to t_n - window, times h
    /// (the history function before t = 0).
    double energy_over_window() const;

private:
    double sample(std::size_t n) const;

    double step_s_;
    double window_s_;
    std::function<double(double)> history_;
    double history_scale_ = 1.0;
    std::vector<double> ring_;
    std::vector<double> jumps_;  ///< beside ring_
    std::size_t count_ = 0;      ///< samples pushed so far (n of the newest is count_ - 1)
};

}  // namespace pide::sim
