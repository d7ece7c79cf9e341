leash_add_test(test_sil_scenarios LABEL sil SOURCES test_sil_scenarios.cpp LIBRARIES leash_sim_report leash_sim_world leash_model_text)
target_compile_definitions(test_sil_scenarios PRIVATE LEASH_WORLDS_DIR="${LEASH_SOURCE_ROOT}/sim/worlds")

# The command line names the field and the line of a bad world file, and refuses to run.
add_test(NAME leash_sil_rejects_a_bad_world
  COMMAND leash_sil --world ${CMAKE_CURRENT_SOURCE_DIR}/bad_world.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/bad-world-run)
set_tests_properties(leash_sil_rejects_a_bad_world PROPERTIES LABELS sil
  PASS_REGULAR_EXPRESSION "bad_world.yaml:[0-9]+: blocks\\[1\\]")

leash_add_test(test_sil_place_cells LABEL sil SOURCES test_sil_place_cells.cpp LIBRARIES leash_sim_report leash_sim_world)
target_compile_definitions(test_sil_place_cells PRIVATE LEASH_WORLDS_DIR="${LEASH_SOURCE_ROOT}/sim/worlds")

# leash_sil through the program: --save-memory and --load-memory (sim/apps/sil_memory.hpp), the sensor options.
find_package(nlohmann_json 3 REQUIRED)
leash_add_test(test_sil_program LABEL sil SOURCES test_sil_program.cpp
  LIBRARIES leash_host_memory_file nlohmann_json::nlohmann_json)
target_compile_definitions(test_sil_program PRIVATE LEASH_SIL_EXE="$<TARGET_FILE:leash_sil>"
  LEASH_WORLDS_DIR="${LEASH_SOURCE_ROOT}/sim/worlds")
add_dependencies(test_sil_program leash_sil)

leash_add_test(test_round_statistics LABEL sil SOURCES test_round_statistics.cpp LIBRARIES leash_sim_report)
