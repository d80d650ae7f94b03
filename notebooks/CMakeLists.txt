# Notebooks and their reader (selmio.py). The tests run the built-in demo once
# (fixture), then check selmio on it and execute quickstart.ipynb headless; and run
# a small sweep (rheology_sweep.yaml, a few seconds; fixture), then check
# selmio.sweep_summary on it and execute rheology.ipynb headless.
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
set(_nb_demo ${_nb_dir}/demo.h5)

add_test(NAME notebook_demo_output
         COMMAND $<TARGET_FILE:selm> demo --force -q -o ${_nb_demo})
set_tests_properties(notebook_demo_output PROPERTIES
  LABELS notebooks FIXTURES_SETUP selm_notebook_demo TIMEOUT 300)

add_test(NAME selmio_unit
         COMMAND ${SELM_NOTEBOOK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_selmio.py
                 ${_nb_demo})
set_tests_properties(selmio_unit PROPERTIES
  LABELS notebooks FIXTURES_REQUIRED selm_notebook_demo TIMEOUT 300
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME notebook_quickstart
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh ${SELM_NOTEBOOK_PYTHON}
                 ${CMAKE_CURRENT_SOURCE_DIR}/quickstart.ipynb ${_nb_dir} ${_nb_demo})
set_tests_properties(notebook_quickstart PROPERTIES
  LABELS notebooks FIXTURES_REQUIRED selm_notebook_demo TIMEOUT 900)

set(_nb_sweep ${_nb_dir}/rheology_sweep)

add_test(NAME notebook_sweep_output
         COMMAND $<TARGET_FILE:selm> sweep ${CMAKE_CURRENT_SOURCE_DIR}/rheology_sweep.yaml
                 --force -q -o ${_nb_sweep})
set_tests_properties(notebook_sweep_output PROPERTIES
  LABELS notebooks FIXTURES_SETUP selm_notebook_sweep TIMEOUT 300
  ENVIRONMENT OMP_NUM_THREADS=1)

add_test(NAME selmio_sweep
         COMMAND ${SELM_NOTEBOOK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_selmio.py
                 --sweep ${_nb_sweep})
set_tests_properties(selmio_sweep PROPERTIES
  LABELS notebooks FIXTURES_REQUIRED selm_notebook_sweep TIMEOUT 300
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME notebook_rheology
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh ${SELM_NOTEBOOK_PYTHON}
                 ${CMAKE_CURRENT_SOURCE_DIR}/rheology.ipynb ${_nb_dir} ${_nb_sweep})
set_tests_properties(notebook_rheology PROPERTIES
  LABELS notebooks FIXTURES_REQUIRED selm_notebook_sweep TIMEOUT 900)

if(NOT _selm_nb_python_rc EQUAL 0)
  set_tests_properties(selmio_unit notebook_quickstart selmio_sweep notebook_rheology
                       PROPERTIES DISABLED TRUE)
endif()
