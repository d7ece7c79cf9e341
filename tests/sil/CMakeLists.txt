# Software-in-the-loop tests on the Bullet virtual platform (ctest label sil).
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(bridge)
