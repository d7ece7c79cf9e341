leash_add_test(test_world LABEL unit
  SOURCES test_world_file.cpp test_world_file_rejections.cpp test_block_footprint.cpp test_textures.cpp
  LIBRARIES leash_sim_world)
# The default world is read where it lives in the source tree.
target_compile_definitions(test_world PRIVATE LEASH_WORLDS_DIR="${LEASH_SOURCE_ROOT}/sim/worlds")
