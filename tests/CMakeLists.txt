# Tests: ctest labels say what each establishes (foundation, noise, ...).
# Long studies carry the label "long" and are excluded from the default run.
add_library(selm_testref STATIC reference.c mobility_measure.c)
target_include_directories(selm_testref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(selm_testref PUBLIC selm_analysis)

# selm_test(NAME LABELS...): tests/unit/NAME.c built and registered with the labels.
function(selm_test name)
  add_executable(${name} unit/${name}.c)
  target_link_libraries(${name} PRIVATE selm_testref)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARGN}")
endfunction()

selm_test(test_symbols foundation)
selm_test(test_rng noise)
# the same checks on the portable block path (where the first run took AVX-512)
add_test(NAME test_rng_portable COMMAND test_rng)
set_tests_properties(test_rng_portable PROPERTIES LABELS noise ENVIRONMENT SELM_RNG_AVX512=0)

selm_test(test_remap foundation)
selm_test(test_shear_remaps foundation)
selm_test(test_order foundation)
selm_test(test_couette foundation)
selm_test(test_kelvin foundation)
selm_test(test_methods foundation)
selm_test(test_stage_solver foundation)
selm_test(test_adaptive_restart trust)
selm_test(test_resume_plans trust)
target_compile_definitions(test_methods PRIVATE SELM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_subdirectory(bad_scenes)

# Thermal fluctuations (label noise)
add_executable(test_noise_equilibrium unit/test_noise_equilibrium.c)
target_link_libraries(test_noise_equilibrium PRIVATE selm_testref)
foreach(scheme fdt exp)
  add_test(NAME test_noise_equilibrium_${scheme} COMMAND test_noise_equilibrium ${scheme})
  set_tests_properties(test_noise_equilibrium_${scheme} PROPERTIES LABELS noise)
endforeach()
# The statistical tests run small lattices: one thread each, so ctest -j2 does not
# oversubscribe the cores (the repro test sets its own thread counts).
set_tests_properties(test_noise_equilibrium_fdt test_noise_equilibrium_exp PROPERTIES
                     ENVIRONMENT OMP_NUM_THREADS=1)
add_executable(test_noise_components unit/test_noise_components.c)
target_link_libraries(test_noise_components PRIVATE selm_testref)
foreach(scheme fdt exp)
  add_test(NAME test_noise_components_${scheme} COMMAND test_noise_components ${scheme})
  set_tests_properties(test_noise_components_${scheme} PROPERTIES LABELS noise
                       ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()
selm_test(test_noise_em noise)
selm_test(test_exp_pair noise)
selm_test(test_noise_spectrum noise)
# Bit-identical output whatever the thread count: needs OpenMP (not in the fuzz build).
if(SELM_OPENMP)
  selm_test(test_noise_repro noise)
endif()
set_tests_properties(test_noise_em test_noise_spectrum PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# Structures (label structures)
selm_test(test_kernel structures)
selm_test(test_interactions structures)
selm_test(test_builders structures)
target_compile_definitions(test_builders PRIVATE SELM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
selm_test(test_gel_network structures)
target_compile_definitions(test_gel_network PRIVATE SELM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
selm_test(test_structures_dynamics structures)
target_compile_definitions(test_structures_dynamics PRIVATE SELM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
selm_test(test_mobility structures)
selm_test(test_sheared_mobility structures)
set_tests_properties(test_sheared_mobility PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
selm_test(test_dimer_equilibrium structures)
set_tests_properties(test_dimer_equilibrium PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
add_subdirectory(trust)
if(SELM_FUZZ)
  add_subdirectory(fuzz)
endif()

# The long statistical tests also carry "heavy": the sanitizer build in .ci/run
# leaves them out (they would take several times longer there).
set_tests_properties(test_noise_equilibrium_fdt test_noise_equilibrium_exp test_noise_spectrum
                     test_noise_em PROPERTIES LABELS "noise;heavy")
set_tests_properties(test_dimer_equilibrium PROPERTIES LABELS "structures;heavy")

# The overdamped regime (label overdamped)
selm_test(test_overdamped overdamped)
set_tests_properties(test_overdamped PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
selm_test(test_tracer_diffusion overdamped)
set_tests_properties(test_tracer_diffusion PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME test_dimer_equilibrium_overdamped COMMAND test_dimer_equilibrium overdamped)
set_tests_properties(test_dimer_equilibrium_overdamped PROPERTIES LABELS "overdamped;heavy"
                     ENVIRONMENT OMP_NUM_THREADS=1)

# Rheology (label rheology)
selm_test(test_stress rheology)
selm_test(test_rheology_fit rheology)
# Hookean dumbbells against the dumbbell model (overdamped; about 3 minutes)
selm_test(test_hookean rheology heavy)
set_tests_properties(test_hookean PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
# Configurational temperature of a vesicle and of a gel, overdamped (about a minute each)
add_executable(test_conf_temperature unit/test_conf_temperature.c)
target_link_libraries(test_conf_temperature PRIVATE selm_testref)
foreach(kind vesicle gel)
  add_test(NAME test_conf_temperature_${kind} COMMAND test_conf_temperature ${kind})
  set_tests_properties(test_conf_temperature_${kind} PROPERTIES
                       LABELS "overdamped;heavy" ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()
selm_test(test_sweep_points rheology)

# Long studies (label long; ctest -L long runs them, the default run and CI leave
# them out). Green-Kubo: the sheared response of Hookean dumbbells against an
# equilibrium run's stress fluctuations, model-free (5-8 minutes on 2 cores).
add_test(NAME study_green_kubo
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/green_kubo.py
                 $<TARGET_FILE:selm> ${CMAKE_CURRENT_BINARY_DIR}/study_green_kubo)
set_tests_properties(study_green_kubo PROPERTIES LABELS "long;heavy" TIMEOUT 3600
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# The work-precision harness (analysis/work_precision.py) on a small scene: observed
# orders of ARK324L2SA and ARK436L2SA within 0.3 of 3 and 4 through a remap, an
# unstable erk step reported as refused, a scene at T > 0 refused (under a second).
add_test(NAME study_work_precision
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/work_precision_check.sh
                 $<TARGET_FILE:selm> ${CMAKE_SOURCE_DIR})
set_tests_properties(study_work_precision PROPERTIES LABELS foundation TIMEOUT 120
                     ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
