# cmake -DHOST_SIM=... -DCONFIGS=DIR -DOUT=DIR -DCHECK_PAGE=page_check.html -P browser_check.cmake
# Writes the paper page with the coarse configurations into OUT and checks it in
# headless Chromium (page_check.html: images load, SVGs parse, no overlapping or
# clipped text, no horizontal scrolling, links resolve). Prints "skipped" and
# passes as skipped (SKIP_REGULAR_EXPRESSION) when no chromium is installed.
find_program(CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT CHROMIUM)
  message("browser check: no chromium found, skipped")
  return()
endif()
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${HOST_SIM}" --paper --configs "${CONFIGS}" --out "${OUT}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "host_sim --paper exited ${code}\n${out}\n${err}")
endif()
execute_process(COMMAND "${CHROMIUM}" --headless --no-sandbox --disable-gpu --disable-background-networking
                        --disable-component-update --disable-sync --no-first-run --user-data-dir=${OUT}/browser-profile
                        --allow-file-access-from-files --virtual-time-budget=120000 --dump-dom
                        "file://${CHECK_PAGE}?page=file://${OUT}/index.html"
                RESULT_VARIABLE code OUTPUT_VARIABLE dom ERROR_VARIABLE err TIMEOUT 300)
file(REMOVE_RECURSE "${OUT}/browser-profile")
if(NOT dom MATCHES "<pre id=\"report\">([^<]*)</pre>")
  message(FATAL_ERROR "the browser wrote no report (exit ${code})\n${err}")
endif()
set(report "${CMAKE_MATCH_1}")
message("${report}")
if(NOT report MATCHES "^page check: ok")
  message(FATAL_ERROR "the page has problems")
endif()
