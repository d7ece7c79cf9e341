# The strict YAML field reader (unknown keys, duplicates, types and ranges named with their line): the runtime's
# config file and the simulator's world files read through it.
# Its own find_package: imported targets are seen only below the folder that found them (sim/ does too). Without
# it, yaml-cpp here is a bare -lyaml-cpp, which happens to link natively and fails in the arm64 build.
find_package(yaml-cpp REQUIRED)
add_library(leash_yaml_fields STATIC yaml_fields.cpp)
target_include_directories(leash_yaml_fields PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_yaml_fields PUBLIC yaml-cpp PRIVATE leash_warnings)

# The model description as text (--model on leash_sil, controller.model in the runtime's config).
add_library(leash_model_text STATIC model_description_text.cpp)
target_include_directories(leash_model_text PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_model_text PUBLIC leash_firmware PRIVATE leash_warnings)
