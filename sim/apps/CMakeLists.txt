add_executable(leash_scripted_teach scripted_teach_main.cpp)
target_link_libraries(leash_scripted_teach PRIVATE leash_sim_scripted leash_warnings)

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(leash_sil sil_main.cpp sil_telemetry.cpp)
target_link_libraries(leash_sil PRIVATE leash_sim_report leash_telemetry CLI11::CLI11 leash_warnings)
