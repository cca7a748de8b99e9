# libbuckle — one file per physical or numerical concern.
add_library(buckle
  status.c
  amplification.c
  fbeta.c
  similarity.c
  chebpanel.c
  energy.c
  boundary_type2.c
  boundary_type1.c
  adiabatic_model.c
  adiabatic_power.c
  adiabatic_table.c
  adiabatic_discrete.c
  adiabatic_energy.c
  adiabatic.c
  units.c
  scene.c
  confined.c
  confined_window.c
  confined_sum.c
  confined_continuum.c
  confined_tail.c
)
add_library(buckle::buckle ALIAS buckle)
target_include_directories(buckle
  PUBLIC  ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(buckle PUBLIC PkgConfig::GSL m)
set_target_properties(buckle PROPERTIES C_VISIBILITY_PRESET default)
