# SPDX-License-Identifier: GPL-3.0-or-later
# Deployment checks (issue 15): the systemd unit (systemd.sh), the cache
# tier's fault test (fault.py) and its cache key (cache_key.py), the
# Dockerfile and the Kubernetes manifests (manifests.mjs), and the .debs on
# a fresh Debian 12 (debian.sh).
if(NOT TARGET buckled OR BK_SANITIZE)
  return()
endif()
find_program(BK_SYSTEMD_ANALYZE systemd-analyze REQUIRED)
find_program(BK_STRACE strace REQUIRED)
add_test(NAME deploy_systemd
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:buckled>)
set_tests_properties(deploy_systemd PROPERTIES TIMEOUT 120 LABELS deploy)

# nginx (Debian's package) with deploy/nginx/buckle.conf in front of two
# replicas; one SIGKILLed and restarted, the other SIGTERMed mid-stream.
find_program(BK_NGINX nginx PATHS /usr/sbin REQUIRED)
add_test(NAME deploy_fault
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:buckled> $<TARGET_FILE:buckle_cli> --nginx ${BK_NGINX})
# a load of its own: never beside the latency-bound hostile tests (issue 11)
set_tests_properties(deploy_fault PROPERTIES TIMEOUT 300 LABELS deploy RESOURCE_LOCK server_load)
# the cache key is the daemon's normalised request (auth_request to
# /cache-key); problems pass through; load-dependent answers are not cached
add_test(NAME deploy_cache_key
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cache_key.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:buckled> $<TARGET_FILE:buckle_cli> --nginx ${BK_NGINX})
set_tests_properties(deploy_cache_key PROPERTIES TIMEOUT 120 LABELS deploy)

# The Dockerfile and the Kubernetes manifests: dockerfile-ast and
# kubernetes-models from npm (package-lock.json here, installed by
# deploy/npm-ci.sh), the .debs' dependencies from dpkg-shlibdeps.
find_program(BK_NODE node REQUIRED)
find_program(BK_NPM NAMES npm REQUIRED)
find_program(BK_DPKG_SHLIBDEPS dpkg-shlibdeps REQUIRED)
add_test(NAME deploy_npm
  COMMAND ${PROJECT_SOURCE_DIR}/deploy/npm-ci.sh ${CMAKE_CURRENT_SOURCE_DIR} ${BK_NPM})
set_tests_properties(deploy_npm PROPERTIES FIXTURES_SETUP deploy_node TIMEOUT 600 LABELS deploy
  SKIP_RETURN_CODE 77)
# skipped (77) where npm could not install its modules (deploy/npm-ci.sh)
add_test(NAME deploy_manifests
  COMMAND ${PROJECT_SOURCE_DIR}/deploy/if-node-modules.sh ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/manifests.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(deploy_manifests PROPERTIES FIXTURES_REQUIRED deploy_node TIMEOUT 120 LABELS deploy
  SKIP_RETURN_CODE 77)

# The .debs (cpack, a build of their own under this build tree) installed
# with apt-get in ../shared/tools/fresh-debian (or $FRESH_DEBIAN), the
# daemon and a pkg-config consumer run from the installed paths.  Skipped
# (77) when not root, without fresh-debian, or inside a chroot.
add_test(NAME deploy_debian
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/debian.sh ${PROJECT_BINARY_DIR}/deb)
set_tests_properties(deploy_debian PROPERTIES TIMEOUT 1800 LABELS deploy SKIP_RETURN_CODE 77
  RESOURCE_LOCK server_load)
