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
# No code of ours reads errno after a math call; without this GCC keeps a scalar errno check on
# every sqrt, and loops of them (stream 1's covariance rotation) do not vectorize.
add_compile_options(-fno-math-errno)

# The services' inference is float GEMM, bound by the vector units: by default build for this
# machine's (AVX2/AVX-512 where present; about 3x on the LSTMs against the x86-64 baseline). A
# build for another machine names its target (-DROADCAST_TARGET_ARCH=x86-64-v3, armv8.2-a, ...);
# empty keeps the compiler's default.
set(ROADCAST_TARGET_ARCH native CACHE STRING "-march= for RoadCast's code (empty: the compiler default)")
if(ROADCAST_TARGET_ARCH)
  add_compile_options(-march=${ROADCAST_TARGET_ARCH})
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
# by the relative path from bin to data (core/installed_paths.h), never by a path of this machine.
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
unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)

if(ROADCAST_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
