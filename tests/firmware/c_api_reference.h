/* The reference side of c_api_program.c: the same paper case (i) gains
 * driven through pide::Controller directly (c_api_reference.cpp). */
#ifndef PIDE_TEST_C_API_REFERENCE_H
#define PIDE_TEST_C_API_REFERENCE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Controller constants: 0 sensors, 1 spatial taps, 2 outlet taps, 3 input taps, 4 all taps. */
size_t reference_constant(int which);
void reference_reset(void);
void reference_set_fault_policy(uint32_t max_bad_outlet_steps, float safe_output);
float reference_step(const float *samples);
/* flags, bad_samples, consecutive_bad_outlet, total_bad_samples, total_safe_steps */
void reference_status(uint32_t out[5]);

#ifdef __cplusplus
}
#endif

#endif
