# World files (YAML, docs/world-format.md) and wall picture textures.
add_library(leash_sim_world STATIC world_file.cpp block_footprint.cpp textures.cpp file_bytes.cpp)
target_include_directories(leash_sim_world PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_world PUBLIC leash_yaml_fields PRIVATE leash_warnings)
