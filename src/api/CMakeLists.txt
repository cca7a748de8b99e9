# SPDX-License-Identifier: GPL-3.0-or-later
# bkapi: the request layer shared by buckle (CLI) and buckled (daemon).
add_library(bkapi STATIC
  query.c
  args.c
  api.c
  api_alpha.c
  api_profile.c
  api_amplification.c
  api_bulk.c
  api_tension.c
  api_scene.c
  api_simulate.c
  help.c
)
target_include_directories(bkapi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(bkapi PUBLIC buckle::buckle PkgConfig::JANSSON m Threads::Threads)
