target_sources(leash_firmware PRIVATE
  local_view.cpp quantised_local_view.cpp gradient.cpp gaussian_blur.cpp salient_points.cpp log_polar.cpp azimuth.cpp landmark_extractor.cpp)
