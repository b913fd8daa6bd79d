# bench_controller: ns per step of the case (i) controller (T = 0.001, 101
# sensors) against a plain dot product over the same taps and a naive
# modulo-ring implementation, and ns per tap of the outlet controller (case (i)
# outlet gains, T = 0.01) against the state controller's, and the state
# controller's ns per tap against the plain law's (hold_midpoint = off).
# Run: cmake --build <dir> --target bench_firmware
pide_generate_gains(bench_case_i_gains CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf
                    HEADER_NAME pide_bench_gains.hpp)
pide_generate_gains(bench_outlet_case_i_gains CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i_outlet.conf
                    HEADER_NAME pide_bench_outlet_gains.hpp)
pide_generate_gains(bench_case_i_plain_gains CONFIG case_i_plain.conf HEADER_NAME pide_bench_plain_gains.hpp)
add_executable(bench_controller bench_controller.cpp)
target_link_libraries(bench_controller PRIVATE pide::firmware pide::bench_case_i_gains pide::bench_outlet_case_i_gains
                      pide::bench_case_i_plain_gains)
target_compile_features(bench_controller PRIVATE cxx_std_20)
pide_host_options(bench_controller)
pide_add_bench(bench_controller bench_firmware)
