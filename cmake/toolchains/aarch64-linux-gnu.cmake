# Toolchain: 64-bit ARM Linux (FMI 2.0 platform folder "aarch64-linux", docs/platforms.md) with
# Debian's aarch64 cross compiler. Libraries the master needs (libxml2, libzip) come from Debian's
# multiarch arm64 packages in /usr/lib/aarch64-linux-gnu (dpkg --add-architecture arm64).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
# pkg-config reads the arm64 .pc files, never the host's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")
# qemu-user runs the target's programs with the multiarch arm64 loader and libc (libc6:arm64).
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
