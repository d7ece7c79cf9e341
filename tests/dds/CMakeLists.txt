# Telemetry over real Cyclone DDS on loopback (label dds): publisher here, subscriber in another process
# (leash_telemetry echo). Each test uses its own domain id (101-107) and host/telemetry/cyclonedds-loopback.xml.
find_package(nlohmann_json 3 REQUIRED)

# leash_add_python_dds_test(<name> <timeout_s> [PYTHON <interpreter>] [NAME=value...])
# A Python unittest module of this folder, run from here by Debian's python3 (or PYTHON), with the telemetry tool
# and the loopback config in its environment plus the NAME=value pairs.
function(leash_add_python_dds_test name timeout_s)
  cmake_parse_arguments(ARG "" "PYTHON" "" ${ARGN})
  if(NOT ARG_PYTHON)
    set(ARG_PYTHON /usr/bin/python3)
  endif()
  add_test(NAME ${name} COMMAND ${ARG_PYTHON} -m unittest -v ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  list(JOIN ARG_UNPARSED_ARGUMENTS ";" extra_environment)
  set_tests_properties(${name} PROPERTIES LABELS dds TIMEOUT ${timeout_s} ENVIRONMENT
    "LEASH_TELEMETRY_TOOL=$<TARGET_FILE:leash_telemetry_tool>;LEASH_DDS_LOOPBACK_CONFIG=${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml;${extra_environment}")
endfunction()
leash_add_test(test_dds_telemetry LABEL dds SOURCES test_dds_telemetry.cpp
  LIBRARIES leash_telemetry nlohmann_json::nlohmann_json)
add_dependencies(test_dds_telemetry leash_telemetry_tool)
target_compile_definitions(test_dds_telemetry PRIVATE
  LEASH_TELEMETRY_TOOL="$<TARGET_FILE:leash_telemetry_tool>"
  LEASH_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}"
  LEASH_DDS_LOOPBACK_CONFIG="${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml")

# The DDS process and its supervisor (domain ids 126-127): restart, stop, refusals.
leash_add_test(test_telemetry_bridge LABEL dds SOURCES test_telemetry_bridge.cpp LIBRARIES leash_telemetry)
add_dependencies(test_telemetry_bridge leash_telemetry_bridge)
target_compile_definitions(test_telemetry_bridge PRIVATE
  LEASH_TELEMETRY_BRIDGE="$<TARGET_FILE:leash_telemetry_bridge>"
  LEASH_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}"
  LEASH_DDS_LOOPBACK_CONFIG="${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml")

