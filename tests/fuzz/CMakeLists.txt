# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (issue 11): clang with -DBK_WITH_FUZZ=ON and
# BK_SANITIZE=fuzzer-no-link,address,undefined (deploy/test.sh), so that
# libbuckle and bkapi carry the coverage instrumentation.  Seed corpora:
# tests/fuzz/corpus/<target>/ (committed); a short run of each target is a
# ctest (fuzz_<target>, label fuzz) that runs the corpus, then fuzzes for
# BK_FUZZ_SECONDS seconds with a 10 s per-input timeout.
set(BK_FUZZ_SECONDS 20 CACHE STRING "seconds of fuzzing per target in ctest")
foreach(t query number scene csv solvers head simulate)
  add_executable(fuzz_${t} fuzz_${t}.c)
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${t} PRIVATE bkapi buckle::buckle)
  if(t STREQUAL "head") # the daemon's pure request-head reader
    target_sources(fuzz_head PRIVATE ${PROJECT_SOURCE_DIR}/src/server/head.c)
    target_include_directories(fuzz_head PRIVATE ${PROJECT_SOURCE_DIR}/src/server)
  endif()
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work_${t})
  add_test(NAME fuzz_${t}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${t}> ${corpus} ${work}
            ${BK_FUZZ_SECONDS})
  set_tests_properties(fuzz_${t} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
