# pide_config_variant(<out_var> <source.conf> <name> <key = value>...): writes
# ${CMAKE_CURRENT_BINARY_DIR}/<name>.conf, the configuration <source.conf> with
# each given key set to the given value (its line in the source, if any, is
# dropped), read again whenever the source changes (a configure dependency), and
# sets <out_var> to its path (rewritten only when its text changes, so a
# re-configure does not regenerate what depends on it). For builds that run
# one configuration of the repository in two variants, e.g. "history_sums =
# direct". A source that names a table file (a *_table key) is refused: its
# relative path would be read against the build folder.
function(pide_config_variant out_var source name)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
  file(READ ${source} text)
  set(text "\n${text}")
  if(text MATCHES "\n[ \t]*[A-Za-z_0-9]*_table[ \t]*=")
    message(FATAL_ERROR "pide_config_variant: ${source} names a table file; a variant in the build folder "
                        "would read it from there")
  endif()
  set(added "")
  foreach(line IN LISTS ARGN)
    string(REGEX MATCH "^[ \t]*([A-Za-z_0-9]+)[ \t]*=" key_match "${line}")
    if(NOT key_match)
      message(FATAL_ERROR "pide_config_variant: '${line}' is no 'key = value' line")
    endif()
    string(REGEX REPLACE "\n[ \t]*${CMAKE_MATCH_1}[ \t]*=[^\n]*" "" text "${text}")
    string(APPEND added "${line}\n")
  endforeach()
  string(SUBSTRING "${text}" 1 -1 text)
  set(path ${CMAKE_CURRENT_BINARY_DIR}/${name}.conf)
  file(WRITE ${path}.new "${text}\n# set by the build (pide_config_variant)\n${added}")
  file(COPY_FILE ${path}.new ${path} ONLY_IF_DIFFERENT)
  file(REMOVE ${path}.new)
  set(${out_var} ${path} PARENT_SCOPE)
endfunction()

# pide_generate_gains_variant(<target> <source.conf> <name> HEADER_NAME <header> SET <key = value>...):
# pide_generate_gains(<target>) on the variant pide_config_variant() writes as <name>.conf;
# sets <target>_HEADER as pide_generate_gains() does.
function(pide_generate_gains_variant target source name)
  cmake_parse_arguments(PARSE_ARGV 3 ARG "" "HEADER_NAME" "SET")
  if(NOT ARG_HEADER_NAME OR NOT ARG_SET OR ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pide_generate_gains_variant(${target}): HEADER_NAME <header> SET <key = value>... expected")
  endif()
  pide_config_variant(config ${source} ${name} ${ARG_SET})
  pide_generate_gains(${target} CONFIG ${config} HEADER_NAME ${ARG_HEADER_NAME})
  set(${target}_HEADER "${${target}_HEADER}" PARENT_SCOPE)
endfunction()
