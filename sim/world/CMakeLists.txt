# World files (YAML, docs/world-format.md): reading, writing, and generating a family of them from a seed; wall
# picture textures.
add_library(leash_sim_world STATIC world_file.cpp block_footprint.cpp textures.cpp world_writer.cpp
  world_generator.cpp)
target_include_directories(leash_sim_world PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_world PUBLIC leash_yaml_fields PRIVATE leash_host_memory_file leash_warnings)
# A seed must draw the same world with every compiler: no fused multiply-adds, which clang makes by default and GCC
# does not (in ISO C++ mode), and which round differently from a multiply and an add.
set_source_files_properties(world_generator.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
