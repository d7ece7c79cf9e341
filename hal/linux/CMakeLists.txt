# Linux drivers of hal/ devices that are not on CAN. The bridge's camera frame file (shared_frame*): its writer is
# the CAN bridge (sim/bridge), its reader a hal::Camera of the controller side; no Bullet, so the runtime links it.
add_library(leash_hal_linux STATIC shared_frame.cpp shared_frame_camera.cpp)
target_include_directories(leash_hal_linux PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_hal_linux PUBLIC leash_hal leash_firmware PRIVATE leash_warnings)

# The webcam through OpenCV's V4L2 capture, and the picture-to-GrayImage conversion it uses. Debian's split
# libopencv-{core,imgproc,videoio}-dev carry no CMake package (only libopencv-dev, with some 90 more packages,
# does), so the three libraries are found by name.
find_path(LEASH_OPENCV_INCLUDE_DIR opencv2/videoio.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc videoio)
  find_library(LEASH_OPENCV_${module} opencv_${module} REQUIRED)
endforeach()
add_library(leash_hal_v4l2 STATIC gray_conversion.cpp v4l2_camera.cpp)
target_include_directories(leash_hal_v4l2 PUBLIC ${LEASH_SOURCE_ROOT})
target_include_directories(leash_hal_v4l2 SYSTEM PUBLIC ${LEASH_OPENCV_INCLUDE_DIR})
target_link_libraries(leash_hal_v4l2
  PUBLIC leash_hal leash_firmware ${LEASH_OPENCV_core} ${LEASH_OPENCV_imgproc} ${LEASH_OPENCV_videoio} Threads::Threads
  PRIVATE leash_warnings)
