#include "pide/gains/spline.hpp"

#include <algorithm>
#include <stdexcept>

namespace pide::gains {

namespace {

/// Index i of the interval [knots[i], knots[i+1]] used for x (end pieces extended).
std::size_t interval_of(const std::vector<double>& knots, double x) noexcept {
    const auto upper = std::upper_bound(knots.begin() + 1, knots.end() - 1, x);
    return static_cast<std::size_t>(upper - knots.begin()) - 1;
}

struct Hermite {
    double h00, h10, h01, h11;  // basis at t, the slope terms still to be scaled by h
};

Hermite hermite_basis(double t) noexcept {
    const double t2 = t * t;
    const double t3 = t2 * t;
    return {2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + t, -2 * t3 + 3 * t2, t3 - t2};
}

}  // namespace

std::vector<double> spline_slopes(const std::vector<double>& knots, const std::vector<double>& values) {
    const std::size_t n = knots.size();
    if (n < 4 || values.size() != n)
        throw std::invalid_argument("a cubic spline needs at least 4 knots and one value per knot");
    std::vector<double> h(n - 1), d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        h[i] = knots[i + 1] - knots[i];
        if (!(h[i] > 0.0)) throw std::invalid_argument("spline knots must be strictly increasing");
        d[i] = (values[i + 1] - values[i]) / h[i];
    }
    // Tridiagonal rows: lower[i] s_{i-1} + diag[i] s_i + upper[i] s_{i+1} = rhs[i].
    std::vector<double> lower(n, 0.0), diag(n), upper(n, 0.0), rhs(n);
    diag[0] = h[1];
    upper[0] = h[0] + h[1];
    rhs[0] = ((h[0] + 2 * (h[0] + h[1])) * h[1] * d[0] + h[0] * h[0] * d[1]) / (h[0] + h[1]);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        lower[i] = h[i];
        diag[i] = 2 * (h[i - 1] + h[i]);
        upper[i] = h[i - 1];
        rhs[i] = 3 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
    }
    const double ha = h[n - 3], hb = h[n - 2];
    lower[n - 1] = ha + hb;
    diag[n - 1] = ha;
    rhs[n - 1] = (hb * hb * d[n - 3] + (2 * (ha + hb) + hb) * ha * d[n - 2]) / (ha + hb);
    for (std::size_t i = 1; i < n; ++i) {
        const double factor = lower[i] / diag[i - 1];
        diag[i] -= factor * upper[i - 1];
        rhs[i] -= factor * rhs[i - 1];
    }
    std::vector<double> slopes(n);
    slopes[n - 1] = rhs[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) slopes[i] = (rhs[i] - upper[i] * slopes[i + 1]) / diag[i];
    return slopes;
}

CubicSpline::CubicSpline(std::vector<double> knots, std::vector<double> values)
    : knots_(std::move(knots)), values_(std::move(values)), slopes_(spline_slopes(knots_, values_)) {}

double CubicSpline::operator()(double x) const noexcept {
    const std::size_t i = interval_of(knots_, x);
    const double h = knots_[i + 1] - knots_[i];
    const Hermite b = hermite_basis((x - knots_[i]) / h);
    return values_[i] * b.h00 + h * slopes_[i] * b.h10 + values_[i + 1] * b.h01 + h * slopes_[i + 1] * b.h11;
}

BicubicSpline::BicubicSpline(std::vector<double> x_knots, std::vector<double> y_knots,
                             const std::vector<double>& values)
    : x_knots_(std::move(x_knots)), y_knots_(std::move(y_knots)) {
    const std::size_t nx = x_knots_.size(), ny = y_knots_.size();
    if (values.size() != nx * ny) throw std::invalid_argument("bicubic spline: one value per grid node is needed");
    nodes_.resize(nx * ny);
    std::vector<double> line_x(nx), line_y(ny);
    for (std::size_t i = 0; i < nx; ++i) {
        for (std::size_t j = 0; j < ny; ++j) line_y[j] = values[i * ny + j];
        const std::vector<double> vy = spline_slopes(y_knots_, line_y);
        for (std::size_t j = 0; j < ny; ++j) nodes_[i * ny + j].v = line_y[j], nodes_[i * ny + j].vy = vy[j];
    }
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) line_x[i] = values[i * ny + j];
        const std::vector<double> vx = spline_slopes(x_knots_, line_x);
        for (std::size_t i = 0; i < nx; ++i) nodes_[i * ny + j].vx = vx[i];
    }
    for (std::size_t i = 0; i < nx; ++i) {
        for (std::size_t j = 0; j < ny; ++j) line_y[j] = nodes_[i * ny + j].vx;
        const std::vector<double> vxy = spline_slopes(y_knots_, line_y);
        for (std::size_t j = 0; j < ny; ++j) nodes_[i * ny + j].vxy = vxy[j];
    }
}

double BicubicSpline::operator()(double x, double y) const noexcept {
    const std::size_t ny = y_knots_.size();
    const std::size_t i = interval_of(x_knots_, x), j = interval_of(y_knots_, y);
    const double hx = x_knots_[i + 1] - x_knots_[i], hy = y_knots_[j + 1] - y_knots_[j];
    const Hermite bx = hermite_basis((x - x_knots_[i]) / hx);
    const Hermite by = hermite_basis((y - y_knots_[j]) / hy);
    const double wx[2][2] = {{bx.h00, hx * bx.h10}, {bx.h01, hx * bx.h11}};  // [corner][value, slope]
    const double wy[2][2] = {{by.h00, hy * by.h10}, {by.h01, hy * by.h11}};
    double sum = 0.0;
    for (std::size_t a = 0; a < 2; ++a) {
        for (std::size_t b = 0; b < 2; ++b) {
            const NodeData& node = nodes_[(i + a) * ny + (j + b)];
            sum += wx[a][0] * (wy[b][0] * node.v + wy[b][1] * node.vy) +
                   wx[a][1] * (wy[b][0] * node.vx + wy[b][1] * node.vxy);
        }
    }
    return sum;
}

}  // namespace pide::gains
