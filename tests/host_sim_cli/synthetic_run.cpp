#include "synthetic_run.hpp"

#include <cmath>
#include <numbers>

namespace pide::host_sim::test {

pide::sim::RunResult synthetic_run(double period_s, double t_end_s, double finite_time_s, std::size_t nt,
                                   std::size_t nx) {
    pide::sim::RunResult r;
    r.finite_time_s = finite_time_s;
    r.plant_grid = 123;
    const auto steps = static_cast<std::size_t>(std::lround(t_end_s / period_s));
    for (std::size_t k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) * period_s;
        double norm = std::exp(-t);
        if (std::fabs(t - 1.0) < 0.5 * period_s) norm = 5.0;
        if (t > finite_time_s) norm *= 1e-3;
        r.trace.push_back({t, norm, std::sin(t), std::cos(t)});
        r.peak_norm = std::max(r.peak_norm, norm);
    }
    for (std::size_t i = 0; i < nt; ++i)
        r.field.t_s.push_back(t_end_s * static_cast<double>(i) / static_cast<double>(nt - 1));
    for (std::size_t j = 0; j < nx; ++j) r.field.x.push_back(static_cast<double>(j) / static_cast<double>(nx - 1));
    for (const double t : r.field.t_s) {
        for (const double x : r.field.x) r.field.u.push_back((1.0 + t) * std::sin(2.0 * std::numbers::pi * (x - t)));
    }
    return r;
}

}  // namespace pide::host_sim::test
