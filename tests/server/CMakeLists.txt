# SPDX-License-Identifier: GPL-3.0-or-later
# buckled integration tests (issue 4): test_http drives the built daemon
# with libcurl, one ctest per group; server_schema checks every recorded
# body against openapi.yaml (validate.mjs, Ajv); openapi_lint runs
# @redocly/cli.  The npm modules are installed from package-lock.json into
# node_modules/ here by the server_npm fixture (npm_setup.sh, a no-op when
# they are current); where the npm registry cannot be reached both checks
# fall back to python3-jsonschema (validators.sh, validate.py).
if(NOT TARGET buckled)
  return()
endif()
pkg_check_modules(CURL REQUIRED IMPORTED_TARGET libcurl)
find_package(Threads REQUIRED)
find_program(BK_NPM NAMES npm REQUIRED)

add_executable(test_http test_http.c)
target_include_directories(test_http PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(test_http PRIVATE bkapi PkgConfig::CURL Threads::Threads)
target_compile_definitions(test_http PRIVATE BK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BK_NO_UPLOT=$<BOOL:${BKS_NO_UPLOT}>)

set(BK_RESPONSES ${CMAKE_CURRENT_BINARY_DIR}/responses)
foreach(group basic errors cache eviction concurrency overload shutdown identity)
  add_test(NAME server_${group}
    COMMAND test_http ${group} $<TARGET_FILE:buckled> $<TARGET_FILE:buckle_cli> ${BK_RESPONSES})
  set_tests_properties(server_${group} PROPERTIES
    FIXTURES_SETUP server_responses TIMEOUT 300 LABELS server)
endforeach()

add_test(NAME server_npm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/npm_setup.sh ${BK_NPM}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(server_npm PROPERTIES FIXTURES_SETUP server_node TIMEOUT 900 LABELS server
  RESOURCE_LOCK server_node_modules)

add_test(NAME openapi_lint
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validators.sh lint ${PROJECT_SOURCE_DIR}/openapi.yaml)
set_tests_properties(openapi_lint PROPERTIES FIXTURES_REQUIRED server_node TIMEOUT 300
  LABELS server)

add_test(NAME server_schema
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validators.sh schema ${PROJECT_SOURCE_DIR}/openapi.yaml
          ${BK_RESPONSES})
set_tests_properties(server_schema PROPERTIES
  FIXTURES_REQUIRED "server_node;server_responses" TIMEOUT 300 LABELS server)

# The API contract v1 (issue 13): vocabulary, Ajv strict, the CLI's tables
# against openapi.yaml, every error row of the issue, lists both ways, the
# version header; node and the validators from server_npm.
add_test(NAME server_contract
  COMMAND ${PROJECT_SOURCE_DIR}/deploy/if-node-modules.sh ${CMAKE_CURRENT_SOURCE_DIR}
          node ${CMAKE_CURRENT_SOURCE_DIR}/contract.mjs ${PROJECT_SOURCE_DIR}/openapi.yaml
          $<TARGET_FILE:buckled> $<TARGET_FILE:buckle_cli> ${PROJECT_SOURCE_DIR}/docs/API.md)
set_tests_properties(server_contract PROPERTIES FIXTURES_REQUIRED server_node TIMEOUT 300
  LABELS server SKIP_RETURN_CODE 77)

# Hostile clients (issue 11): the bad-input matrix, threshold sweeps, the
# slow-client DoS test and the saturated pool; tests/server/test_hostile.py
# (python3 standard library only) starts its own daemon on 127.0.0.1.
find_program(BK_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(BK_PYTHON3)
  foreach(group matrix thresholds dos saturate share encoding)
    add_test(NAME server_hostile_${group}
      COMMAND ${BK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile.py ${group}
              $<TARGET_FILE:buckled>)
    set_tests_properties(server_hostile_${group} PROPERTIES TIMEOUT 300 LABELS server
      RESOURCE_LOCK server_load)
  endforeach()
  # latency bounds: measured with nothing else of the suite running
  set_tests_properties(server_hostile_dos server_hostile_saturate server_hostile_share
                       PROPERTIES RUN_SERIAL TRUE)
endif()
