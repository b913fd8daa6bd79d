# bench_controller: ns per step of the case (i) controller (T = 0.001, 101
# sensors) with direct sums against a plain dot product over the same taps and
# a naive modulo-ring implementation, ns per tap of the outlet controller (case
# (i) outlet gains, T = 0.001) against the state controller's, the state
# controller's ns per tap against the plain law's (hold_midpoint = off), and
# both controllers with the default sums (auto: exponential at T = 0.001) against the direct ones.
# Run: cmake --build <dir> --target bench_firmware
set(case_i ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf)
set(outlet_case_i ${PROJECT_SOURCE_DIR}/configs/paper_case_i_outlet.conf)
pide_generate_gains_variant(bench_case_i_gains ${case_i} bench_case_i_direct HEADER_NAME pide_bench_gains.hpp
                            SET "history_sums = direct")
pide_generate_gains_variant(bench_outlet_case_i_gains ${outlet_case_i} bench_outlet_case_i_direct
                            HEADER_NAME pide_bench_outlet_gains.hpp SET "history_sums = direct")
pide_generate_gains(bench_case_i_plain_gains CONFIG case_i_plain.conf HEADER_NAME pide_bench_plain_gains.hpp)
# The paper configurations as they are (exponential sums), under namespaces of their own.
pide_generate_gains_variant(bench_case_i_exponential_gains ${case_i} bench_case_i_exponential
                            HEADER_NAME pide_bench_exponential_gains.hpp SET "namespace = pide_case_i_exponential")
pide_generate_gains_variant(bench_outlet_case_i_exponential_gains ${outlet_case_i} bench_outlet_case_i_exponential
                            HEADER_NAME pide_bench_outlet_exponential_gains.hpp
                            SET "namespace = pide_case_i_outlet_exponential")
add_executable(bench_controller bench_controller.cpp)
target_link_libraries(bench_controller PRIVATE pide::firmware pide::bench_case_i_gains pide::bench_outlet_case_i_gains
                      pide::bench_case_i_plain_gains pide::bench_case_i_exponential_gains
                      pide::bench_outlet_case_i_exponential_gains)
target_compile_features(bench_controller PRIVATE cxx_std_20)
pide_host_options(bench_controller)
pide_add_bench(bench_controller bench_firmware)
