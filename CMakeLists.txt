# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.18)
project(buckle VERSION 0.1.0 LANGUAGES C)

# Options ------------------------------------------------------------------
option(BK_WITH_TESTS "Build the test programs and register them with ctest" ON)
option(BK_WITH_BENCH "Build the benchmark programs under bench/" ON)
option(BK_WITH_SERVER "Build the buckled HTTP daemon (libmicrohttpd)" ON)
option(BK_STATIC "Also build and install libbuckle.a (buckle::buckle_static)" ON)
set(BK_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (ctest clang_tidy_core)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(BK_SANITIZE)
  add_compile_options(-fsanitize=${BK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${BK_SANITIZE})
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
if(BK_WITH_SERVER)
  pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
endif()

include(cmake/BuckleVersion.cmake)   # version.h, SOVERSION, RPATH

# Where the committed reference tables live (tests and benchmarks read them).
set(BK_REF_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tests/ref")

add_subdirectory(src/core)   # libbuckle: the solvers, no HTTP or JSON
add_subdirectory(src/api)    # parameter parser + JSON/CSV encoder shared by CLI and daemon
add_subdirectory(src/cli)    # buckle
if(BK_WITH_SERVER)
  add_subdirectory(src/server) # buckled
endif()

include(cmake/BuckleInstall.cmake)   # headers, buckleConfig.cmake, buckle.pc
include(cmake/BucklePackaging.cmake) # cpack -G DEB: libbuckle, -dev, buckled

if(BK_WITH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BK_WITH_BENCH)
  add_subdirectory(bench)
endif()
