add_executable(leash_scripted_teach scripted_teach_main.cpp)
target_link_libraries(leash_scripted_teach PRIVATE leash_sim_scripted leash_warnings)

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(leash_sil sil_main.cpp sil_telemetry.cpp)
target_link_libraries(leash_sil PRIVATE leash_sim_report leash_telemetry CLI11::CLI11 leash_warnings)

# World files drawn from seeds (sim/world/world_generator.hpp): leash_world_gen --seed N --out FILE.
add_executable(leash_world_gen world_gen_main.cpp)
target_link_libraries(leash_world_gen PRIVATE leash_sim_world CLI11::CLI11 leash_warnings)
# The CLI11 false positive of hal/can/CMakeLists.txt (CLI::detail::split inlined into main, GCC 12 at -O2).
set_source_files_properties(world_gen_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
