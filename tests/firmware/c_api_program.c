/* A C11 program on a generated C interface (plant.h; state or outlet
 * feedback, the same source for both): two instances, each step's input,
 * flags and counters against the C++ controller called directly on the same
 * samples (c_api_reference.cpp), which must agree bit for bit: through the
 * default fault policy with bad samples (NaN, and out of sensor_range where
 * the configuration has one) and a long bad-outlet run, a policy of its own
 * kept by plant_reset(), plant_init() back to the default, and a preload
 * (bumpless start) from a full and from a partial past. The second instance
 * runs on other samples throughout and must not see the first's calls.
 * PIDE_EXPECTED_FLAGS: the status bits the run must have raised. Exit 0
 * when all agree. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "c_api_reference.h"
#include "plant.h"

static unsigned failures = 0;
static uint32_t flags_seen = 0;
static plant_instance instances[2];

static void expect(int ok, const char* what, unsigned step) {
    if (!ok) {
        if (failures < 10) printf("FAIL at step %u: %s\n", step, what);
        ++failures;
    }
}

/* Sample j at step k of instance i: a travelling integer wave over 4096 (exact in float), NaN where a
 * fault is wanted, 5 (outside a sensor_range of [-2, 2]) on the outlet at every 89th step. */
static float sample(int i, unsigned j, unsigned k, unsigned bad_outlet_from, unsigned bad_outlet_to) {
    const int n = (int)k - 3 * (int)j + 500 * i;
    const int w = (n % 911 + 911) % 911 - 455 + (int)((unsigned)(n * 37) % 101u);
    const int outlet = j + 1 == PLANT_SENSOR_COUNT;
    if (i == 0 && outlet && k >= bad_outlet_from && k < bad_outlet_to) return NAN;
    if (outlet && k % 89 == 7) return 5.0f;
    if (j == 5 && k % 97 == 3) return NAN;
    return (float)w / 4096.0f;
}

/* One step of instance i against its reference; returns 1 when it applied safe_output, the input in *applied. */
static int step_and_compare(int i, unsigned k, unsigned bad_outlet_from, unsigned bad_outlet_to, float* applied) {
    float samples[PLANT_SENSOR_COUNT];
    float u;
    float r;
    uint32_t expected[5];
    plant_step_status status;
    unsigned j;
    for (j = 0; j < PLANT_SENSOR_COUNT; ++j) samples[j] = sample(i, j, k, bad_outlet_from, bad_outlet_to);
    u = plant_step(&instances[i], samples);
    r = reference_step(i, samples);
    status = plant_status(&instances[i]);
    reference_status(i, expected);
    expect(memcmp(&u, &r, sizeof u) == 0, "the input differs from the C++ controller's", k);
    expect(status.flags == expected[0] && status.bad_samples == expected[1] &&
               status.consecutive_bad_outlet == expected[2] && status.total_bad_samples == expected[3] &&
               status.total_safe_steps == expected[4],
           "the status differs from the C++ controller's", k);
    flags_seen |= status.flags;
    *applied = u;
    return (status.flags & PLANT_STATUS_SAFE_OUTPUT) != 0;
}

/* steps steps, instance 0's outlet bad on [bad_outlet_from, bad_outlet_to); its policy's threshold and safe
 * output. Instance 1 steps alongside with good outlet samples. */
static void run(unsigned steps, unsigned bad_outlet_from, unsigned bad_outlet_to, unsigned threshold,
                float safe_output) {
    const unsigned bad_run = bad_outlet_to - bad_outlet_from;
    unsigned safe_steps = 0;
    unsigned k;
    float u;
    for (k = 0; k < steps; ++k) {
        if (step_and_compare(0, k, bad_outlet_from, bad_outlet_to, &u)) {
            expect(u == safe_output, "safe output not applied", k);
            ++safe_steps;
        }
        step_and_compare(1, k, 0, 0, &u);
    }
    expect(safe_steps == (bad_run >= threshold ? bad_run - threshold + 1 : 0),
           "safe output from the threshold's bad outlet sample to the end of the run", steps);
}

