# analysis: stress estimators, rheology fits and sweeps (see the open issues);
# for now only the layer the command line links against.
add_library(selm_analysis INTERFACE)
target_link_libraries(selm_analysis INTERFACE selm_integrators)
