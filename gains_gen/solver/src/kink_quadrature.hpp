// The trapezoid rule across a kink inside a cell (positions from kink_lines.hpp).
//
// For v continuous on [th_m, th_{m+1}] with a slope jump [v'] at
// th_k = th_m + theta h (0 < theta < 1), and g smooth,
//
//     \int_cell v g dth - (h/2) (v_m g_m + v_{m+1} g_{m+1}) = -(h^2/2) theta (1 - theta) [v'] g(th_k) + O(h^3)
//
// (exact for v piecewise linear and g constant). Uncorrected, the cell's error
// is O(h^2) with a constant that changes with theta from grid to grid, and the
// observed order of the tables wanders around 2 (1.4 .. 2.5 between successive
// grids). A KinkMass is the correction: weight = -(h^2/2) theta (1 - theta) [v'],
// added as weight g(th_k) (g linear between th_m and th_{m+1}) to every integral
// whose range contains the cell.
//
// [v'] is the difference of the slopes at the kink of the quadratics through
// the three nodes on each side. The marches measure it on the row before, where
// the kink sits at a known shift: that costs O(h) in [v'], O(h^3) in the
// integral. No mass (the plain trapezoid) when the kink is within kKinkSlack of
// a node, or when the six nodes leave the row or another kink lies among them.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "kink_lines.hpp"

namespace pide::solver::detail {

/// Up to three positions along a row [cells], ascending.
struct KinkList {
    std::array<double, 3> at{};
    std::size_t count = 0;

    /// Inserts in order; a row crosses at most three kink lines, so a fourth is never added.
    void add(double position) {
        if (count == at.size()) return;
        std::size_t slot = count++;
        for (; slot > 0 && at[slot - 1] > position; --slot) at[slot] = at[slot - 1];
        at[slot] = position;
    }
    const double* begin() const { return at.data(); }
    const double* end() const { return at.data() + count; }
};

struct KinkMass {
    std::size_t cell = 0;   ///< m: the kink is inside [th_m, th_{m+1}]
    double fraction = 0.0;  ///< theta
    double weight = 0.0;    ///< -(h^2/2) theta (1 - theta) [v']
};

struct KinkMasses {
    std::array<KinkMass, 3> mass{};
    std::size_t count = 0;

    /// sum of weight g(th_k) over the masses in cells < j (the integrals over [th_lo, th_j]).
    template <class Sample>
    double sum_below(std::size_t j, Sample g) const {
        double sum = 0.0;
        for (std::size_t k = 0; k < count; ++k) {
            const KinkMass& m = mass[k];
            if (m.cell < j) sum += m.weight * ((1.0 - m.fraction) * g(m.cell) + m.fraction * g(m.cell + 1));
        }
        return sum;
    }
};

/// A row that carries kinks: nodes lo..hi, kinks at the positions `kinks` [cells].
struct KinkedRow {
    KinkList kinks;
    std::size_t lo = 0;
    std::size_t hi = 0;
};

/// The row [v'] is measured on: values[j - row.lo] = v_j, and the shift [cells] from a
/// kink of the row the masses are for to the same kink on this one.
struct SlopeSource {
    const double* values = nullptr;
    KinkedRow row;
    double shift = 0.0;
};

/// [v'] at t [cells] of the source row; false when the six nodes around t are not
/// all in [lo, hi] or a kink of the source row other than t lies among them.
inline bool slope_jump(const SlopeSource& source, double t, double step, double& jump) {
    const std::size_t lo = source.row.lo;
    const double left = std::floor(t);
    if (left < static_cast<double>(lo) + 2.0 || left + 3.0 > static_cast<double>(source.row.hi)) return false;
    for (double other : source.row.kinks)
        if (std::abs(other - t) > kKinkSlack && other > left - 2.0 - kKinkSlack && other < left + 3.0 + kKinkSlack)
            return false;
    const auto m = static_cast<std::size_t>(left) - lo;
    const double u = t - left;  // in (0, 1)
    const double* v = source.values + m;
    // Newton forms on nodes m-2, m-1, m and m+1, m+2, m+3, differentiated at t.
    const double slope_left = (v[0] - v[-1]) + (v[0] - 2.0 * v[-1] + v[-2]) * (u + 0.5);
    const double slope_right = (v[2] - v[1]) + (v[3] - 2.0 * v[2] + v[1]) * (u - 1.5);
    jump = (slope_right - slope_left) / step;
    return true;
}

/// The masses of the kinks of `target` (h = step), with [v'] measured on `source` at
/// each kink + source.shift.
inline KinkMasses kink_masses(const KinkedRow& target, const SlopeSource& source, double step) {
    KinkMasses masses;
    for (double t : target.kinks) {
        const double left = std::floor(t);
        const double fraction = t - left;
        if (fraction < kKinkSlack || fraction > 1.0 - kKinkSlack) continue;
        if (left < static_cast<double>(target.lo) || left + 1.0 > static_cast<double>(target.hi)) continue;
        double jump = 0.0;
        if (!slope_jump(source, t + source.shift, step, jump)) continue;
        masses.mass[masses.count++] =
            KinkMass{static_cast<std::size_t>(left), fraction, -0.5 * step * step * fraction * (1.0 - fraction) * jump};
    }
    return masses;
}

}  // namespace pide::solver::detail
