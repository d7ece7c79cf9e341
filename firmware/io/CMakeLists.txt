target_sources(leash_firmware PRIVATE sample.cpp gray_image.cpp command.cpp)
