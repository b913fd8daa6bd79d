# Per-target compile settings (no global flags).
#   pide_host_options(<target>)      host code (C++20 allowed): warnings, sanitizers
#   pide_firmware_options(<target>)  code that runs on the controller (C++17): strict warnings
#
# PIDE_SANITIZERS (cache, e.g. "address,undefined", set by the `sanitize`
# preset) instruments every host target; a finding aborts the test.
set(PIDE_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list for host targets")

function(pide_host_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  if(PIDE_SANITIZERS)
    target_compile_options(${target} PRIVATE
      -fsanitize=${PIDE_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${PIDE_SANITIZERS})
  endif()
endfunction()

function(pide_firmware_options target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Werror -Wconversion -Wshadow -Wdouble-promotion)
  if(PIDE_SANITIZERS AND NOT CMAKE_CROSSCOMPILING)
    target_compile_options(${target} PRIVATE
      -fsanitize=${PIDE_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${PIDE_SANITIZERS})
  endif()
endfunction()
