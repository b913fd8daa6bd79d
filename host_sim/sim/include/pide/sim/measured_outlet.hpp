// pide/sim/measured_outlet.hpp - the outlet measurement y as a function of time.
//
// The held input makes y jump at known instants: a step J_k of U at t_k - 1 - D1
// reaches the outlet at t_k, where the sample reads the newer side (as the
// plant's nodes do, plant.hpp). Between samples y is smooth, from y_k (newer side
// at t_k) to y_{k+1} - J_{k+1} (older side at t_{k+1}):
//
//     y(t)      = history(t)                                      t < 0 (the known outlet history)
//     y(t)      = (1 - w) y_k + w (y_{k+1} - J_{k+1}),  t = (k + w) T, 0 < w < 1
//     y(t_k)    = y_k                   (the reading)
//     mean(t_k) = y_k - J_k / 2         (both sides' mean, what a trapezoid over the jump takes)
//
// Linear interpolation: second order while y is smooth between samples. Times up to
// a period after the newest sample read it (the loop steps to the plant step nearest
// to k T, which may lie past it); later is a logic error.
// Storage: every sample and its jump (16 B each), the history function.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace pide::sim {

class MeasuredOutlet {
public:
    MeasuredOutlet(double period_s, std::function<double(double)> history);

    /// Appends y_k and the jump J_k of y at t_k (the first push is k = 0).
    void push(double value, double jump = 0.0);
    /// y(t): the reading at a sample instant.
    double value_at(double t_s) const;
    /// The same, but the mean of both sides at a sample instant.
    double mean_at(double t_s) const;
    std::size_t count() const { return values_.size(); }
    double period_s() const { return period_s_; }

private:
    double read(double t_s, bool mean) const;

    double period_s_;
    std::function<double(double)> history_;
    std::vector<double> values_, jumps_;
};

}  // namespace pide::sim
