# models: the fluid (operators, projection, solve, remap) and initial states.
add_library(selm_models STATIC fluid.c initial.c thermal.c)
target_include_directories(selm_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(selm_models PUBLIC selm_core)
