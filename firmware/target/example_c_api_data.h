/* The data of example_c_api.c, served from the C++ headers of the C++
 * example (sample_sequence.hpp, expected_outputs.hpp, example_tolerance.hpp)
 * by example_c_api_data.cpp, so that both examples check the same steps. */
#ifndef PIDE_EXAMPLE_C_API_DATA_H
#define PIDE_EXAMPLE_C_API_DATA_H

#ifdef __cplusplus
extern "C" {
#endif

unsigned pide_example_step_count(void);
/* u(y_j, t_k), NaN where the sequence injects a fault */
float pide_example_sample(unsigned j, unsigned k);
/* the host's double output of step k, and its acceptance band */
double pide_example_expected(unsigned k);
double pide_example_band(double expected);
unsigned pide_example_expected_safe_steps(void);

#ifdef __cplusplus
}
#endif

#endif
