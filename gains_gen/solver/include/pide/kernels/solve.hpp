// pide/kernels/solve.hpp - solving the kernel equations of NOTES.md section 2.
//
// Marching order (no iteration, every value depends on values already known):
//   1. K rows from x = 1 down to x = 0; along each characteristic (x+s, y+s)
//        K(i,j) = K(i+1,j+1) - h/2 [S(i,j) + S(i+1,j+1)],  S = f - \int_x^y K(x,th) f(th,y) dth
//      with the trapezoid rule in th, implicit in K(i,j) (a scalar division),
//      j swept upward; the inflow K(i,N) = Fb(x_i + D2)/D2 interpolates Fb on
//      rows >= i (row i itself enters implicitly when D2 < 2h).
//      Fb(x_i) = D2 \int K(x_i,y) c(y) dy - D2 c(x_i) once the row is done.
//   2. J levels s_n = n h from J(0,.) = K(0,.) upward; the characteristic
//      through (s_{n+1}, y_j) has its foot at (s_n, y_j + D1 h):
//        J(n+1,j) = J(n,foot) + h D1/2 [I(n,foot) + I(n+1,j)],  I = \int_0^y J(s,th) f(th,y) dth
//      J and I at the foot by centred cubic interpolation along level n (exact
//      when D1 is a whole number; stable for every foot offset and third order
//      per step, so the march stays second order). Feet beyond y = 1 enter at
//      (s*, 1) with J(s*,1) = G(s*,1)/D2, G from Fb or from Gam at an earlier level.
//      Gam(s_n) = D2 \int J(s_n,y) c(y) dy once the level is done.
// Cost O(N^3) with contiguous dot products, O(rank N^2) when f is separable.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "pide/kernels/kernel_solution.hpp"
#include "pide/kernels/plant.hpp"

namespace pide::kernels {

struct SolveOptions {
    bool allow_low_rank = true;         ///< use the separable path when f factors to low_rank_tolerance
    double low_rank_tolerance = 1e-12;  ///< relative to max |f| on the grid nodes
};

/// Solves on N = grid intervals. Throws std::invalid_argument for grid < 4,
/// non-positive or non-finite delays, or a plant without c or f.
KernelSolution solve(const Plant& plant, std::size_t grid, const SolveOptions& options = {});

struct AutoOptions {
    std::optional<std::size_t> grid;   ///< fixed N (the estimate then uses N and N/2)
    double relative_tolerance = 1e-5;  ///< target of the Richardson estimate, relative to max |table|
    std::size_t max_grid = 1280;
    SolveOptions solve;
};

struct AutoSolve {
    KernelSolution solution;
    std::size_t grid = 0;
    double error_estimate = 0.0;  ///< estimated max table error of `solution`, relative to max_abs
    double max_abs = 0.0;         ///< solution.max_abs()
    double seconds = 0.0;         ///< wall time of all solves
    std::size_t rank = 0;         ///< 0 = general path
    bool reached_tolerance = false;
};

/// Solves at N and a coarser N' (N/2 when doubling) and estimates the error of
/// the finer tables as max |T_N - T_N'| / ((N/N')^2 - 1) over the nodes of the
/// coarser grid. Without a fixed grid, starts at N = 40 and doubles (the last
/// step capped at max_grid) until the estimate is below relative_tolerance.
AutoSolve solve_auto(const Plant& plant, const AutoOptions& options = {});

/// The delay-free design: Kn(0, y_i), y_i = i/grid, i = 0..grid, where Kn solves
/// the K equation with Kn(x,1) = \int_x^1 Kn(x,y) c(y) dy - c(x).
std::vector<double> nominal_gain(const Plant& plant, std::size_t grid, const SolveOptions& options = {});

}  // namespace pide::kernels
