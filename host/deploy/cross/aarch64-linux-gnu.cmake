# Cross-compiles leash for arm64 (Debian's aarch64-linux-gnu toolchain, g++-aarch64-linux-gnu) against the sysroot of
# make-arm64-sysroot.sh (docs/deploy.md, "Cross-compiling for arm64"). The preset `arm64` uses it.
#
# The C library and libstdc++ are the toolchain's own (/usr/aarch64-linux-gnu); every other library, its headers
# and its CMake package come from the sysroot. CMAKE_SYSROOT is not set on purpose: Debian's cross gcc finds its
# libstdc++ headers relative to "/", and --sysroot would move them.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

get_filename_component(_leash_source_root "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
set(LEASH_ARM64_SYSROOT "${_leash_source_root}/build/arm64-sysroot" CACHE PATH
  "arm64 sysroot made by host/deploy/cross/make-arm64-sysroot.sh")
set(LEASH_ARM64_TOOLCHAIN_ROOT /usr/aarch64-linux-gnu)

set(CMAKE_FIND_ROOT_PATH "${LEASH_ARM64_SYSROOT}" "${LEASH_ARM64_TOOLCHAIN_ROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)  # build tools (idlc, python) are the build machine's
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Architecture-specific headers of the sysroot (dds/features.h, OpenCV's cvconfig.h) are in the multiarch folder,
# which the cross gcc does not search: after every other folder, so it never shadows the toolchain's own headers.
set(CMAKE_C_FLAGS_INIT "-idirafter ${LEASH_ARM64_SYSROOT}/usr/include/aarch64-linux-gnu")
set(CMAKE_CXX_FLAGS_INIT "-idirafter ${LEASH_ARM64_SYSROOT}/usr/include/aarch64-linux-gnu")

# The sysroot's library folders: the multiarch ones, and /usr/lib, where a few libraries are not multiarch
# (libarmadillo, libogdi, libdfalt: GDAL's, which OpenCV's imgcodecs pulls in).
set(LEASH_ARM64_LIBRARY_DIRS "${LEASH_ARM64_SYSROOT}/lib/aarch64-linux-gnu"
  "${LEASH_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu" "${LEASH_ARM64_SYSROOT}/usr/lib")

# The sysroot's libraries depend on more of the sysroot's libraries (libddsc on libssl, OpenCV on GDAL); the linker
# must find them.
set(_leash_rpath_link "")
foreach(dir IN LISTS LEASH_ARM64_LIBRARY_DIRS)
  string(APPEND _leash_rpath_link " -Wl,-rpath-link,${dir}")
endforeach()
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_leash_rpath_link}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "${_leash_rpath_link}")
set(CMAKE_MODULE_LINKER_FLAGS_INIT "${_leash_rpath_link}")

# arm64 programs run here through qemu-user (Catch2's test discovery at build time, tests/cross, the package test),
# with the sysroot as their root: Debian's own arm64 glibc and libstdc++, as on the robot. The sysroot has no
# ld.so.cache, so the library folders are named.
list(JOIN LEASH_ARM64_LIBRARY_DIRS ":" _leash_library_path)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L ${LEASH_ARM64_SYSROOT} -E LD_LIBRARY_PATH=${_leash_library_path})

# pkg-config (Bullet is found through it): the sysroot's .pc files only, their -I and -L moved into the sysroot.
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${LEASH_ARM64_SYSROOT}")
set(ENV{PKG_CONFIG_LIBDIR}
  "${LEASH_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${LEASH_ARM64_SYSROOT}/usr/share/pkgconfig")
