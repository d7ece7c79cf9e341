find_package(CLI11 REQUIRED)
add_executable(leash_scripted_teach scripted_teach_main.cpp)
target_link_libraries(leash_scripted_teach PRIVATE leash_sim_scripted CLI11::CLI11 leash_warnings)
find_package(nlohmann_json 3 REQUIRED)
# leash_sil's memory files, in the runtime's format (sil_memory.hpp): a library, for the SIL tests too.
add_library(leash_sil_memory STATIC sil_memory.cpp)
target_include_directories(leash_sil_memory PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sil_memory PUBLIC leash_sim_runner leash_host_memory_file CLI11::CLI11 PRIVATE leash_warnings)
add_executable(leash_sil sil_main.cpp sil_telemetry.cpp)
target_link_libraries(leash_sil PRIVATE leash_sim_report leash_sil_memory leash_telemetry leash_model_text CLI11::CLI11
                                leash_warnings)
# --telemetry's DDS process (sim/apps/sil_telemetry.hpp): the build tree's.
target_compile_definitions(leash_sil PRIVATE LEASH_TELEMETRY_BRIDGE="$<TARGET_FILE:leash_telemetry_bridge>")
add_dependencies(leash_sil leash_telemetry_bridge)

# World files drawn from seeds (sim/world/world_generator.hpp): leash_world_gen --seed N --out FILE.
add_executable(leash_world_gen world_gen_main.cpp)
target_link_libraries(leash_world_gen PRIVATE leash_sim_world CLI11::CLI11 leash_warnings)
# The CLI11 false positive of hal/can/CMakeLists.txt (CLI::detail::split inlined into main, GCC 12 at -O2).
set_source_files_properties(world_gen_main.cpp scripted_teach_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
