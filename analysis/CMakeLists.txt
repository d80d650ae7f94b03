# analysis: statistics of time series (stats.c); stress estimators, rheology fits and
# sweeps to come (see the open issues).
add_library(selm_analysis STATIC stats.c)
target_include_directories(selm_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(selm_analysis PUBLIC selm_integrators GSL::gsl)
