# Tests of the host_sim command line: the library in-process (test_host_sim_cli),
# the executable's exit codes and messages (support/expect_exit.cmake) and the
# paper page in a headless browser (browser_check.cmake, page_check.html).

pide_add_test(test_host_sim_cli PREFIX "host_sim cli: "
  SOURCES synthetic_run.cpp test_options.cpp test_outputs.cpp test_app.cpp test_parallel_map.cpp
  LIBS pide::host_sim_cli pide_test_xml_check)
target_compile_definitions(test_host_sim_cli PRIVATE
  PIDE_CLI_TEST_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_CLI_TEST_PAPER_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/paper_configs"
  PIDE_CLI_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")

# host_sim killed (SIGKILL) at every step of its output stage, and its repair killed at
# every step, DIR checked file by file; SIGINT and SIGTERM at every step of a run and on
# --paper (tests/support/kill_points.hpp).
pide_add_test(host_sim_kill_test PREFIX "host_sim: " SOURCES test_kill.cpp PROPERTIES TIMEOUT 300)
target_include_directories(host_sim_kill_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(host_sim_kill_test PRIVATE PIDE_KILL_HOST_SIM="$<TARGET_FILE:host_sim>"
  PIDE_KILL_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_KILL_PAPER_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/paper_configs")
add_dependencies(host_sim_kill_test host_sim)

# The executable itself: exit code and a regular expression on its output.
function(host_sim_expect name code regex)
  add_test(NAME "host_sim exe: ${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECTED_CODE=${code} "-DEXPECTED_OUTPUT=${regex}"
                   -P ${PIDE_TEST_EXPECT_EXIT} -- $<TARGET_FILE:host_sim> ${ARGN})
endfunction()
set(cfg ${CMAKE_CURRENT_SOURCE_DIR}/configs)
set(out ${CMAKE_CURRENT_BINARY_DIR}/exe_out)
host_sim_expect("help" 0 "usage:" --help)
host_sim_expect("repair of a folder with nothing to repair" 0 "host_sim: nothing to repair in .*exe_out" --repair --out ${out})
host_sim_expect("repair takes --out only" 2 "option --config: not used by --repair"
                --repair --config ${cfg}/quick_case_i.conf --out ${out})
host_sim_expect("no arguments" 2 "no options given" )
host_sim_expect("unknown option" 2 "unknown option '--frobnicate'" --frobnicate)
host_sim_expect("bad number" 2 "option --t-end: value '1e': not a number"
                --config ${cfg}/quick_case_i.conf --scenario open --t-end 1e --out ${out})
host_sim_expect("bad scenario" 2 "option --scenario: value 'closed'"
                --config ${cfg}/quick_case_i.conf --scenario closed --out ${out})
host_sim_expect("config error" 2 "bad_number.conf:3.*D1.*1x"
                --config ${cfg}/bad_number.conf --scenario open --out ${out})
host_sim_expect("plant grid the simulator refuses" 2 "refused the run settings.*--plant-grid 37"
                --config ${cfg}/quick_case_i.conf --scenario open --plant-grid 37 --out ${out}/refused)
host_sim_expect("verify rejects simpson case (ii)" 3 "rejected" --verify --config ${cfg}/case_ii_simpson.conf)
host_sim_expect("verify horizon below the minimum" 2 "option --t-end: value '10.01': below the verification's minimum"
                --verify --config ${cfg}/quick_case_i.conf --t-end 10.01)
host_sim_expect("plant grid off the sensors" 2 "plant grid 1001 puts the 51 sensors off the plant nodes.*usable grids"
                --config ${cfg}/quick_case_i.conf --scenario open --plant-grid 1001 --out ${out}/off_grid)
host_sim_expect("tiny true input delay" 0 "wrote .*trace.csv"
                --config ${cfg}/quick_case_i.conf --scenario compensated --t-end 1 --d1-true 1e-12 --out ${out}/tiny_d1)
host_sim_expect("t-end out of range" 2 "option --t-end: value '1e17': must be > 0 and at most 1e5"
                --config ${cfg}/quick_case_i.conf --scenario open --t-end 1e17 --out ${out}/long)
host_sim_expect("open loop run" 0 "wrote .*trace.csv"
                --config ${cfg}/quick_case_i.conf --scenario open --t-end 2 --out ${out}/open)
host_sim_expect("numerical failure" 3 "cannot reach relative error 1e-12 within max_grid = 40"
                --config ${cfg}/unreachable_tolerance.conf --scenario compensated --out ${out}/unreachable)
host_sim_expect("seed in a single run without noise" 2 "option --seed: a single run uses it for --noise only"
                --config ${cfg}/quick_case_i.conf --scenario open --seed 3 --out ${out}/seeded)
# Outlet feedback and outlet noise.
set(outlet_cfg ${CMAKE_CURRENT_SOURCE_DIR}/paper_configs/paper_case_i_outlet.conf)
host_sim_expect("noise below zero" 2 "option --noise: value '-1e-3': the standard deviation must be >= 0 and at most 1000"
                --config ${outlet_cfg} --scenario compensated --noise -1e-3 --out ${out}/noise_negative)
host_sim_expect("noise not a number" 2 "option --noise: value 'small': not a number"
                --config ${outlet_cfg} --scenario compensated --noise small --out ${out}/noise_word)
host_sim_expect("noise not finite" 2 "option --noise: value 'inf': not a finite number"
                --config ${outlet_cfg} --scenario compensated --noise inf --out ${out}/noise_inf)
host_sim_expect("noise in the open loop" 2 "option --noise: needs --scenario compensated"
                --config ${outlet_cfg} --scenario open --noise 0.1 --out ${out}/noise_open)
host_sim_expect("seed not a number" 2 "option --seed: value '-4': not a non-negative integer"
                --config ${outlet_cfg} --scenario compensated --noise 0.1 --seed -4 --out ${out}/noise_seed)
host_sim_expect("outlet feedback refuses the nominal law" 2
                "refused the run settings.*feedback = outlet: the nominal law reads sensors along the plant"
                --config ${outlet_cfg} --scenario nominal --t-end 1 --out ${out}/outlet_nominal)
host_sim_expect("outlet feedback with noise" 0 "wrote .*trace.csv"
                --config ${outlet_cfg} --scenario compensated --t-end 2 --noise 1e-3 --seed 5 --out ${out}/outlet_noise)
host_sim_expect("outlet feedback verified" 0 "accepted" --verify --config ${outlet_cfg})
host_sim_expect("sweep period off the outlet observer grid" 2
                "option --periods: value '0.03': .*paper_case_i_outlet.conf has feedback = outlet, and at this period .*the nearest usable periods are 0.03030303[0-9]* [(]1/33[)] and 0.02941176[0-9]* [(]1/34[)]"
                --sweep --config ${outlet_cfg} --periods 0.03 --out ${out}/outlet_sweep_period)
host_sim_expect("bad initial expression" 2 "option --v0: value 'sin\\(pi\\*s': column"
                --config ${cfg}/quick_case_i.conf --scenario open --v0 "sin(pi*s" --out ${out}/bad_v0)
# Off the grid (T = 0.00903), a true input delay below half a plant step (h/2 = 1/900).
host_sim_expect("off-grid run with a true input delay below half a plant step" 0 "wrote .*trace.csv"
                --config ${cfg}/off_grid_m11.conf --scenario open --d1-true 0.001 --t-end 2 --out ${out}/off_grid_d1)
host_sim_expect("off-grid sweep to a true input delay below half a plant step" 0 "0.00903 -0.9995 0 .*wrote .*sweep.csv"
                --sweep --config ${cfg}/off_grid_m11.conf --d1-offsets -0.9995:-0.9995:1 --d2-offsets 0:0:1
                --out ${out}/off_grid_sweep)
# (A ';' would split the CMake argument: items after the first are tested in test_options.cpp.)
host_sim_expect("faults naming the item" 2 "option --faults: item 1 'spike:sensor=outlet,t=8': spike needs value"
                --config ${cfg}/quick_case_i.conf --scenario compensated --faults "spike:sensor=outlet,t=8"
                --out ${out}/faults_bad)
host_sim_expect("faults in a run" 0 "flagged_steps = 50\n.*faults = nan:sensors=0-9,t=5,steps=50\n.*wrote .*trace.csv"
                --config ${cfg}/quick_case_i.conf --scenario compensated --t-end 12 --faults "nan:sensors=0-9,t=5,steps=50"
                --out ${out}/faults)

# The paper page in a real browser (headless Chromium; skipped when none is installed).
add_test(NAME "host_sim exe: paper page in a browser"
         COMMAND ${CMAKE_COMMAND} -DHOST_SIM=$<TARGET_FILE:host_sim> -DCONFIGS=${CMAKE_CURRENT_SOURCE_DIR}/paper_configs
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/browser_paper
                 -DCHECK_PAGE=${CMAKE_CURRENT_SOURCE_DIR}/page_check.html
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.cmake)
set_tests_properties("host_sim exe: paper page in a browser" PROPERTIES
                     SKIP_REGULAR_EXPRESSION "no chromium found, skipped" TIMEOUT 400)

# --pil with a target on the host (pil_host_target.cpp: the target's PIL session
# on stdin/stdout) for quick_case_i.conf: the PIL run must give the host run's
# trace (same float law, same compiler), and every failure of the target is an
# error naming it that leaves the output folder as it was.
pide_generate_gains(host_sim_pil_quick CONFIG configs/quick_case_i.conf)
add_executable(pil_host_target pil_host_target.cpp)
target_include_directories(pil_host_target PRIVATE ${PROJECT_SOURCE_DIR}/firmware/target)
target_compile_definitions(pil_host_target PRIVATE "PIDE_PIL_GAINS_HEADER=\"host_sim_pil_quick.hpp\""
                                                   PIDE_PIL_NAMESPACE=pide_gains)
target_link_libraries(pil_host_target PRIVATE pide::host_sim_pil_quick)
pide_host_options(pil_host_target)
set(pil_target $<TARGET_FILE:pil_host_target>)
set(quick ${cfg}/quick_case_i.conf)
host_sim_expect("pil run on a host target" 0 "pil_steps = 101\n.*pil_cpu_load_percent = 0.05\n.*wrote .*trace.csv"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_ok
                --pil "PIL_HOST_INSTRUCTIONS=1680 ${pil_target}" --cpu-hz 168e6)
host_sim_expect("pil deadline missed" 3 "pil_deadline_met = 0\n.*deadline missed: a step took 5000 instructions, the period has 2000 cycles"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_late
                --pil "PIL_HOST_INSTRUCTIONS=5000 ${pil_target}" --cpu-hz 1e5)
host_sim_expect("pil target dies" 1 "at step 7\\): the target closed its output while the reply to step 7 was awaited.*exit status 9"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_ok
                --pil "PIL_HOST_FAULT=die:7 ${pil_target}")
host_sim_expect("pil malformed reply" 1 "the reply to step 3 is not a 'U' frame; received 1 byte: 58 \\('X'\\)"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_ok
                --pil "PIL_HOST_FAULT=garble:3 ${pil_target}")
host_sim_expect("pil reply for another step" 1 "the reply to step 5 names step 6"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_ok
                --pil "PIL_HOST_FAULT=wrong-step:5 ${pil_target}")
host_sim_expect("pil timeout" 1 "no frame within 0.5 s \\(the reply timeout\\) while awaiting the reply to step 2.*now stopped"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_ok
                --pil "PIL_HOST_FAULT=hang:2 ${pil_target}" --pil-timeout 0.5)
host_sim_expect("pil image of another configuration" 1 "the image was built for another configuration"
                --config ${outlet_cfg} --scenario compensated --t-end 2 --out ${out}/pil_other --pil "${pil_target}")
host_sim_expect("pil command not found" 1 "the target closed its output while the hello frame was awaited.*exit status 127"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_missing --pil "/nonexistent/pil_image")
host_sim_expect("pil needs the compensated law" 2 "option --pil: needs --scenario compensated"
                --config ${quick} --scenario open --out ${out}/pil_open --pil "${pil_target}")
host_sim_expect("cpu-hz without pil" 2 "option --cpu-hz: used with --pil COMMAND only"
                --config ${quick} --scenario compensated --out ${out}/pil_hz --cpu-hz 1e6)
# After the failures above the folder of the good run still holds its files, whole.
add_test(NAME "host_sim exe: pil failures leave the earlier run"
         COMMAND ${CMAKE_COMMAND} -DTRACE=${out}/pil_ok/trace.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/pil_trace_check.cmake)
set_tests_properties("host_sim exe: pil run on a host target" PROPERTIES FIXTURES_SETUP pil_ok)
set_tests_properties("host_sim exe: pil target dies" "host_sim exe: pil malformed reply"
                     "host_sim exe: pil reply for another step" "host_sim exe: pil timeout"
                     PROPERTIES FIXTURES_REQUIRED pil_ok RESOURCE_LOCK pil_ok_dir)
set_tests_properties("host_sim exe: pil failures leave the earlier run" PROPERTIES FIXTURES_REQUIRED pil_ok
  DEPENDS "host_sim exe: pil target dies;host_sim exe: pil malformed reply;host_sim exe: pil reply for another step;host_sim exe: pil timeout")
# The PIL run against the host run of the same configuration (the check of the
# Cortex-M4F PIL tests, firmware/target/pil_compare.cpp).
add_executable(pil_compare_host ${PROJECT_SOURCE_DIR}/firmware/target/pil_compare.cpp)
pide_host_options(pil_compare_host)
host_sim_expect("pil reference host run" 0 "wrote .*trace.csv"
                --config ${quick} --scenario compensated --t-end 2 --out ${out}/pil_host_ref)
set_tests_properties("host_sim exe: pil reference host run" PROPERTIES FIXTURES_SETUP pil_host_ref)
add_test(NAME "host_sim exe: pil run matches the host run"
         COMMAND pil_compare_host ${out}/pil_host_ref/trace.csv ${out}/pil_ok/trace.csv)
set_tests_properties("host_sim exe: pil run matches the host run" PROPERTIES FIXTURES_REQUIRED "pil_ok;pil_host_ref")
# --paper with a PIL images folder that lacks the images: the section says which is missing
# (or that qemu-system-arm is not on PATH) and the page is still written.
host_sim_expect("paper with a PIL images folder without images" 0
                "on the target: Skipped: (the PIL image .*pide_paper_case_i_pil.elf is missing|qemu-system-arm is not on PATH).*wrote .*index.html"
                --paper --configs ${CMAKE_CURRENT_SOURCE_DIR}/paper_configs --out ${out}/paper_no_images
                --pil-images ${out}/no_images)
