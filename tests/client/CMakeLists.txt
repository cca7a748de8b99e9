# SPDX-License-Identifier: GPL-3.0-or-later
# A client generated from openapi.yaml (issue 13): openapi-typescript makes
# the types, client.ts calls every endpoint with openapi-fetch, tsc --strict
# type-checks it, and run.sh runs it against a buckled it starts on
# 127.0.0.1 port 0.  The npm modules come from package-lock.json here
# (client_npm, deploy/npm-ci.sh); without them both tests are skipped (77).
if(NOT TARGET buckled)
  return()
endif()
find_program(BK_NPM NAMES npm REQUIRED)

add_test(NAME client_npm
  COMMAND ${PROJECT_SOURCE_DIR}/deploy/npm-ci.sh ${CMAKE_CURRENT_SOURCE_DIR} ${BK_NPM})
set_tests_properties(client_npm PROPERTIES FIXTURES_SETUP client_node TIMEOUT 600
  LABELS server RESOURCE_LOCK client_node_modules SKIP_RETURN_CODE 77)

add_test(NAME client_typed
  COMMAND ${PROJECT_SOURCE_DIR}/deploy/if-node-modules.sh ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_SOURCE_DIR}/openapi.yaml
          $<TARGET_FILE:buckled> ${PROJECT_SOURCE_DIR}/docs ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(client_typed PROPERTIES FIXTURES_REQUIRED client_node TIMEOUT 300
  LABELS server SKIP_RETURN_CODE 77)
