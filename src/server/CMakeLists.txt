# SPDX-License-Identifier: GPL-3.0-or-later
# buckled — the HTTP/JSON daemon (libmicrohttpd + jansson) over bkapi.
# The dashboard (issue 14): dashboard/index.html with uPlot (npm, from
# dashboard/package-lock.json; deploy/npm-ci.sh installs it, a no-op when
# current), app.css, app.js and the example scenes inlined into one page,
# embedded with the favicon.
set(BKS_DASH ${CMAKE_CURRENT_SOURCE_DIR}/dashboard)
find_program(BKS_NPM NAMES npm REQUIRED)
execute_process(COMMAND ${PROJECT_SOURCE_DIR}/deploy/npm-ci.sh ${BKS_DASH} ${BKS_NPM}
                RESULT_VARIABLE bks_npm_rc)
# 77: the npm registry is not reachable here (and CI is not set): the daemon
# is built with a page that says so instead of the dashboard
set(BKS_UPLOT ${BKS_DASH}/node_modules/uplot/dist/uPlot.iife.min.js
              ${BKS_DASH}/node_modules/uplot/dist/uPlot.min.css)
set(BKS_NO_UPLOT 0)
if(bks_npm_rc EQUAL 77)
  message(WARNING "uPlot could not be installed from npm: / serves a page that says so")
  set(BKS_NO_UPLOT 1)
  set(BKS_UPLOT)
elseif(NOT bks_npm_rc EQUAL 0)
  message(FATAL_ERROR "deploy/npm-ci.sh ${BKS_DASH} failed: the dashboard needs uPlot from npm")
endif()
set(BKS_NO_UPLOT ${BKS_NO_UPLOT} PARENT_SCOPE) # tests/server checks the page it gets
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BKS_DASH}/package-lock.json)
set(BKS_PAGE ${CMAKE_CURRENT_BINARY_DIR}/dashboard.html)
add_custom_command(
  OUTPUT ${BKS_PAGE}
  COMMAND ${CMAKE_COMMAND} -DDIR=${BKS_DASH} -DDOCS=${PROJECT_SOURCE_DIR}/docs -DOUT=${BKS_PAGE}
          -DNO_UPLOT=${BKS_NO_UPLOT} -P ${BKS_DASH}/assemble.cmake
  DEPENDS ${BKS_DASH}/assemble.cmake ${BKS_DASH}/index.html ${BKS_DASH}/app.css
          ${BKS_DASH}/app.js ${BKS_UPLOT}
          ${PROJECT_SOURCE_DIR}/docs/scene-actin.json
          ${PROJECT_SOURCE_DIR}/docs/scene-microtubule.json
  COMMENT "Assembling the dashboard")
set(BKS_EMBEDDED)
foreach(pair "dashboard_html=${BKS_PAGE}" "favicon_svg=${BKS_DASH}/favicon.svg")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 file)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${name}.c
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.c
            -DNAME=bks_${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${file} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "Embedding ${name}")
  list(APPEND BKS_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/${name}.c)
endforeach()

include(GNUInstallDirs)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED) # gzip answers (Debian zlib1g-dev)

add_executable(buckled
  main.c
  config.c
  http.c
  cache.c
  metrics.c
  sha256.c
  workers.c
  guard.c
  clients.c
  gate.c
  head.c
  encoding.c
  ${BKS_EMBEDDED})
target_include_directories(buckled PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(buckled PRIVATE
  BKS_OPENAPI_PATH="${PROJECT_SOURCE_DIR}/openapi.yaml"
  BKS_OPENAPI_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/buckle/openapi.yaml")
# GSL only through libbuckle (bk_library_init), not linked here
target_link_libraries(buckled PRIVATE bkapi PkgConfig::MHD ZLIB::ZLIB Threads::Threads)

install(TARGETS buckled RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT server)
install(FILES ${PROJECT_SOURCE_DIR}/openapi.yaml ${BKS_PAGE} ${BKS_DASH}/favicon.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/buckle COMPONENT server)
