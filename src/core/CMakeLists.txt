# SPDX-License-Identifier: GPL-3.0-or-later
# libbuckle — one folder per module (docs/ARCHITECTURE.md), each a CMake
# OBJECT library.  A module sees its own folder (its private headers) and
# numeric/ (the headers shared by all modules), nothing else of src/core;
# everything else it uses is the public API of include/buckle/.
# The objects are built once as position-independent code and linked into
# the shared library (libbuckle.so.SOVERSION, the one the CLI, the daemon
# and the tests use) and, with BK_STATIC, into libbuckle.a for consumers
# who link statically.
set(BK_PUBLIC_INCLUDES
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(BK_CORE_MODULES "")
# bk_core_module(NAME SOURCES...): the OBJECT library buckle_NAME of the
# sources in src/core/NAME/.
function(bk_core_module name)
  list(TRANSFORM ARGN PREPEND ${name}/)
  add_library(buckle_${name} OBJECT ${ARGN})
  target_include_directories(buckle_${name}
    PUBLIC  ${BK_PUBLIC_INCLUDES}
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/numeric)
  target_link_libraries(buckle_${name} PRIVATE PkgConfig::GSL)
  # hidden visibility: only the BK_API declarations of include/buckle/ are
  # exported (tests/install/symbols.sh checks nm -D against the headers)
  set_target_properties(buckle_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                  C_VISIBILITY_PRESET hidden)
  set(BK_CORE_MODULES ${BK_CORE_MODULES} ${name} PARENT_SCOPE)
endfunction()

bk_core_module(status        status.c)
bk_core_module(amplification amplification.c)
bk_core_module(numeric       fbeta.c chebpanel.c sums.c newton.c)
bk_core_module(similarity    similarity.c)
bk_core_module(boundary      energy.c boundary_type2.c boundary_type1.c)
bk_core_module(adiabatic     adiabatic_model.c adiabatic_power.c adiabatic_table.c
                             adiabatic_discrete.c adiabatic_observe.c adiabatic_energy.c
                             adiabatic.c)
bk_core_module(units         units.c)
bk_core_module(scene         scene.c scene_verify.c)
bk_core_module(confined      confined.c confined_window.c confined_sum.c confined_tail.c
                             confined_continuum.c)
bk_core_module(sim           sim.c sim_model.c sim_step.c sim_extrap.c sim_ark.c sim_init.c
                             sim_observe.c sim_theory.c sim_banded.c sim_modes.c sim_noise.c)
# The simulator at -O3 in the optimised builds: -O2's vectoriser (its
# very-cheap cost model) leaves loops of unknown trip count scalar, and
# -O3 takes 5 % off an ARK attempt (hinged flat N = 8, M = 512, tol 1e-8:
# 46.5 against 49 us), with results bit for bit those of -O2 (no FMA, no
# reassociation: -O3 only vectorises and unrolls).
target_compile_options(buckle_sim PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)

# for the module tests (tests/CMakeLists.txt: module_graph, module_private_headers)
set_property(GLOBAL PROPERTY BK_CORE_MODULES ${BK_CORE_MODULES})

set(BK_CORE_OBJECTS "")
foreach(m IN LISTS BK_CORE_MODULES)
  list(APPEND BK_CORE_OBJECTS $<TARGET_OBJECTS:buckle_${m}>)
endforeach()

add_library(buckle SHARED ${BK_CORE_OBJECTS})
add_library(buckle::buckle ALIAS buckle)
target_include_directories(buckle PUBLIC ${BK_PUBLIC_INCLUDES})
target_link_libraries(buckle PRIVATE PkgConfig::GSL m)
set_target_properties(buckle PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${BK_SOVERSION}
  EXPORT_NAME buckle)
set(BK_LIB_TARGETS buckle)

if(BK_STATIC)
  add_library(buckle_static STATIC ${BK_CORE_OBJECTS})
  add_library(buckle::buckle_static ALIAS buckle_static)
  target_include_directories(buckle_static PUBLIC ${BK_PUBLIC_INCLUDES})
  target_link_libraries(buckle_static PRIVATE PkgConfig::GSL m)
  set_target_properties(buckle_static PROPERTIES OUTPUT_NAME buckle EXPORT_NAME buckle_static)
  list(APPEND BK_LIB_TARGETS buckle_static)
endif()

install(TARGETS ${BK_LIB_TARGETS} EXPORT buckleTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lib NAMELINK_COMPONENT dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
