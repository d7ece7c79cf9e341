find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(leash_catch_main STATIC support/catch_main.cpp)
target_link_libraries(leash_catch_main PUBLIC Catch2::Catch2)

# leash_add_test(<name> LABEL <unit|sil|vcan|bench> SOURCES <files...> [LIBRARIES <targets...>])
# One Catch2 executable; every TEST_CASE becomes a ctest test carrying the label.
function(leash_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE leash_catch_main leash_warnings ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${LEASH_SOURCE_ROOT})
  # --warn NoTests: a test whose name ctest mangles (a ';' or '[' in it) must fail, not pass having run nothing.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS ${ARG_LABEL})
endfunction()

# The PyPI packages of the tests (cantools; pinned in scripts/requirements-python.txt) live in the venv
# scripts/setup.sh makes under build/.
set(LEASH_CAN_PYTHON "${LEASH_SOURCE_ROOT}/build/venv/bin/python" CACHE FILEPATH "Python with cantools")

add_subdirectory(unit)
add_subdirectory(scenario)
add_subdirectory(sil)
add_subdirectory(bench)
