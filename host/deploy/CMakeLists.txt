# The Debian package for the onboard computer (docs/deploy.md): `cpack` in a build folder writes
# leash_<version>_<arch>.deb. Read last in host/, so every program target of the tree exists when it is asked for.
#
# The runtime: the target leash_runtime (host/runtime), its webcam module and its default config
# host/runtime/config/robot.yaml. In a tree without that target, the package holds the rest (the device emulator,
# the telemetry tool and the CAN bring-up), and neither leash@.service nor
# /etc/leash/robot.yaml, so it never ships a unit for a missing program. The package test (tests/package) reads the same choice from leash-package-expected.txt.

# Programs for the robot: the runtime, and the tools one uses next to it.
set(LEASH_PACKAGE_PROGRAMS leash_can_emulator leash_telemetry_tool)
set(LEASH_RUNTIME_DEFAULT_CONFIG "${LEASH_SOURCE_ROOT}/host/runtime/config/robot.yaml" CACHE FILEPATH
  "leash_runtime's default config, installed as the conffile /etc/leash/robot.yaml")
set(LEASH_PACKAGE_HAS_RUNTIME OFF)
set(LEASH_PACKAGE_MODULES)
if(TARGET leash_runtime)
  set(LEASH_PACKAGE_HAS_RUNTIME ON)
  # leash_telemetry_bridge: the runtime's DDS process, which it starts from beside itself.
  list(PREPEND LEASH_PACKAGE_PROGRAMS leash_runtime leash_telemetry_bridge)
  # The webcam module the runtime dlopen()s through its RUNPATH, $ORIGIN/../lib/leash (host/runtime/CMakeLists.txt).
  set(LEASH_PACKAGE_MODULES leash_v4l2_camera)
endif()

# `cmake --build <dir> --target leash_onboard` builds everything the package installs (the arm64 test uses it too).
add_custom_target(leash_onboard DEPENDS ${LEASH_PACKAGE_PROGRAMS} ${LEASH_PACKAGE_MODULES})

# The package's file system: programs in /usr/bin, the rest at the absolute paths Debian 12 puts them.
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
install(TARGETS ${LEASH_PACKAGE_PROGRAMS} RUNTIME DESTINATION bin)
if(LEASH_PACKAGE_MODULES)
  # Not executable: Debian's rule for shared libraries.
  install(TARGETS ${LEASH_PACKAGE_MODULES} LIBRARY DESTINATION lib/leash
    PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
endif()
install(PROGRAMS can/leash-can-link DESTINATION libexec/leash)
install(FILES systemd/leash-can@.service DESTINATION /lib/systemd/system)
install(FILES debian/leash.sysusers DESTINATION /usr/lib/sysusers.d RENAME leash.conf)
install(FILES ${LEASH_SOURCE_ROOT}/docs/deploy.md DESTINATION share/doc/leash)
set(leash_conffiles /etc/leash/can.conf)
install(FILES can/can.conf DESTINATION /etc/leash)
if(LEASH_PACKAGE_HAS_RUNTIME)
  install(FILES systemd/leash@.service DESTINATION /lib/systemd/system)
  install(FILES ${LEASH_RUNTIME_DEFAULT_CONFIG} DESTINATION /etc/leash RENAME robot.yaml)
  list(APPEND leash_conffiles /etc/leash/robot.yaml)
endif()

# Files under /etc are the operator's: dpkg keeps their edits on upgrade (conffiles).
list(JOIN leash_conffiles "\n" leash_conffiles_text)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles "${leash_conffiles_text}\n")
foreach(script postinst prerm postrm)
  configure_file(debian/${script} ${CMAKE_CURRENT_BINARY_DIR}/debian/${script} COPYONLY)
endforeach()

# What the package test expects, from the same lists (one "kind value" a line).
set(expected "has_runtime ${LEASH_PACKAGE_HAS_RUNTIME}\n")
if(CMAKE_CROSSCOMPILING)
  # And how to run its programs here (qemu-user, the toolchain file's emulator).
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
  string(APPEND expected "architecture arm64\nemulator ${emulator}\n")
endif()
foreach(program IN LISTS LEASH_PACKAGE_PROGRAMS)
  string(APPEND expected "program $<TARGET_FILE_NAME:${program}>\n")
endforeach()
foreach(module IN LISTS LEASH_PACKAGE_MODULES)
  string(APPEND expected "module $<TARGET_FILE_NAME:${module}>\n")
endforeach()
foreach(conffile IN LISTS leash_conffiles)
  string(APPEND expected "conffile ${conffile}\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/leash-package-expected.txt CONTENT "${expected}")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME leash)
set(CPACK_PACKAGE_CONTACT "leash maintainers <leash@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
# The shared libraries' packages (libc6, libstdc++6, libddsc0debian, libyaml-cpp0.7, ...) from dpkg-shlibdeps; the
# rest by hand: ip for leash-can-link, systemd-sysusers for the user.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(CMAKE_CROSSCOMPILING)
  # The arm64 build (host/deploy/cross): an arm64 package, whose Depends dpkg-shlibdeps takes from the sysroot's
  # libraries and their DEBIAN/shlibs and DEBIAN/symbols; DEB_HOST_ARCH makes it use aarch64-linux-gnu-objdump.
  if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL aarch64)
    message(FATAL_ERROR "host/deploy: no Debian architecture known for ${CMAKE_SYSTEM_PROCESSOR}")
  endif()
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${LEASH_ARM64_LIBRARY_DIRS})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cpack-cross.cmake "set(ENV{DEB_HOST_ARCH} arm64)\n")
  set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_BINARY_DIR}/cpack-cross.cmake)
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "iproute2, systemd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "can-utils")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
  ${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles
  ${CMAKE_CURRENT_BINARY_DIR}/debian/postinst
  ${CMAKE_CURRENT_BINARY_DIR}/debian/prerm
  ${CMAKE_CURRENT_BINARY_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Stripped programs: RelWithDebInfo's debug info made the package 5.8 MB instead of 0.43 MB (before the runtime).
set(CPACK_STRIP_FILES ON)
include(CPack)
