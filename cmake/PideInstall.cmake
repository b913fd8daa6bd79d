# Install rules (PIDE_INSTALL, on for the top-level project). After a build,
# `cmake --install <build> --prefix <P>` writes
#
#   <P>/include/pide/*.hpp                the headers of pide::firmware and pide::firmware_host
#   <P>/bin/gains_gen, <P>/bin/host_sim   (host builds)
#   <P>/lib/cmake/pide/                   pideConfig.cmake, pideConfigVersion.cmake, pideTargets*.cmake,
#                                         PideGenerateGains.cmake, arm-none-eabi-cortex-m4f.cmake
#   <P>/lib/pkgconfig/pide-firmware.pc    the firmware headers for pkg-config
#   <P>/share/doc/pide_backstepping/LICENSE
#
# (lib, bin and include as GNUInstallDirs names them). Every path inside is
# relative to the file that holds it, so the prefix can be moved as a whole.
# find_package(pide) then gives the targets pide::firmware,
# pide::firmware_host, pide::gains_gen and pide::host_sim, and
# pide_generate_gains(), which runs the installed tools.
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PIDE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/pide" CACHE STRING
    "Where pideConfig.cmake is installed (relative to the prefix)")
set(PIDE_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig" CACHE STRING
    "Where pide-firmware.pc is installed (relative to the prefix)")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/include/" "${PROJECT_SOURCE_DIR}/firmware/host/include/"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" FILES_MATCHING PATTERN "*.hpp")

set_target_properties(pide_firmware PROPERTIES EXPORT_NAME firmware)
set_target_properties(pide_firmware_host PROPERTIES EXPORT_NAME firmware_host)
install(TARGETS pide_firmware pide_firmware_host EXPORT pideTargets
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
foreach(tool IN ITEMS gains_gen host_sim)
  if(TARGET ${tool})
    install(TARGETS ${tool} EXPORT pideTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif()
endforeach()
install(EXPORT pideTargets NAMESPACE pide:: DESTINATION "${PIDE_INSTALL_CMAKEDIR}")

# Header-only firmware and host tools: one package serves a cross build too
# (ARCH_INDEPENDENT: no check of the pointer size).
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/pideConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/install/pideConfig.cmake" INSTALL_DESTINATION "${PIDE_INSTALL_CMAKEDIR}")
# Below 1.0 a minor release may break the interface (SemVer 0.y): the same minor only.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(pide_version_compatibility SameMinorVersion)
else()
  set(pide_version_compatibility SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/install/pideConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY ${pide_version_compatibility} ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/install/pideConfig.cmake"
  "${PROJECT_BINARY_DIR}/install/pideConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/PideGenerateGains.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi-cortex-m4f.cmake"
  DESTINATION "${PIDE_INSTALL_CMAKEDIR}")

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
install(FILES "${PROJECT_BINARY_DIR}/install/pide-firmware.pc" DESTINATION "${PIDE_INSTALL_PKGCONFIGDIR}")
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
