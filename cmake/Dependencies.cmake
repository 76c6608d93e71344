# Every external dependency is found here, once. cmake/install-deps.sh installs them.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(ZLIB REQUIRED)  # PNG output (png_writer.cpp)
find_package(PNG REQUIRED)   # reading POV-Ray's PNGs in the parity test
find_package(Freetype REQUIRED)  # the fonts of text objects (lang/build/text_font.cpp)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
# OpenImageIO through pkg-config: Debian's CMake config names /usr/include/opencv4, which does
# not exist, and fails generation (docs/dependencies.md).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(OpenSubdiv REQUIRED)
# OpenCASCADE: optional; without it nsc is built without `nsc import` (its module nsc_cad.so).
find_package(OCCT)
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  find_package(Catch2 2 CONFIG REQUIRED)
endif()
