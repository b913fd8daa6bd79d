# The output stage of gains_gen, in two libraries:
#   pide::gains_text  number format, atomic files and journaled output sets with
#                     their scratch files, interrupt cleanup and kill hook (no
#                     dependencies; the configuration's messages and host_sim's
#                     outputs use them)
#   pide::gains_emit  the header, C interface, CSV and JSON writers and the configuration digest
add_library(pide_gains_text STATIC
  src/atomic_file.cpp
  src/commit_journal.cpp
  src/file_sync.cpp
  src/interrupt_cleanup.cpp
  src/number_format.cpp
  src/output_steps.cpp
  src/scratch_files.cpp)
add_library(pide::gains_text ALIAS pide_gains_text)
target_include_directories(pide_gains_text PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_gains_text PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(pide_gains_text PUBLIC Threads::Threads)
pide_host_options(pide_gains_text)

add_library(pide_gains_emit STATIC
  src/c_api_writer.cpp
  src/csv_writer.cpp
  src/digest.cpp
  src/header_writer.cpp
  src/report_writer.cpp)
add_library(pide::gains_emit ALIAS pide_gains_emit)
target_include_directories(pide_gains_emit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_gains_emit PUBLIC cxx_std_20)
target_link_libraries(pide_gains_emit PUBLIC pide::gains_pipeline pide::gains_text PRIVATE pide::project_version)
pide_host_options(pide_gains_emit)
