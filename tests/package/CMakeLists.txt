# The Debian package (host/deploy, docs/deploy.md): cpack, then dpkg-deb and systemd-analyze on what it made.
add_test(NAME package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package PROPERTIES LABELS package TIMEOUT 300)
