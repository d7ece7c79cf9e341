# Linux drivers of hal/ devices that are not on CAN. The bridge's camera frame file (shared_frame*): its writer is
# the CAN bridge (sim/bridge), its reader a hal::Camera of the controller side; no Bullet, so the runtime links it.
# And the loader of the V4L2 camera module (below), and a host gamepad (evdev: EvdevDecoder, EvdevGamepad), the
# runtime's local teaching joystick and leash_telemetry teach's pad; a device is read through Debian's libevdev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEVDEV REQUIRED IMPORTED_TARGET GLOBAL libevdev)
add_library(leash_hal_linux STATIC shared_frame.cpp shared_frame_camera.cpp v4l2_camera_module.cpp evdev_decoder.cpp
  evdev_gamepad.cpp)
target_include_directories(leash_hal_linux PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_hal_linux PUBLIC leash_hal leash_firmware ${CMAKE_DL_LIBS}
  PRIVATE PkgConfig::LIBEVDEV leash_warnings)

# The webcam through OpenCV's V4L2 capture, and the picture-to-GrayImage conversion it uses. Debian's split
# libopencv-{core,imgproc,videoio}-dev carry no CMake package (only libopencv-dev, with some 90 more packages,
# does), so the three libraries are found by name.
find_path(LEASH_OPENCV_INCLUDE_DIR opencv2/videoio.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc videoio)
  find_library(LEASH_OPENCV_${module} opencv_${module} REQUIRED)
endforeach()
# Header-only use of hal/ and firmware/ (the camera interfaces, GrayImage, CameraFrameLatch), so the module carries
# no copy of them; position-independent for the module.
add_library(leash_hal_v4l2 STATIC gray_conversion.cpp v4l2_camera.cpp)
set_target_properties(leash_hal_v4l2 PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(leash_hal_v4l2 PUBLIC ${LEASH_SOURCE_ROOT})
target_include_directories(leash_hal_v4l2 SYSTEM PUBLIC ${LEASH_OPENCV_INCLUDE_DIR})
target_link_libraries(leash_hal_v4l2
  PUBLIC ${LEASH_OPENCV_core} ${LEASH_OPENCV_imgproc} ${LEASH_OPENCV_videoio} Threads::Threads
  PRIVATE leash_warnings)

# libleash_v4l2_camera.so, which leash_runtime loads when its config names a webcam (v4l2_camera_module.hpp).
add_library(leash_v4l2_camera MODULE v4l2_camera_factory.cpp)
set_target_properties(leash_v4l2_camera PROPERTIES PREFIX "lib" OUTPUT_NAME leash_v4l2_camera
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(leash_v4l2_camera PRIVATE leash_hal_v4l2 leash_warnings)
