# selm: Stochastic Eulerian Lagrangian Method with Lees-Edwards shear.
# One build; the folders are the architecture (DESIGN.md §10):
#   core <- models <- integrators <- analysis <- cli
cmake_minimum_required(VERSION 3.18)
project(selm VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SELM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SELM_WERROR "Treat warnings as errors" OFF)
option(SELM_OPENMP "Share per-mode loops and vector operations among OpenMP threads" ON)
option(SELM_FUZZ "Build the libFuzzer scene target (needs clang)" OFF)

# Messages and paths are deliberately bounded; snprintf truncation is intended.
add_compile_options(-Wall -Wextra -Wshadow -Wno-unused-parameter)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-format-truncation)
endif()
add_compile_definitions(_DEFAULT_SOURCE)
# selm never enables floating-point traps nor reads errno after a math function, so
# loops with selects or square roots may be vectorized (the per-mode operators); the
# results are the same IEEE operations.
add_compile_options(-fno-trapping-math -fno-math-errno)
if(SELM_WERROR)
  add_compile_options(-Werror)
endif()
if(SELM_FUZZ)
  # coverage for the fuzzer everywhere, with ASan and UBSan
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SELM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SUNDIALS 6.4 REQUIRED
             COMPONENTS arkode cvode nvecserial nvecmanyvector)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(GSL 2.6 REQUIRED)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
find_library(MATH_LIBRARY m REQUIRED)
if(SELM_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS C)
  add_compile_options(${OpenMP_C_FLAGS})
  link_libraries(OpenMP::OpenMP_C)
else()
  add_compile_options(-Wno-unknown-pragmas)
endif()

# The version string is compiled in (selm --version, HDF5 attributes), with the
# sources' git describe taken at every build (core/version.cmake).
set(SELM_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DVERSION_IN=${CMAKE_SOURCE_DIR}/core/version.h.in
    -DVERSION_OUT=${CMAKE_BINARY_DIR}/generated/selm_version.h
    -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${SELM_VERSION_ARGS}
                -P ${CMAKE_SOURCE_DIR}/core/version.cmake)
add_custom_target(selm_version ALL
                  COMMAND ${CMAKE_COMMAND} ${SELM_VERSION_ARGS}
                          -P ${CMAKE_SOURCE_DIR}/core/version.cmake
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/selm_version.h
                  COMMENT "git describe of the sources")

add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(integrators)
add_subdirectory(analysis)
add_subdirectory(cli)
# The benchmarks measure thread counts and so need OpenMP (the fuzz build has none).
if(SELM_OPENMP)
  add_subdirectory(bench)
endif()

enable_testing()
add_subdirectory(tests)
add_subdirectory(notebooks)
