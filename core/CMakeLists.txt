# core: lattice & sheared symbols, FFT plans, strain protocols & remap, scenes,
# HDF5 files, progress and errors. Depends on no other selm folder.
add_library(selm_core STATIC
  error.c lattice.c symbols.c shear.c fft.c remap.c units.c
  yamldoc.c scene.c files.c h5io.c progress.c rng.c philox16.c)
add_dependencies(selm_core selm_version)
target_include_directories(selm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${RANDOM123_INCLUDE_DIR}
                                            ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(selm_core PUBLIC PkgConfig::FFTW3 PkgConfig::HDF5 PkgConfig::YAML
                                       ${MATH_LIBRARY})
# The generator's block loop (rng.c) vectorizes only under the full cost model, which
# -O2 does not use for loops of unknown trip count.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(rng.c PROPERTIES COMPILE_OPTIONS "-ftree-vectorize;-fvect-cost-model=dynamic")
endif()
