# The virtual platform.
#   geometry/  ground-truth poses;  teacher/  tasks and the teacher who knows them
#   scripted/  synthetic landmark world and scripted scenarios (no physics, no images)
#   world/     world files (YAML), wall textures
#   physics/   the Bullet world: static scene, robot body
#   render/    the camera's ray-cast renderer
#   runner/    the lockstep simulation and the SIL scenarios
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake carries relative paths; its pkg-config file is right (single precision).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(yaml-cpp REQUIRED)

# Ground-truth geometry, tasks and the teacher that knows them: shared by the scripted and the Bullet platforms.
add_library(leash_sim_teacher STATIC
  geometry/pose.cpp teacher/circuit_task.cpp teacher/heading_teacher.cpp teacher/pick_and_place_task.cpp
  teacher/route_follower.cpp teacher/block_detour.cpp teacher/guidance.cpp)
target_include_directories(leash_sim_teacher PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_teacher PUBLIC leash_firmware leash_sim_world PRIVATE leash_warnings)

add_library(leash_sim_scripted STATIC scripted/landmark_world.cpp)
target_include_directories(leash_sim_scripted PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_scripted PUBLIC leash_sim_teacher PRIVATE leash_warnings)

add_subdirectory(world)

add_library(leash_sim_physics STATIC physics/bullet_scene.cpp physics/robot_body.cpp physics/sim_physics.cpp)
target_include_directories(leash_sim_physics PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_physics PUBLIC PkgConfig::BULLET leash_sim_world PRIVATE leash_warnings)

# Every hal/ device but the camera, implemented on the physics (sim/devices/).
add_library(leash_sim_devices STATIC
  devices/sim_wheel_motors.cpp devices/sim_compass.cpp devices/sim_ultrasonic.cpp
  devices/sim_pan_servo.cpp devices/sim_gripper.cpp)
target_include_directories(leash_sim_devices PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_devices PUBLIC leash_sim_physics leash_hal PRIVATE leash_warnings)

# The camera: the ray-cast renderer (render/) and the hal::Camera on it (devices/sim_camera), which needs the
# renderer and nothing of the other devices; its noise table is drawn with world/gaussian_noise.hpp.
add_library(leash_sim_render STATIC render/camera_renderer.cpp render/mipmapped_texture.cpp render/wall_coordinates.cpp render/pixel_noise.cpp
  devices/sim_camera.cpp)
target_include_directories(leash_sim_render PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_render PUBLIC leash_sim_physics leash_sim_world leash_sim_devices leash_hal
  PRIVATE leash_warnings)

# The lockstep runner: physics, devices and the controller stepped in turn, and the SIL scenarios on it.
add_library(leash_sim_runner STATIC
  runner/sim_robot.cpp runner/simulation.cpp runner/sil_scenario.cpp runner/step_trace.cpp runner/excursion.cpp)
target_include_directories(leash_sim_runner PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_runner PUBLIC leash_sim_render leash_sim_devices leash_sim_teacher PRIVATE leash_warnings)

# Measurements on a taught network (basins, place fields) and the files a SIL run writes.
find_package(nlohmann_json 3 REQUIRED)
add_library(leash_sim_report STATIC runner/probes.cpp runner/round_statistics.cpp runner/run_report.cpp)
target_include_directories(leash_sim_report PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_sim_report PUBLIC leash_sim_runner nlohmann_json::nlohmann_json PRIVATE leash_warnings)

add_subdirectory(apps)
add_subdirectory(bridge)
