// pide/gains/spline.hpp - smooth interpolation of tabulated plant data.
//
// One dimension: the not-a-knot cubic spline through (x_i, v_i), i = 0..n-1
// (strictly increasing knots, n >= 4). It is C2, reproduces cubics exactly and
// is fourth order on smooth data. Stored as values and knot slopes s_i; on
// [x_i, x_{i+1}] with h = x_{i+1} - x_i and t = (x - x_i)/h it is the cubic
// Hermite form
//
//     v_i H00(t) + h s_i H10(t) + v_{i+1} H01(t) + h s_{i+1} H11(t).
//
// The slopes solve the tridiagonal system (interior rows)
//
//     h_i s_{i-1} + 2 (h_{i-1} + h_i) s_i + h_{i-1} s_{i+1} = 3 (h_i d_{i-1} + h_{i-1} d_i),
//
// d_i = (v_{i+1} - v_i)/h_i, closed by the not-a-knot end rows (third
// derivative continuous across x_1 and x_{n-2}).
//
// Two dimensions: the tensor-product spline on a rectangular grid. Per node
// it stores v, v_x, v_y, v_xy (row-major, x index slowest: node (i, j) at
// i*ny + j), from 1-D splines along x, along y, and along y of v_x; a cell is
// evaluated as a bicubic Hermite patch. Outside the knot range the end
// polynomial pieces are extended.
#pragma once

#include <cstddef>
#include <vector>

namespace pide::gains {

/// Slopes of the not-a-knot cubic spline at the knots (knots.size() >= 4).
std::vector<double> spline_slopes(const std::vector<double>& knots, const std::vector<double>& values);

class CubicSpline {
public:
    CubicSpline(std::vector<double> knots, std::vector<double> values);
    double operator()(double x) const noexcept;

private:
    std::vector<double> knots_, values_, slopes_;
};

class BicubicSpline {
public:
    /// values[i * y_knots.size() + j] = v(x_knots[i], y_knots[j]).
    BicubicSpline(std::vector<double> x_knots, std::vector<double> y_knots, const std::vector<double>& values);
    double operator()(double x, double y) const noexcept;

private:
    struct NodeData {
        double v, vx, vy, vxy;
    };
    std::vector<double> x_knots_, y_knots_;
    std::vector<NodeData> nodes_;
};

}  // namespace pide::gains
