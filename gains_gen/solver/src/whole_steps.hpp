// The step counts of the outlet observer's grid: 1/T, D1/T and D2/T must be whole.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "pide/layout.hpp"

namespace pide::solver::detail {

/// n = value_s / period_s when it is a whole number >= 1 (pide::layout::whole_periods);
/// else throws std::invalid_argument "<who>: <what> / T = <ratio> must be a whole number >= 1".
inline std::size_t require_whole_steps(double value_s, double period_s, const char* who, const char* what) {
    const std::size_t steps = layout::whole_periods(value_s, period_s);
    if (steps == 0)
        throw std::invalid_argument(std::string(who) + ": " + what + " / T = " + std::to_string(value_s / period_s) +
                                    " must be a whole number >= 1");
    return steps;
}

}  // namespace pide::solver::detail
