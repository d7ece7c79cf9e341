# The virtual platform. scripted/: a synthetic landmark world, kinematic robot and scripted teacher for
# scripted-signal scenarios (no physics, no images).
add_library(leash_sim_scripted STATIC
  scripted/pose.cpp scripted/landmark_world.cpp scripted/circuit_task.cpp scripted/scripted_teacher.cpp)
target_include_directories(leash_sim_scripted PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_scripted PUBLIC leash_firmware PRIVATE leash_warnings)

add_subdirectory(apps)
