# Per-target compile settings (no global flags).
#   pide_host_options(<target>)      host code (C++20 allowed): warnings (-Wconversion too), sanitizers
#   pide_firmware_options(<target>)  code that runs on the controller (C++17): strict warnings
#
# PIDE_WARNINGS_AS_ERRORS (default OFF; ON in this project's presets and CI)
# adds -Werror to both. PIDE_SANITIZERS (cache, e.g. "address,undefined", set
# by the `sanitize` preset) instruments every host target; a finding aborts
# the test.
option(PIDE_WARNINGS_AS_ERRORS "Treat the warnings of this project's targets as errors (-Werror)" OFF)
set(PIDE_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list for host targets")

# -Werror when PIDE_WARNINGS_AS_ERRORS is on, for a target's compile options.
set(PIDE_WERROR "$<$<BOOL:${PIDE_WARNINGS_AS_ERRORS}>:-Werror>")

function(pide_host_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wconversion ${PIDE_WERROR})
  if(PIDE_SANITIZERS)
    target_compile_options(${target} PRIVATE
      -fsanitize=${PIDE_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${PIDE_SANITIZERS})
  endif()
endfunction()

function(pide_firmware_options target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wconversion -Wshadow -Wdouble-promotion ${PIDE_WERROR})
  if(PIDE_SANITIZERS AND NOT CMAKE_CROSSCOMPILING)
    target_compile_options(${target} PRIVATE
      -fsanitize=${PIDE_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${PIDE_SANITIZERS})
  endif()
endfunction()
