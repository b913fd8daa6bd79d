/* The reference side of c_api_program.c: the same gains driven through the
 * C++ controller directly (c_api_reference.cpp; pide::Controller, or
 * pide::OutletController for outlet feedback), two independent instances. */
#ifndef PIDE_TEST_C_API_REFERENCE_H
#define PIDE_TEST_C_API_REFERENCE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Controller constants: 0 sensors, 1 spatial taps, 2 outlet taps, 3 input taps, 4 all taps. */
size_t reference_constant(int which);
/* instance 0 or 1 */
void reference_reset(int instance);
void reference_set_fault_policy(int instance, uint32_t max_bad_outlet_steps, float safe_output);
float reference_step(int instance, const float* samples);
/* preload from input_past[l-1] = U(t_0 - l T), outlet_past[l-1] = y(t_0 - l T), 0 past the counts */
void reference_preload(int instance, const float* input_past, size_t input_count, const float* outlet_past,
                       size_t outlet_count);
/* flags, bad_samples, consecutive_bad_outlet, total_bad_samples, total_safe_steps */
void reference_status(int instance, uint32_t out[5]);

#ifdef __cplusplus
}
#endif

#endif
