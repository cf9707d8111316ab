cmake_minimum_required(VERSION 3.25)
project(roadcast VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
# tools/build.sh (both README commands, so CI) turns this on: a warning fails the build.
option(ROADCAST_WERROR "Treat compiler warnings as errors" OFF)
if(ROADCAST_WERROR)
  add_compile_options(-Werror)
endif()
# No code of ours reads errno after a math call; without this GCC keeps a scalar errno check on
# every sqrt, and loops of them (stream 1's covariance rotation) do not vectorize.
add_compile_options(-fno-math-errno)

# The services' inference is float GEMM, bound by the vector units. By default an x86-64 build
# runs on any x86-64-v3 machine (AVX2, FMA: Haswell, Zen and later), so a binary copied to another
# vehicle computer runs; native (this machine's AVX-512, where present) is an opt-in for
# benchmarks, and the README's load test states the speed of each. Other processors keep the
# compiler's default unless told (armv8.2-a, ...); empty: the compiler's default.
string(REGEX MATCH "^(x86_64|AMD64)$" roadcast_x86_64 "${CMAKE_SYSTEM_PROCESSOR}")
if(roadcast_x86_64)
  set(roadcast_default_arch x86-64-v3)
else()
  set(roadcast_default_arch "")
endif()
set(ROADCAST_TARGET_ARCH ${roadcast_default_arch} CACHE STRING "-march= for RoadCast's code (native: this machine's; empty: the compiler default)")
if(ROADCAST_TARGET_ARCH)
  add_compile_options(-march=${ROADCAST_TARGET_ARCH})
endif()
# GCC 12's intrinsics headers are where two false alarms under Eigen's vector code point
# (cmake/gcc12_intrinsics.h says which): silenced for those headers' lines alone, by a header
# every file includes first.
if(roadcast_x86_64 AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-include ${PROJECT_SOURCE_DIR}/cmake/gcc12_intrinsics.h)
endif()

option(ROADCAST_BUILD_TESTS "Build the unit tests" ON)
option(ROADCAST_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# tools/fuzz.sh configures a build of its own with this on: the libraries and the fuzz targets
# only, instrumented for libFuzzer, with ASan and UBSan (every UB report fatal).
option(ROADCAST_FUZZ "Build the fuzz targets as libFuzzer programs (clang)" OFF)
if(ROADCAST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROADCAST_FUZZ needs clang (tools/fuzz.sh uses clang-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# Every dependency comes from Debian's packages (tools/setup-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED CONFIG)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# The installed layout (GNU's: bin/, share/roadcast/, etc/roadcast/), and the build tree laid out
# the same way: programs in build/bin, their data in build/share/roadcast. A program finds its data
# by the relative path from bin to data (runtime/installed_paths.h), never by a path of this machine.
include(GNUInstallDirs)
set(ROADCAST_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/roadcast)
file(RELATIVE_PATH ROADCAST_BIN_TO_DATA ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/roadcast)
set(ROADCAST_BUILD_BINDIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
cmake_path(ABSOLUTE_PATH ROADCAST_BIN_TO_DATA BASE_DIRECTORY ${ROADCAST_BUILD_BINDIR} NORMALIZE
           OUTPUT_VARIABLE ROADCAST_BUILD_DATADIR)
include(deploy/data.cmake)

# The loopback-only DDS profile every program loads unless told otherwise (deploy/dds/); the tests
# name the source tree's copy.
set(ROADCAST_DEFAULT_DDS_PROFILE "${PROJECT_SOURCE_DIR}/deploy/dds/roadcast-loopback.xml")
set(ROADCAST_SECURE_DDS_PROFILE "${PROJECT_SOURCE_DIR}/deploy/dds/roadcast-secure-loopback.xml")

add_subdirectory(proto)
add_subdirectory(idl)
add_subdirectory(lib)
if(ROADCAST_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${ROADCAST_BUILD_BINDIR})
add_subdirectory(services)
add_subdirectory(tools)
add_subdirectory(deploy)
include(deploy/package.cmake)
unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)

if(ROADCAST_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
