leash_add_test(test_vision LABEL unit
  SOURCES test_local_view.cpp test_quantised_local_view.cpp test_gradient.cpp test_gaussian_blur.cpp test_salient_points.cpp test_log_polar.cpp
          test_azimuth.cpp test_panorama.cpp test_landmark_extractor.cpp
  LIBRARIES leash_firmware)