leash_add_test(test_sil_telemetry LABEL dds SOURCES test_sil_telemetry.cpp LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(test_sil_telemetry leash_telemetry_tool leash_sil)
target_compile_definitions(test_sil_telemetry PRIVATE
  LEASH_TELEMETRY_TOOL="$<TARGET_FILE:leash_telemetry_tool>"
  LEASH_SIL="$<TARGET_FILE:leash_sil>"
  LEASH_WORLD="${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml"
  LEASH_SIL_OUT="${CMAKE_CURRENT_BINARY_DIR}/sil-telemetry-out"
  LEASH_DDS_LOOPBACK_CONFIG="${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml")

# Record then plot (domain id 120): leash_sil publishes, leash_telemetry records as MCAP and as JSON lines in two
# other processes, leash_plot draws from each recording; what it rebuilds must be what the run wrote to
# run-data.json. In the venv: PyPI's mcap reads the MCAP file as the independent check.
leash_add_python_dds_test(test_record_then_plot 300 PYTHON ${LEASH_VENV_PYTHON}
  "LEASH_SIL=$<TARGET_FILE:leash_sil>" "LEASH_PLOT=${LEASH_SOURCE_ROOT}/host/plots/leash_plot.py"
  "LEASH_WORLD=${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml")

# Remote teaching over DDS Security (domain ids 140-150): the robot's RemoteJoystick here, senders in other
# processes (leash_telemetry teach, and remote_joy_sender for scripted commands with or without credentials).
# Every test makes fresh credentials into the build folder with host/telemetry/security/make-credentials.sh.
add_executable(remote_joy_sender remote_joy_sender.cpp)
find_package(CLI11 REQUIRED)
target_link_libraries(remote_joy_sender PRIVATE leash_telemetry CLI11::CLI11 leash_warnings)
# The CLI11 false positive of hal/can/CMakeLists.txt (GCC 12 at -O2).
set_source_files_properties(remote_joy_sender.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
leash_add_test(test_remote_teaching LABEL dds SOURCES test_remote_teaching.cpp
  LIBRARIES leash_telemetry nlohmann_json::nlohmann_json)
add_dependencies(test_remote_teaching leash_telemetry_tool remote_joy_sender leash_telemetry_bridge)
target_compile_definitions(test_remote_teaching PRIVATE
  LEASH_TELEMETRY_TOOL="$<TARGET_FILE:leash_telemetry_tool>"
  LEASH_TELEMETRY_BRIDGE="$<TARGET_FILE:leash_telemetry_bridge>"
  LEASH_REMOTE_JOY_SENDER="$<TARGET_FILE:remote_joy_sender>"
  LEASH_MAKE_CREDENTIALS="${LEASH_SOURCE_ROOT}/host/telemetry/security/make-credentials.sh"
  LEASH_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/remote-teaching"
  LEASH_DDS_LOOPBACK_CONFIG="${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml")

# The onboard runtime publishes (domain id 121): leash_runtime on in-memory devices, leash_telemetry echo in
# another process.
leash_add_python_dds_test(test_runtime_telemetry 120 "LEASH_RUNTIME=$<TARGET_FILE:leash_runtime>")

# The runtime's DDS process killed twice mid-run, by SIGKILL and SIGSEGV (domain id 122): the loop keeps its period,
# the process is started again, telemetry resumes within 2 s, and the drop counts match the samples missing.
leash_add_python_dds_test(test_telemetry_process_restart 120 "LEASH_RUNTIME=$<TARGET_FILE:leash_runtime>")

# leash_runtime with joystick.source: remote (domain ids 151 telemetry, 152 remote teaching): the runtime as a
# subprocess on in-memory devices, remote_joy_sender steering it, leash_telemetry echo reading its stats.
leash_add_test(test_runtime_remote_teaching LABEL dds SOURCES test_runtime_remote_teaching.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(test_runtime_remote_teaching leash_runtime leash_telemetry_tool remote_joy_sender)
target_compile_definitions(test_runtime_remote_teaching PRIVATE
  LEASH_RUNTIME_EXE="$<TARGET_FILE:leash_runtime>"
  LEASH_TELEMETRY_TOOL="$<TARGET_FILE:leash_telemetry_tool>"
  LEASH_REMOTE_JOY_SENDER="$<TARGET_FILE:remote_joy_sender>"
  LEASH_MAKE_CREDENTIALS="${LEASH_SOURCE_ROOT}/host/telemetry/security/make-credentials.sh"
  LEASH_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/remote-teaching"
  LEASH_DDS_LOOPBACK_CONFIG="${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml")

# An independent DDS stack (domain ids 160-163): Eclipse's Python binding from PyPI, in the venv, with its own newer
# Cyclone, reads leash_sil's and leash_runtime's telemetry as a ROS 2 tool declares the types, and is not heard on
# remote teaching's secure domain without credentials.
leash_add_python_dds_test(test_independent_peer 240 PYTHON ${LEASH_VENV_PYTHON}
  "LEASH_SIL=$<TARGET_FILE:leash_sil>" "LEASH_RUNTIME=$<TARGET_FILE:leash_runtime>"
  "LEASH_WORLD=${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml"
  "LEASH_MAKE_CREDENTIALS=${LEASH_SOURCE_ROOT}/host/telemetry/security/make-credentials.sh")
