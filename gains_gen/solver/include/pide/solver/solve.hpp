// pide/solver/solve.hpp - solving the kernel equations of docs/numerics.md section 2.
//
// Marching order (no iteration, every value depends on values already known):
//   1. K rows from x = 1 down to x = 0; along each characteristic (x+s, y+s)
//        K(i,j) = K(i+1,j+1) - h/2 [S(i,j) + S(i+1,j+1)],  S = f - \int_x^y K(x,th) f(th,y) dth
//      with the trapezoid rule in th, implicit in K(i,j) (one scalar factor),
//      j swept upward; the inflow K(i,N) = Fb(x_i + D2)/D2 interpolates Fb on
//      rows >= i (row i itself enters implicitly when D2 < 2h).
//      Fb(x_i) = D2 \int K(x_i,y) c(y) dy - D2 c(x_i) once the row is done.
//   2. J on levels s_k = k h/D1 (k = 0..floor(N D1)) from J(0,.) = K(0,.): the
//      characteristic through (s_{k+1}, y_j) starts at (s_k, y_{j+1}), a node, so
//        J(k+1,j) = J(k,j+1) + h/2 [I(k,j+1) + I(k+1,j)],  I = \int_0^y J(s,th) f(th,y) dth
//      (trapezoid, implicit in J(k+1,j)) transports J without interpolation for
//      any D1, and kinks of J (from the corners of its boundary data) stay sharp.
//      J(k+1,N) = G(s_{k+1},1)/D2, with G(s,1) = Fb(D2 - D1 s) or Gam(s - D2/D1)
//      from earlier levels (cubic interpolation on the level nodes); when
//      s - D2/D1 is past the last finished level (N D2 < 1) the level in progress
//      is a node of that interpolation, solved as a scalar with its own Gam.
//      When N D1 is not whole, one partial step of length 1 - s_K reaches s = 1,
//      with J and I at its feet by ENO cubic interpolation along level K that
//      does not reach across J's kinks.
//      Gam(s_k) = D2 \int J(s_k,y) c(y) dy once a level is done.
//      The stored J surface has rows n/N, linear in s between levels.
//   Kinks of K and J (y - x = D2 in K for D2 < 1; y + D1 s = 1, D2, 1 + D2 in J,
//   src/kink_lines.hpp) lie inside cells unless N D1 and N D2 are whole; every
//   trapezoid integral across one adds its kink mass -(h^2/2) theta (1 - theta) [v'] g
//   (src/kink_quadrature.hpp), so the error keeps a smooth h^2 expansion for any delays.
// Cost O((1/6 + D1/2) N^3) multiply-adds (contiguous dot products), O(rank (1 + D1) N^2)
// when f is separable to low_rank_tolerance (cross approximation, low_rank.hpp: O(rank N)
// samples of f; its error is added to solve_auto's estimate). Memory: K packed
// ((N+1)(N+2)/2 doubles), J ((N+1)^2) and on the general path the samples of f ((N+1)^2).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "pide/solver/kernel_solution.hpp"
#include "pide/solver/plant.hpp"

namespace pide::solver {

struct SolveOptions {
    bool allow_low_rank = true;         ///< use the separable path when f factors to low_rank_tolerance
    double low_rank_tolerance = 1e-12;  ///< relative to max |f|; the rank follows it (up to kMaxCrossRank, N/4)
    bool surfaces = true;               ///< keep the K and J surfaces (KernelSolution::has_surfaces)
};

/// Solves on N = grid intervals. Throws std::invalid_argument for grid < 4,
/// non-positive or non-finite delays, or a plant without c or f.
KernelSolution solve(const Plant& plant, std::size_t grid, const SolveOptions& options = {});

struct AutoOptions {
    std::optional<std::size_t> grid;   ///< fixed N: the estimate uses N, N/2 and, when >= 4, N/4; below 8, N, 2N and 4N
    double relative_tolerance = 1e-5;  ///< target of the Richardson estimate, relative to max |table|
    std::size_t max_grid = 1280;
    SolveOptions solve;  ///< of the returned solve; the coarser grids' solves never keep surfaces
};

struct AutoSolve {
    KernelSolution solution;
    std::size_t grid = 0;
    double error_estimate =
        0.0;  ///< estimated max table error of `solution`, relative to max_abs (incl. the separable f's error)
    double max_abs = 0.0;  ///< solution.max_abs()
    double seconds = 0.0;  ///< wall time of all solves
    std::size_t rank = 0;  ///< 0 = general path
    bool reached_tolerance = false;
    double observed_order = 0.0;  ///< of the last three grids (solve_auto below; 0 without a third)
};

/// Solves at N and a coarser N' (N/2 when doubling) and estimates the error of
/// the finer tables as d / ((N/N')^p - 1), d = max |T_N - T_N'| over the fine
/// nodes and fine cell midpoints of j1, g1 and j0. p = 2 unless the grid pair
/// below (N'' = N'/2, difference d') shows slower convergence: the observed
/// order p_obs, d'/d = r^p (r'^p - 1)/(r^p - 1) with r = N/N', r' = N'/N''
/// (log2(d'/d) when both are 2), replaces p when below 1.8 (at least 0.5), so a
/// pre-asymptotic pair never claims second-order accuracy. Without a fixed grid, starts at
/// N = min(40, max_grid), or at 2 N_0 with N_0 the smallest multiple >= 20 of
/// the smallest b making b D1 and b D2 whole (kinks on nodes) when 2 N_0 <=
/// max_grid, and doubles (the last step capped at max_grid) until the estimate is below
/// relative_tolerance; it stops early when a solution is not finite
/// (reached_tolerance is then false and error_estimate NaN or infinite).
AutoSolve solve_auto(const Plant& plant, const AutoOptions& options = {});

/// The delay-free design: Kn(0, y_i), y_i = i/grid, i = 0..grid, where Kn solves
/// the K equation with Kn(x,1) = \int_x^1 Kn(x,y) c(y) dy - c(x).
std::vector<double> nominal_gain(const Plant& plant, std::size_t grid, const SolveOptions& options = {});

}  // namespace pide::solver
