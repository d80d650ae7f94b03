# models: the fluid (operators, projection, solve, remap) and initial states.
add_library(selm_models STATIC fluid.c initial.c thermal.c kernel.c interactions.c structures.c stress.c
  builders.c build_vesicle.c build_gel.c topology.c)
target_include_directories(selm_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(selm_models PUBLIC selm_core)
