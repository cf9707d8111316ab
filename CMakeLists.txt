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

option(ROADCAST_BUILD_TESTS "Build the unit tests" ON)
option(ROADCAST_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Every dependency comes from Debian's packages (tools/setup-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED CONFIG)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# The loopback-only DDS profile every program loads unless told otherwise (deploy/dds/).
set(ROADCAST_DEFAULT_DDS_PROFILE "${PROJECT_SOURCE_DIR}/deploy/dds/roadcast-loopback.xml")

add_subdirectory(idl)
add_subdirectory(lib)
add_subdirectory(services)
add_subdirectory(tools)

if(ROADCAST_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
