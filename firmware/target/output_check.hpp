// Per-step comparison of a target example's outputs with the host's double
// outputs (expected_outputs.hpp), in the band of example_tolerance.hpp:
//
//     |U_target - U_host| <= absolute + relative |U_host|
//
// and of the number of safe-output steps (plus any check of the example's own, fail()). finish() prints the figures as
// `name = value` lines and "PASS", or "FAIL: ..." with exit status 3.
#pragma once

#include <cstddef>
#include <cstdio>

namespace pide_example {

class OutputCheck {
public:
    OutputCheck(double absolute, double relative) : absolute_(absolute), relative_(relative) {}

    /// One step: the target's output u, the host's, and whether the step applied safe_output.
    void add(std::size_t k, double u, double expected, bool safe_output) {
        safe_steps_ += safe_output ? 1 : 0;
        const double error = magnitude(u - expected);
        const double band = absolute_ + relative_ * magnitude(expected);
        if (error > worst_error_) worst_error_ = error;
        if (error / band > worst_band_) worst_band_ = error / band;
        if (error > band) {
            if (mismatches_ < 5)
                std::printf("mismatch at step %u: target %.9g, host %.9g\n", static_cast<unsigned>(k), u, expected);
            ++mismatches_;
        }
    }

    /// A failed check of the example's own (printed before finish()).
    void fail(const char* what) {
        std::printf("failed check: %s\n", what);
        ++mismatches_;
    }

    /// Prints the figures; returns the exit status (0, or 3 on any mismatch).
    int finish(std::size_t steps, std::size_t expected_safe_steps) {
        if (safe_steps_ != expected_safe_steps) {
            std::printf("safe-output steps: target %u, host %u\n", static_cast<unsigned>(safe_steps_),
                        static_cast<unsigned>(expected_safe_steps));
            ++mismatches_;
        }
        std::printf("steps = %u\nmax_abs_error = %.3g\nmax_error_over_band = %.3g\n", static_cast<unsigned>(steps),
                    worst_error_, worst_band_);
        if (mismatches_ != 0) {
            std::printf("FAIL: %u mismatches or failed checks\n", static_cast<unsigned>(mismatches_));
            return 3;
        }
        std::printf("PASS\n");
        return 0;
    }

private:
    static double magnitude(double x) { return x < 0.0 ? -x : x; }

    double absolute_, relative_;
    std::size_t mismatches_ = 0;
    std::size_t safe_steps_ = 0;
    double worst_error_ = 0.0;
    double worst_band_ = 0.0;
};

}  // namespace pide_example
