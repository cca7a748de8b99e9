# SPDX-License-Identifier: GPL-3.0-or-later
# Tests: one program per module (tests/core/test_<module>.c), run by ctest.
# bk_add_test(NAME SOURCE [LIBS...]) builds SOURCE and registers it; the
# reference tables' folder is passed as BK_REF_DIR.
function(bk_add_test name src)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_link_libraries(${name} PRIVATE buckle::buckle ${ARGN} PkgConfig::GSL m)
  target_compile_definitions(${name} PRIVATE BK_REF_DIR="${BK_REF_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  # a hang (an unbounded loop) fails the test instead of stalling the suite
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endfunction()

# Structure (issue 12): no function in src/ over 100 lines, bar the listed
# known exceptions; the script first checks its own counter.
add_test(NAME function_lengths
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_lengths.py
          ${PROJECT_SOURCE_DIR}/src --limit 100 --selftest)
# and none in the library over 80 (its own exceptions: none)
add_test(NAME function_lengths_core
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_lengths.py
          ${PROJECT_SOURCE_DIR}/src/core --limit 80 --selftest)
set_tests_properties(function_lengths function_lengths_core PROPERTIES TIMEOUT 60)
# the daemon: no function over 80 lines (issue 12)
add_test(NAME function_lengths_server
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_lengths.py
          ${PROJECT_SOURCE_DIR}/src/server --limit 80)
set_tests_properties(function_lengths_server PROPERTIES TIMEOUT 60)

# The ARK pairs' stiff limit as docs/SIMULATION.md ("Speed") quotes it,
# from the tableaus in sim_ark.c (issue 16)
add_test(NAME ark_stiff_limit
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/ark_stiff_limit.py --check)
set_tests_properties(ark_stiff_limit PROPERTIES TIMEOUT 60)

# Module boundaries (issue 12, docs/ARCHITECTURE.md): the include rules,
# the link graph from nm against the documented one (acyclic), and every
# module's own include path refusing the other modules' private headers.
get_property(bk_core_modules GLOBAL PROPERTY BK_CORE_MODULES)
set(bk_objects_args "")
set(bk_compile_args "")
foreach(m IN LISTS bk_core_modules)
  list(APPEND bk_objects_args --objects "${m}=$<JOIN:$<TARGET_OBJECTS:buckle_${m}>,,>")
  list(APPEND bk_compile_args --compile ${CMAKE_C_COMPILER}
       "${m}=$<JOIN:$<TARGET_PROPERTY:buckle_${m},INCLUDE_DIRECTORIES>,,>")
endforeach()
set(bk_module_graph /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/module_graph.py
    ${PROJECT_SOURCE_DIR}/src/core ${PROJECT_SOURCE_DIR}/docs/ARCHITECTURE.md --selftest)
add_test(NAME module_graph COMMAND ${bk_module_graph} ${bk_objects_args})
add_test(NAME module_private_headers COMMAND ${bk_module_graph} ${bk_compile_args})
set_tests_properties(module_graph module_private_headers PROPERTIES TIMEOUT 600)

# clang-tidy over src/core with the checks of .clang-tidy (issue 12)
add_test(NAME clang_tidy_core
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/tidy.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(clang_tidy_core PROPERTIES TIMEOUT 1200 LABELS tidy)

# the tree stays as .clang-format lays it out (issue 12)
add_test(NAME format_check
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES TIMEOUT 300 LABELS tidy)

find_package(Threads REQUIRED)
add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/server/CMakeLists.txt)
  add_subdirectory(server)
endif()
add_subdirectory(browser)
add_subdirectory(client)
add_subdirectory(install)
add_subdirectory(deploy)

# libFuzzer targets (clang only): see tests/fuzz/CMakeLists.txt
option(BK_WITH_FUZZ "Build the libFuzzer targets under tests/fuzz (clang)" OFF)
if(BK_WITH_FUZZ)
  add_subdirectory(fuzz)
endif()
