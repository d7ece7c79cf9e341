# The onboard runtime's safety: the supervisor's state table and the control loop's watchdog (issue 6).
find_package(Threads REQUIRED)
add_library(leash_runtime_safety STATIC safety_supervisor.cpp loop_watchdog.cpp)
target_include_directories(leash_runtime_safety PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_runtime_safety PUBLIC Threads::Threads PRIVATE leash_warnings)
