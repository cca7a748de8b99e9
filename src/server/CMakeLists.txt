# buckled — the HTTP/JSON daemon (libmicrohttpd + jansson) over bkapi.
set(BKS_DASHBOARD_C ${CMAKE_CURRENT_BINARY_DIR}/dashboard_html.c)
add_custom_command(
  OUTPUT ${BKS_DASHBOARD_C}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/dashboard.html
          -DOUT=${BKS_DASHBOARD_C} -DNAME=bks_dashboard_html
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.html ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding dashboard.html")

include(GNUInstallDirs)
find_package(Threads REQUIRED)

add_executable(buckled
  main.c
  config.c
  http.c
  cache.c
  metrics.c
  sha256.c
  ${BKS_DASHBOARD_C})
target_include_directories(buckled PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(buckled PRIVATE
  BKS_OPENAPI_PATH="${PROJECT_SOURCE_DIR}/openapi.yaml"
  BKS_OPENAPI_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/buckle/openapi.yaml")
target_link_libraries(buckled PRIVATE bkapi PkgConfig::MHD PkgConfig::GSL Threads::Threads)

install(TARGETS buckled RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/openapi.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/buckle)
