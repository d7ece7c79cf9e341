# sources of firmware/memory: the persistence format of the learned network (docs/memory-format.md)
target_sources(leash_firmware PRIVATE crc32.cpp codec_status.cpp network_header.cpp)
