# analysis: statistics of time series (stats.c) and rheology fits (rheology.c); the
# sweep driver (sweep.c).
add_library(selm_analysis STATIC stats.c rheology.c output_fit.c sweep.c)
target_include_directories(selm_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(selm_analysis PUBLIC selm_integrators GSL::gsl)
