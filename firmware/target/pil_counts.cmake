# Instruction counts of a PIL trace (host_sim --pil: trace.csv, last column
# `instructions`, one row per step), for the PIL ctest drivers (include()).
#
#   pil_trace_counts(<trace> <out>)              the counts, step 0 first
#   pil_require_constant_counts(<trace> <first>) FAIL unless every step from <first> on takes
#                                                the same count, and (first > 0) each step before
#                                                <first> another one: exactly the steps excluded
#                                                differ. Prints pil_constant_instructions.
include_guard(GLOBAL)

function(pil_trace_counts trace out)
  file(STRINGS "${trace}" lines)
  list(POP_FRONT lines header)
  if(NOT header MATCHES ",instructions$")
    message(FATAL_ERROR "FAIL: ${trace} has no instructions column")
  endif()
  list(TRANSFORM lines REPLACE "^.*," "")
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

function(pil_require_constant_counts trace first)
  pil_trace_counts("${trace}" counts)
  list(LENGTH counts steps)
  if(NOT first LESS steps)
    message(FATAL_ERROR "FAIL: ${trace} has ${steps} steps, none from step ${first} on")
  endif()
  list(SUBLIST counts ${first} -1 claimed)
  set(distinct ${claimed})
  list(REMOVE_DUPLICATES distinct)
  list(LENGTH distinct distinct_count)
  math(EXPR last "${steps} - 1")
  if(NOT distinct_count EQUAL 1)
    list(SORT distinct COMPARE NATURAL)
    message(FATAL_ERROR "FAIL: the instruction counts of steps ${first}..${last} are not all the same "
                        "(${distinct_count} distinct: ${distinct})")
  endif()
  if(first GREATER 0)
    list(SUBLIST counts 0 ${first} excluded)
    list(FIND excluded "${distinct}" same)
    if(NOT same EQUAL -1)
      message(FATAL_ERROR "FAIL: a step before ${first} takes the count of the later steps (${distinct}): "
                          "the steps excluded are not the ones that differ")
    endif()
    string(REPLACE ";" ", " excluded "${excluded}")
    set(note ", steps before: ${excluded}")
  endif()
  message("pil_constant_instructions = ${distinct} (steps ${first}..${last}${note})")
endfunction()