/* Preload instance i (C and reference) from the samples' own past: the first input_count and outlet_count
 * lags of a smooth input and the outlet sample sequence. */
static void preload(int i, uint32_t input_count, uint32_t outlet_count) {
    static float input_past[PLANT_PRELOAD_INPUT_LAGS];
    static float outlet_past[PLANT_PRELOAD_OUTLET_LAGS + 1];
    uint32_t l;
    for (l = 1; l <= PLANT_PRELOAD_INPUT_LAGS; ++l) input_past[l - 1] = (float)((int)(l * 7u % 64u) - 32) / 1024.0f;
    for (l = 1; l <= PLANT_PRELOAD_OUTLET_LAGS; ++l)
        outlet_past[l - 1] = sample(1, PLANT_SENSOR_COUNT - 1, 4000u - l, 0, 0);
    plant_preload(&instances[i], input_past, input_count, outlet_past, outlet_count);
    reference_preload(i, input_past, input_count, outlet_past, outlet_count);
}

int main(void) {
    unsigned k;
    float u;
    expect(PLANT_SENSOR_COUNT == reference_constant(0) && PLANT_SPATIAL_TAP_COUNT == reference_constant(1) &&
               PLANT_OUTLET_TAP_COUNT == reference_constant(2) && PLANT_INPUT_TAP_COUNT == reference_constant(3) &&
               PLANT_TAP_COUNT == reference_constant(4),
           "the size macros differ from the controller's constants", 0);
    expect(PLANT_SCALAR_IS_DOUBLE == 0 && PLANT_FORMAT_VERSION >= 4u && strlen(PLANT_GENERATOR_VERSION) >= 5,
           "scalar and version macros", 0);

    plant_init(&instances[0]);
    plant_init(&instances[1]);
    reference_reset(0);
    reference_reset(1);
    run(1500, 1000, 1010, 5, 0.0f); /* the default policy: safe output from the 5th bad outlet sample */

    plant_set_fault_policy(&instances[0], 2, 0.25f);
    reference_set_fault_policy(0, 2, 0.25f);
    plant_reset(&instances[0]);
    reference_reset(0);
    run(300, 100, 104, 2, 0.25f); /* the policy survives reset */

    plant_init(&instances[0]);
    reference_set_fault_policy(0, 5, 0.0f);
    reference_reset(0);
    run(300, 100, 110, 5, 0.0f); /* init restores the default policy */

    preload(0, PLANT_PRELOAD_INPUT_LAGS, PLANT_PRELOAD_OUTLET_LAGS); /* the whole past */
    preload(1, PLANT_PRELOAD_INPUT_LAGS / 2, 3);                     /* part of it: the rest is 0 */
    for (k = 0; k < 400; ++k) {
        step_and_compare(0, 4000u + k, 0, 0, &u);
        step_and_compare(1, 4000u + k, 0, 0, &u);
    }
    plant_preload(&instances[1], NULL, 7, NULL, 7); /* no arrays: an all-zero past */
    reference_preload(1, NULL, 0, NULL, 0);
    for (k = 0; k < 50; ++k) step_and_compare(1, k, 0, 0, &u);

    expect((flags_seen & (PIDE_EXPECTED_FLAGS)) == (PIDE_EXPECTED_FLAGS), "an expected status flag never came", 0);
    printf("C interface (%s feedback): %u samples per step, %u taps, flags seen 0x%02x, %s\n",
           PLANT_FEEDBACK_OUTLET ? "outlet" : "state", (unsigned)PLANT_SENSOR_COUNT, (unsigned)PLANT_TAP_COUNT,
           (unsigned)flags_seen, failures == 0 ? "PASS" : "FAIL");
    return failures == 0 ? 0 : 1;
}
