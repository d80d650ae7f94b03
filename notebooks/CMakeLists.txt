# Notebooks and their reader (selmio.py). The tests run the built-in demo once
# (fixture), then check selmio on it and execute quickstart.ipynb headless; and run
# a small sweep (rheology_sweep.yaml, a few seconds) and its unsheared twin
# (rheology_equilibrium.yaml; fixtures), then check selmio.sweep_summary on the sweep
# and execute rheology.ipynb headless.
# Only Debian's interpreter has numpy/h5py/matplotlib/nbconvert/ipykernel; the
# "python3" first on PATH may be another one, so the interpreter is named in full.
set(SELM_NOTEBOOK_PYTHON /usr/bin/python3
    CACHE FILEPATH "Python with numpy, h5py, matplotlib, nbconvert and ipykernel")

execute_process(
  COMMAND ${SELM_NOTEBOOK_PYTHON} -c
          "import numpy, h5py, matplotlib, nbconvert, nbformat, ipykernel, IPython"
  RESULT_VARIABLE _selm_nb_python_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _selm_nb_python_rc EQUAL 0)
  message(WARNING "notebooks: ${SELM_NOTEBOOK_PYTHON} lacks numpy/h5py/matplotlib/"
                  "nbconvert/ipykernel; the notebook tests are disabled")
endif()

set(_nb_dir ${CMAKE_CURRENT_BINARY_DIR})

# selm_notebook_case(FIXTURE OUTPUT SELMIO_TEST NOTEBOOK SELMIO_ARGS... COMMAND ...):
# the fixture test FIXTURE_output runs the selm command that writes OUTPUT; then
# test_selmio.py with SELMIO_ARGS checks it (test SELMIO_TEST) and NOTEBOOK is
# executed headless on it (test notebook_<name>).
function(selm_notebook_case fixture output selmio_test notebook)
  cmake_parse_arguments(NB "" "" "SELMIO_ARGS;COMMAND" ${ARGN})
  get_filename_component(nb_name ${notebook} NAME_WE)
  add_test(NAME ${fixture}_output COMMAND ${NB_COMMAND})
  set_tests_properties(${fixture}_output PROPERTIES
    LABELS notebooks FIXTURES_SETUP ${fixture} TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
  add_test(NAME ${selmio_test}
           COMMAND ${SELM_NOTEBOOK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_selmio.py
                   ${NB_SELMIO_ARGS} ${output})
  add_test(NAME notebook_${nb_name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh ${SELM_NOTEBOOK_PYTHON}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${notebook} ${_nb_dir} ${output})
  set_tests_properties(${selmio_test} notebook_${nb_name} PROPERTIES
    LABELS notebooks FIXTURES_REQUIRED ${fixture} TIMEOUT 900
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  if(NOT _selm_nb_python_rc EQUAL 0)
    set_tests_properties(${selmio_test} notebook_${nb_name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()

selm_notebook_case(notebook_demo ${_nb_dir}/demo.h5 selmio_unit quickstart.ipynb
  COMMAND $<TARGET_FILE:selm> demo --force -q -o ${_nb_dir}/demo.h5)
selm_notebook_case(notebook_sweep ${_nb_dir}/rheology_sweep selmio_sweep rheology.ipynb
  SELMIO_ARGS --sweep
  COMMAND $<TARGET_FILE:selm> sweep ${CMAKE_CURRENT_SOURCE_DIR}/rheology_sweep.yaml
          --force -q -o ${_nb_dir}/rheology_sweep)
# the sweep's unsheared twin, for the notebook's Green-Kubo section (about 10 s)
add_test(NAME notebook_sweep_equilibrium
         COMMAND $<TARGET_FILE:selm> run ${CMAKE_CURRENT_SOURCE_DIR}/rheology_equilibrium.yaml
                 --force -q -o ${_nb_dir}/rheology_equilibrium.h5)
set_tests_properties(notebook_sweep_equilibrium PROPERTIES
  LABELS notebooks FIXTURES_SETUP notebook_sweep TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
# A small steady-shear rate sweep (steady_sweep.yaml, a few seconds) and
# steady_shear.ipynb executed headless on it (its cells check eta_p, Psi_1 > 0 and
# the Hookean identity eta_p = n K M_xz / rate).
add_test(NAME notebook_steady_output
         COMMAND $<TARGET_FILE:selm> sweep ${CMAKE_CURRENT_SOURCE_DIR}/steady_sweep.yaml
                 --force -q -o ${_nb_dir}/steady_sweep)
set_tests_properties(notebook_steady_output PROPERTIES
  LABELS notebooks FIXTURES_SETUP notebook_steady TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME notebook_steady_shear
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh ${SELM_NOTEBOOK_PYTHON}
                 ${CMAKE_CURRENT_SOURCE_DIR}/steady_shear.ipynb ${_nb_dir}
                 ${_nb_dir}/steady_sweep)
set_tests_properties(notebook_steady_shear PROPERTIES
  LABELS notebooks FIXTURES_REQUIRED notebook_steady TIMEOUT 900
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
if(NOT _selm_nb_python_rc EQUAL 0)
  set_tests_properties(notebook_steady_shear PROPERTIES DISABLED TRUE)
endif()
