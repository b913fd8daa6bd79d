#include "pide/plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pide::plot {

namespace {

Range ordered_nonempty(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("axis range is not finite");
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
        const double half = lo == 0.0 ? 1.0 : 0.5 * std::fabs(lo);
        return {lo - half, hi + half};
    }
    return {lo, hi};
}

}  // namespace

double nice_step(double lo, double hi, std::size_t max_ticks) {
    const Range r = ordered_nonempty(lo, hi);
    const std::size_t intervals = std::max<std::size_t>(1, max_ticks > 1 ? max_ticks - 1 : 1);
    const double raw = (r.hi - r.lo) / static_cast<double>(intervals);
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double mantissa : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        const double step = mantissa * decade;
        const double first = std::ceil(r.lo / step - 1e-9);
        const double last = std::floor(r.hi / step + 1e-9);
        if (last - first + 1.0 <= static_cast<double>(std::max<std::size_t>(max_ticks, 2))) return step;
    }
    return 20.0 * decade;
}

std::vector<double> linear_ticks(double lo, double hi, std::size_t max_ticks) {
    const Range r = ordered_nonempty(lo, hi);
    const double step = nice_step(r.lo, r.hi, max_ticks);
    const auto first = static_cast<long long>(std::ceil(r.lo / step - 1e-9));
    const auto last = static_cast<long long>(std::floor(r.hi / step + 1e-9));
    std::vector<double> ticks;
    for (long long k = first; k <= last; ++k) ticks.push_back(k == 0 ? 0.0 : static_cast<double>(k) * step);
    return ticks;
}

Range nice_linear_range(double lo, double hi, std::size_t max_ticks) {
    const Range r = ordered_nonempty(lo, hi);
    const double limit = static_cast<double>(std::max<std::size_t>(max_ticks, 2));
    const double raw = (r.hi - r.lo) / (limit - 1.0);
    for (double decade = std::pow(10.0, std::floor(std::log10(raw)));; decade *= 10.0) {
        for (const double mantissa : {1.0, 2.0, 2.5, 5.0}) {
            const double step = mantissa * decade;
            const double first = std::floor(r.lo / step + 1e-9);
            const double last = std::ceil(r.hi / step - 1e-9);
            if (last - first + 1.0 <= limit) return {first * step, last * step};
        }
    }
}

std::vector<double> log_ticks(double lo, double hi, std::size_t max_ticks) {
    if (!(lo > 0.0) || !(hi > 0.0)) throw std::invalid_argument("log axis needs a positive range");
    if (lo > hi) std::swap(lo, hi);
    const auto first = static_cast<long long>(std::ceil(std::log10(lo) - 1e-9));
    const auto last = static_cast<long long>(std::floor(std::log10(hi) + 1e-9));
    const long long decades = std::max<long long>(0, last - first);
    const long long limit = static_cast<long long>(std::max<std::size_t>(max_ticks, 2)) - 1;
    long long stride = 1;
    for (long long base = 1; decades / stride > limit; base *= 10) {
        for (const long long m : {1LL, 2LL, 3LL, 5LL}) {
            stride = m * base;
            if (decades / stride <= limit) break;
        }
    }
    std::vector<double> ticks;
    const long long start = first >= 0 ? (first + stride - 1) / stride * stride : -((-first) / stride * stride);
    for (long long k = start; k <= last; k += stride) ticks.push_back(std::pow(10.0, static_cast<double>(k)));
    return ticks;
}

Range nice_log_range(double lo, double hi) {
    if (!(lo > 0.0) || !(hi > 0.0)) throw std::invalid_argument("log axis needs a positive range");
    if (lo > hi) std::swap(lo, hi);
    double a = std::floor(std::log10(lo) + 1e-9);
    double b = std::ceil(std::log10(hi) - 1e-9);
    if (b <= a) b = a + 1.0;
    return {std::pow(10.0, a), std::pow(10.0, b)};
}

}  // namespace pide::plot
