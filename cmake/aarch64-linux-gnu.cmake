# Cross toolchain for AArch64 Linux (Debian's g++-aarch64-linux-gnu and the :arm64 libraries);
# ctest runs the test programs under qemu-aarch64, since there is no binfmt handler here.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# Multiarch: find_package looks in /usr/lib/aarch64-linux-gnu (GTest, SLEEF, Highway, asmjit).
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# -L: the cross toolchain's sysroot holds the AArch64 dynamic loader and libstdc++.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64;-L;/usr/aarch64-linux-gnu)
# gtest_discover_tests lists each test program's tests when ctest starts, not as a build step:
# on a busy machine a program under qemu can miss the discovery timeout and fail the build.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)

# Build tools (ccache, ninja) are host programs; libraries and headers are the target's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
# The host pkg-config would otherwise answer with the amd64 .pc files.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
