leash_add_test(test_world LABEL unit
  SOURCES test_world_file.cpp test_world_file_rejections.cpp test_block_footprint.cpp test_textures.cpp
          test_random_streams.cpp
  LIBRARIES leash_sim_world)
# The default world is read where it lives in the source tree.
target_compile_definitions(test_world PRIVATE LEASH_WORLDS_DIR="${LEASH_SOURCE_ROOT}/sim/worlds")

# The generated world family and the world writer (sim/world/world_generator.hpp, sim/world/world_writer.hpp).
leash_add_test(test_world_generator LABEL unit SOURCES test_world_generator.cpp LIBRARIES leash_sim_world)
# leash_world_gen's command line, run as a program: a malformed argument exits 2 with a line naming the problem.
add_test(NAME test_world_gen_cli COMMAND /usr/bin/python3 -m unittest -v test_world_gen_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_world_gen_cli PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;LEASH_WORLD_GEN=$<TARGET_FILE:leash_world_gen>")
