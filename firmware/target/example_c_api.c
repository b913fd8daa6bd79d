/* Target example of the C interface: the paper's case (i) controller in float
 * through pide_case_i.h (gains_gen --c-header; one pide_case_i_instance in static storage),
 * called from C11 over the sample sequence of example_case_i, every output
 * against the host's double computation (example_c_api_data.h). Exit status
 * 0 on success, 3 on any mismatch. */
#include <stdio.h>

#include "example_c_api_data.h"
#include "pide_case_i.h"

static float samples[PIDE_CASE_I_SENSOR_COUNT];
static pide_case_i_instance controller;

static double magnitude(double x) { return x < 0.0 ? -x : x; }

int main(void) {
    const unsigned steps = pide_example_step_count();
    unsigned mismatches = 0;
    unsigned safe_steps = 0;
    double worst_error = 0.0;
    unsigned k;
    pide_case_i_init(&controller);
    for (k = 0; k < steps; ++k) {
        unsigned j;
        double u;
        double expected;
        double error;
        for (j = 0; j < PIDE_CASE_I_SENSOR_COUNT; ++j) samples[j] = pide_example_sample(j, k);
        u = (double)pide_case_i_step(&controller, samples);
        if ((pide_case_i_status(&controller).flags & PIDE_CASE_I_STATUS_SAFE_OUTPUT) != 0) ++safe_steps;
        expected = pide_example_expected(k);
        error = magnitude(u - expected);
        if (error > worst_error) worst_error = error;
        if (error > pide_example_band(expected)) {
            if (mismatches < 5) printf("mismatch at step %u: target %.9g, host %.9g\n", k, u, expected);
            ++mismatches;
        }
    }
    if (safe_steps != pide_example_expected_safe_steps()) {
        printf("safe-output steps: target %u, host %u\n", safe_steps, pide_example_expected_safe_steps());
        ++mismatches;
    }
    printf("steps = %u\nsensors = %u\ntaps_per_step = %u\nmax_abs_error = %.3g\n", steps,
           (unsigned)PIDE_CASE_I_SENSOR_COUNT, (unsigned)PIDE_CASE_I_TAP_COUNT, worst_error);
    if (mismatches != 0) {
        printf("FAIL: %u mismatches\n", mismatches);
        return 3;
    }
    printf("PASS\n");
    return 0;
}
