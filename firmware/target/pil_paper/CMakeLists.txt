# The PIL images of the paper page's section "On the target" (host_sim --paper
# --pil-images), a cross project of their own: the host build configures it with
# the Cortex-M4F toolchain file (host_sim/cli/CMakeLists.txt) and gives it its
# gains_gen (PIDE_GAINS_GEN_EXECUTABLE). Images: pide_paper_case_i_pil.elf,
# pide_paper_case_i_outlet_pil.elf in the build folder.
cmake_minimum_required(VERSION 3.25)
project(pide_paper_pil LANGUAGES C CXX)
get_filename_component(pide_root "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH "${pide_root}/cmake")
include(PideWarnings)
include(PideGenerateGains)
pide_generate_gains(pide_paper_case_i CONFIG "${pide_root}/configs/paper_case_i.conf" PIL)
pide_generate_gains(pide_paper_case_i_outlet CONFIG "${pide_root}/configs/paper_case_i_outlet.conf" PIL)
