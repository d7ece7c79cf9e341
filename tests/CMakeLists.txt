find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(leash_catch_main STATIC support/catch_main.cpp)
target_link_libraries(leash_catch_main PUBLIC Catch2::Catch2)

# leash_add_test(<name> LABEL <unit|sil|bench|dds> SOURCES <files...> [LIBRARIES <targets...>])
# One Catch2 executable; every TEST_CASE becomes a ctest test carrying the label. Tests that need SocketCAN
# use leash_add_vcan_test (below) instead.
function(leash_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE leash_catch_main leash_warnings ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${LEASH_SOURCE_ROOT})
  # --warn NoTests: a test whose name ctest mangles (a ';' or '[' in it) must fail, not pass having run nothing.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS ${ARG_LABEL})
endfunction()

# The tests the tsan and asan presets build and run (docs/testing.md): the threads that share memory without a
# lock (SpscQueue, LatestValue), the loop watchdog's thread, and the DDS publisher's thread against a subscriber
# process. The presets' test filter names the same executables.
add_custom_target(leash_sanitized_tests)

# The PyPI packages of the tests (cantools, Eclipse's cyclonedds binding; pinned in scripts/requirements-python.txt)
# live in the venv scripts/setup.sh makes under build/.
set(LEASH_VENV_PYTHON "${LEASH_SOURCE_ROOT}/build/venv/bin/python" CACHE FILEPATH "The tests' Python venv")

# leash_add_vcan_test(<name> SOURCES <files...> [LIBRARIES <targets...>])
# leash_add_vcan_test(<name> SCRIPT <file>)
# A test that needs SocketCAN: a Catch2 executable, or a /bin/sh script, run inside the vcan VM where vcan0 and
# vcan1 exist (docs/vcan.md). It is not a ctest test of its own: every vcan test joins one VM boot, the single
# ctest test "vcan" (label vcan) that leash_add_vcan_boot adds once all folders are read.
function(leash_add_vcan_test name)
  cmake_parse_arguments(ARG "" "SCRIPT" "SOURCES;LIBRARIES" ${ARGN})
  if(ARG_SCRIPT)
    set_property(GLOBAL APPEND PROPERTY LEASH_VCAN_TEST_ARGUMENTS
      --test ${name}=${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SCRIPT})
  else()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE leash_catch_main leash_warnings ${ARG_LIBRARIES})
    target_include_directories(${name} PRIVATE ${LEASH_SOURCE_ROOT})
    set_property(GLOBAL APPEND PROPERTY LEASH_VCAN_TEST_ARGUMENTS --catch2-test ${name}=$<TARGET_FILE:${name}>)
  endif()
endfunction()

# leash_add_vcan_program(<target>)
# Puts an executable of the build on the vcan guest's PATH (/usr/bin), for vcan tests to start, e.g. the emulator.
function(leash_add_vcan_program target)
  set_property(GLOBAL APPEND PROPERTY LEASH_VCAN_TEST_ARGUMENTS --program ${target}=$<TARGET_FILE:${target}>)
endfunction()

# leash_add_vcan_data(<name> <file> FIXTURE <fixture>)
# Puts a file made on the host into the guest at /leash/data/<name>; the ctest fixture that makes it runs first.
function(leash_add_vcan_data name file)
  cmake_parse_arguments(ARG "" "FIXTURE" "" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY LEASH_VCAN_TEST_ARGUMENTS --data ${name}=${file})
  set_property(GLOBAL APPEND PROPERTY LEASH_VCAN_FIXTURES ${ARG_FIXTURE})
endfunction()

# The one boot that runs every registered vcan test. The kernel package is cached in vcan-cache (downloaded on the
# first run only); vcan-work holds the last run's initramfs and console.log. The timeout covers a first download
# (the harness caps it at 600 s) and the boot (capped at 180 s).
function(leash_add_vcan_boot)
  get_property(tests GLOBAL PROPERTY LEASH_VCAN_TEST_ARGUMENTS)
  add_test(NAME vcan COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vcan/vm/run_vcan_vm.py
    --cache-dir ${CMAKE_BINARY_DIR}/vcan-cache --work-dir ${CMAKE_BINARY_DIR}/vcan-work --can-utils ${tests})
  set_tests_properties(vcan PROPERTIES LABELS vcan TIMEOUT 900)
  get_property(fixtures GLOBAL PROPERTY LEASH_VCAN_FIXTURES)
  if(fixtures)
    list(REMOVE_DUPLICATES fixtures)
    set_tests_properties(vcan PROPERTIES FIXTURES_REQUIRED "${fixtures}")
  endif()
endfunction()

add_subdirectory(unit)
add_subdirectory(scenario)
add_subdirectory(sil)
add_subdirectory(bench)
add_subdirectory(dds)
add_subdirectory(vcan)
add_subdirectory(package)
add_dependencies(leash_sanitized_tests test_telemetry test_loop_watchdog test_dds_telemetry leash_telemetry_tool)
# The arm64 build is made from the native build's tests; in build/arm64 itself it would build itself again.
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(cross)
endif()
leash_add_vcan_boot()

# The libFuzzer targets of tests/fuzz, 5 s each (16 targets, about 95 s of fuzzing): run_fuzz.sh builds them with
# clang in build/fuzz (the fuzz preset), so this build's compiler does not matter. The timeout also covers a first
# build from scratch (about 30 s on 2 cores). docs/can/fuzzing.md.
add_test(NAME fuzz COMMAND ${LEASH_SOURCE_ROOT}/tests/fuzz/run_fuzz.sh 5)
set_tests_properties(fuzz PROPERTIES LABELS fuzz TIMEOUT 400)

# The threaded tests (leash_sanitized_tests above) under ThreadSanitizer and under AddressSanitizer with UBSan, each
# in a build of its own (build/tsan, build/asan; about 2 and 3 minutes from scratch on 2 cores, then seconds).
# Not from inside those builds, which would start themselves again.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  foreach(sanitizer tsan asan)
    add_test(NAME ${sanitizer} COMMAND ${LEASH_SOURCE_ROOT}/tests/sanitizers/run_sanitized.sh ${sanitizer})
    set_tests_properties(${sanitizer} PROPERTIES LABELS sanitize TIMEOUT 1500)
  endforeach()
endif()
