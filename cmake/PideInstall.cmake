# Install rules (PIDE_INSTALL, on for the top-level project), in three
# components. After a build, `cmake --install <build> --prefix <P>` writes all
# of them; `--component <name>` one:
#
#   firmware  <P>/include/pide/*.hpp                 the MCU headers (pide::firmware)
#             <P>/share/pide/boards/                 the Cortex-M template: start-up, linker script,
#                                                    pide_board.h, pide_board.cmake, the STM32F407 example
#             <P>/lib/cmake/pide/                    pideConfig.cmake, pideConfigVersion.cmake,
#                                                    pideFirmwareTargets.cmake, PideGenerateGains.cmake,
#                                                    arm-none-eabi-cortex-m4f.cmake
#             <P>/lib/pkgconfig/pide-firmware.pc     the firmware headers for pkg-config
#             <P>/share/doc/pide_backstepping/       README.md, CHANGELOG.md, LICENSE, docs/*.md, firmware.md
#   host      <P>/include/pide-host/pide/*.hpp       host-only headers (pide::firmware_host:
#                                                    pide::RuntimeController), apart from the MCU headers
#             <P>/lib/cmake/pide/pideHostTargets.cmake
#   tools     <P>/bin/gains_gen, <P>/bin/host_sim    (host builds)
#             <P>/share/pide/configs/                the paper's configurations (host_sim --paper's default)
#             <P>/lib/cmake/pide/pideToolsTargets.cmake
#
# (lib, bin, include, share as GNUInstallDirs names them). Every path inside is
# relative to the file that holds it, so the prefix can be moved as a whole.
# find_package(pide [COMPONENTS firmware host tools]) then gives the targets
# pide::firmware, pide::firmware_host, pide::gains_gen and pide::host_sim,
# pide_generate_gains() (which runs the installed tools) and pide_board_image().
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PIDE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/pide" CACHE STRING
    "Where pideConfig.cmake is installed (relative to the prefix)")
set(PIDE_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig" CACHE STRING
    "Where pide-firmware.pc is installed (relative to the prefix)")
set(PIDE_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/pide")
set(PIDE_INSTALL_HOST_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/pide-host")

# firmware
install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/include/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        COMPONENT firmware FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/boards/" DESTINATION "${PIDE_INSTALL_DATADIR}/boards"
        COMPONENT firmware PATTERN "CMakeLists.txt" EXCLUDE)
set_target_properties(pide_firmware PROPERTIES EXPORT_NAME firmware)
install(TARGETS pide_firmware EXPORT pideFirmwareTargets INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT pideFirmwareTargets NAMESPACE pide:: DESTINATION "${PIDE_INSTALL_CMAKEDIR}" COMPONENT firmware)

# host
install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/host/include/" DESTINATION "${PIDE_INSTALL_HOST_INCLUDEDIR}"
        COMPONENT host FILES_MATCHING PATTERN "*.hpp")
set_target_properties(pide_firmware_host PROPERTIES EXPORT_NAME firmware_host)
install(TARGETS pide_firmware_host EXPORT pideHostTargets INCLUDES DESTINATION "${PIDE_INSTALL_HOST_INCLUDEDIR}")
install(EXPORT pideHostTargets NAMESPACE pide:: DESTINATION "${PIDE_INSTALL_CMAKEDIR}" COMPONENT host)

# tools
set(pide_tools "")
foreach(tool IN ITEMS gains_gen host_sim)
  if(TARGET ${tool})
    list(APPEND pide_tools ${tool})
  endif()
endforeach()
if(pide_tools)
  install(TARGETS ${pide_tools} EXPORT pideToolsTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
          COMPONENT tools)
  install(EXPORT pideToolsTargets NAMESPACE pide:: DESTINATION "${PIDE_INSTALL_CMAKEDIR}" COMPONENT tools)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/configs/" DESTINATION "${PIDE_INSTALL_DATADIR}/configs"
          COMPONENT tools)
endif()

# The package files, in every component (each install has a usable pideConfig.cmake).
# Header-only firmware and host tools: one package serves a cross build too
# (ARCH_INDEPENDENT: no check of the pointer size).
set(PIDE_INSTALL_BOARDS_RELATIVE "${PIDE_INSTALL_DATADIR}/boards")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/pideConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/install/pideConfig.cmake" INSTALL_DESTINATION "${PIDE_INSTALL_CMAKEDIR}"
  PATH_VARS PIDE_INSTALL_BOARDS_RELATIVE)
# Below 1.0 a minor release may break the interface (SemVer 0.y): the same minor only.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(pide_version_compatibility SameMinorVersion)
else()
  set(pide_version_compatibility SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/install/pideConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY ${pide_version_compatibility} ARCH_INDEPENDENT)
foreach(component IN ITEMS firmware host tools)
  install(FILES
    "${PROJECT_BINARY_DIR}/install/pideConfig.cmake"
    "${PROJECT_BINARY_DIR}/install/pideConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/PideGenerateGains.cmake"
    DESTINATION "${PIDE_INSTALL_CMAKEDIR}" COMPONENT ${component})
endforeach()
install(FILES "${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi-cortex-m4f.cmake" DESTINATION "${PIDE_INSTALL_CMAKEDIR}"
        COMPONENT firmware)

# pkg-config: the prefix relative to the .pc file (${pcfiledir}).
if(IS_ABSOLUTE "${PIDE_INSTALL_PKGCONFIGDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(pide_pc_prefix "${CMAKE_INSTALL_PREFIX}")
  set(pide_pc_includedir "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH pide_pc_prefix "/prefix/${PIDE_INSTALL_PKGCONFIGDIR}" "/prefix")
  string(REGEX REPLACE "/$" "" pide_pc_prefix "${pide_pc_prefix}")
  set(pide_pc_prefix "\${pcfiledir}/${pide_pc_prefix}")
  set(pide_pc_includedir "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file("${PROJECT_SOURCE_DIR}/cmake/pide-firmware.pc.in" "${PROJECT_BINARY_DIR}/install/pide-firmware.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/install/pide-firmware.pc" DESTINATION "${PIDE_INSTALL_PKGCONFIGDIR}"
        COMPONENT firmware)

# Documentation.
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
        DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT firmware)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION "${CMAKE_INSTALL_DOCDIR}/docs" COMPONENT firmware
        FILES_MATCHING PATTERN "*.md")
install(FILES "${PROJECT_SOURCE_DIR}/firmware/README.md" DESTINATION "${CMAKE_INSTALL_DOCDIR}/firmware"
        COMPONENT firmware)
