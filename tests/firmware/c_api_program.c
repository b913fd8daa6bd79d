/* A C11 program on the generated C interface of the paper's case (i) gains
 * (case_i.h): every step's input, flags and counters against pide::Controller
 * called directly on the same samples (c_api_reference.cpp), which must agree
 * bit for bit: through the default fault policy with bad sensor samples and a
 * long bad-outlet run, then a policy of its own kept by case_i_reset(), then
 * case_i_init() back to the default. Exit 0 when all agree. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "c_api_reference.h"
#include "case_i.h"

static unsigned failures = 0;

static void expect(int ok, const char *what, unsigned step) {
    if (!ok) {
        if (failures < 10) printf("FAIL at step %u: %s\n", step, what);
        ++failures;
    }
}

/* Sample j at step k: a travelling integer wave over 4096 (exact in float), NaN where a fault is wanted. */
static float sample(unsigned j, unsigned k, unsigned bad_outlet_from, unsigned bad_outlet_to) {
    const int i = (int)k - 3 * (int)j;
    const int w = (i % 911 + 911) % 911 - 455 + (int)((unsigned)(i * 37) % 101u);
    if (j == 5 && k % 97 == 3) return NAN;
    if (j + 1 == CASE_I_SENSOR_COUNT && k >= bad_outlet_from && k < bad_outlet_to) return NAN;
    return (float)w / 4096.0f;
}

/* steps steps with the outlet bad on [bad_outlet_from, bad_outlet_to); the policy's threshold and safe output. */
static void run(unsigned steps, unsigned bad_outlet_from, unsigned bad_outlet_to, unsigned threshold,
                float safe_output) {
    const unsigned bad_run = bad_outlet_to - bad_outlet_from;
    float samples[CASE_I_SENSOR_COUNT];
    unsigned k;
    unsigned j;
    unsigned safe_steps = 0;
    for (k = 0; k < steps; ++k) {
        float u;
        float r;
        uint32_t expected[5];
        case_i_step_status status;
        for (j = 0; j < CASE_I_SENSOR_COUNT; ++j) samples[j] = sample(j, k, bad_outlet_from, bad_outlet_to);
        u = case_i_step(samples);
        r = reference_step(samples);
        status = case_i_status();
        reference_status(expected);
        expect(memcmp(&u, &r, sizeof u) == 0, "the input differs from pide::Controller's", k);
        expect(status.flags == expected[0] && status.bad_samples == expected[1] &&
                   status.consecutive_bad_outlet == expected[2] && status.total_bad_samples == expected[3] &&
                   status.total_safe_steps == expected[4],
               "the status differs from pide::Controller's", k);
        if ((status.flags & CASE_I_STATUS_SAFE_OUTPUT) != 0) {
            expect(u == safe_output, "safe output not applied", k);
            ++safe_steps;
        }
    }
    expect(safe_steps == (bad_run >= threshold ? bad_run - threshold + 1 : 0),
           "safe output from the threshold's bad outlet sample to the end of the run", steps);
}

int main(void) {
    expect(CASE_I_SENSOR_COUNT == reference_constant(0) && CASE_I_SPATIAL_TAP_COUNT == reference_constant(1) &&
               CASE_I_OUTLET_TAP_COUNT == reference_constant(2) && CASE_I_INPUT_TAP_COUNT == reference_constant(3) &&
               CASE_I_TAP_COUNT == reference_constant(4),
           "the size macros differ from the controller's constants", 0);
    expect(CASE_I_SCALAR_IS_DOUBLE == 0 && CASE_I_FORMAT_VERSION >= 3u && strlen(CASE_I_GENERATOR_VERSION) >= 5,
           "scalar and version macros", 0);

    case_i_init();
    reference_reset();
    run(1500, 1000, 1010, 5, 0.0f); /* the default policy: safe output from the 5th bad outlet sample */

    case_i_set_fault_policy(2, 0.25f);
    reference_set_fault_policy(2, 0.25f);
    case_i_reset();
    reference_reset();
    run(300, 100, 104, 2, 0.25f); /* the policy survives reset */

    case_i_init();
    reference_set_fault_policy(5, 0.0f);
    reference_reset();
    run(300, 100, 110, 5, 0.0f); /* init restores the default policy */

    printf("C interface of case (i): %u sensors, %u taps, %s\n", (unsigned)CASE_I_SENSOR_COUNT,
           (unsigned)CASE_I_TAP_COUNT, failures == 0 ? "PASS" : "FAIL");
    return failures == 0 ? 0 : 1;
}
