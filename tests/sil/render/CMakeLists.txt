# The camera: the ray-cast renderer against the pinhole model, the firmware's vision on its images, and the
# hal::Camera on top of it.
leash_add_test(test_sim_render LABEL sil
  SOURCES test_render_geometry.cpp test_render_noise.cpp test_render_vision.cpp test_sim_camera.cpp
  LIBRARIES leash_sim_render)

find_package(CLI11 REQUIRED)
add_executable(bench_camera_renderer bench_camera_renderer.cpp)
target_link_libraries(bench_camera_renderer PRIVATE leash_sim_render CLI11::CLI11 leash_warnings)
# The CLI11 false positive of hal/can/CMakeLists.txt (GCC 12 at -O2).
set_source_files_properties(bench_camera_renderer.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_include_directories(bench_camera_renderer PRIVATE ${LEASH_SOURCE_ROOT})
# A short run under ctest, label bench: it must run and print, its numbers are read, not asserted.
add_test(NAME bench_camera_renderer COMMAND bench_camera_renderer --renders 300)
set_tests_properties(bench_camera_renderer PROPERTIES LABELS bench)
