# find_package(pide REQUIRED COMPONENTS ...) against a (partial) installed
# prefix: configure only. -DCMAKE_PREFIX_PATH=<prefix> -DREQUESTED=<component list>
cmake_minimum_required(VERSION 3.25)
project(pide_components LANGUAGES NONE)
find_package(pide 0.2 REQUIRED COMPONENTS ${REQUESTED})
message(STATUS "pide components: firmware ${pide_firmware_FOUND}, host ${pide_host_FOUND}, tools ${pide_tools_FOUND}")
