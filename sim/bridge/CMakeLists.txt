# The CAN bridge (docs/can/bridge.md): the Bullet robot's devices on a CAN bus, for leash_runtime (devices: can,
# camera.source: shared_frame) to drive.

# sim/worlds/fig4.yaml compiled in (builtin_world.hpp says why); re-generated when the file changes.
file(READ ${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml LEASH_FIG4_YAML)
configure_file(builtin_world.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_world.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml)

add_library(leash_sim_bridge_lib STATIC can_bridge.cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_world.cpp)
target_include_directories(leash_sim_bridge_lib PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_bridge_lib
  PUBLIC leash_sim_runner leash_can_emulator_devices leash_hal_linux leash_sim_world PRIVATE leash_warnings)

find_package(CLI11 REQUIRED)
add_executable(leash_sim_bridge bridge_main.cpp)
target_link_libraries(leash_sim_bridge PRIVATE leash_sim_bridge_lib CLI11::CLI11 leash_warnings)
# The CLI11 false positive of hal/can/CMakeLists.txt (CLI::detail::split inlined into main, GCC 12 at -O2).
set_source_files_properties(bridge_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
