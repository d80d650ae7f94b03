# Trust: runs killed and resumed, outputs never lost or overwritten (label trust).
add_test(NAME kill_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:selm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/kill_scene.yaml)
set_tests_properties(kill_resume PROPERTIES LABELS trust)
# The same, with one thread, for: bonds breaking between rows and checkpoints (no
# event may be lost); adaptive steps (ARKStep; ERKStep with rows closer than its
# steps), whose continuation is the uninterrupted run bit for bit too.
foreach(case breaks:breaks_scene adaptive:kill_adaptive adaptive_erk:kill_adaptive_erk)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 name)
  list(GET parts 1 scene)
  add_test(NAME kill_resume_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:selm>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${scene}.yaml)
  set_tests_properties(kill_resume_${name} PROPERTIES LABELS trust
                       ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()
# No file is lost to a run's outputs: the scene, directories, special files, a killed
# run's .part and an earlier checkpoint are refused before any work.
add_test(NAME files_guard
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/files_guard.sh $<TARGET_FILE:selm>)
set_tests_properties(files_guard PROPERTIES LABELS trust ENVIRONMENT OMP_NUM_THREADS=1)
# Warnings about numbers not to trust, when they apply and only then: selm rheology's
# (penetration depth below the box height), selm run's (bonds near half the box).
add_test(NAME warnings COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/warnings.sh $<TARGET_FILE:selm>)
set_tests_properties(warnings PROPERTIES LABELS "rheology;trust"
                     ENVIRONMENT OMP_NUM_THREADS=1)
# A checkpoint is refused by another scene (other structures, another temperature).
add_test(NAME continuation_guard
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/continuation_guard.sh $<TARGET_FILE:selm>)
set_tests_properties(continuation_guard PROPERTIES LABELS trust ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME resume_mismatch
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_mismatch.sh $<TARGET_FILE:selm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/breaks_scene.yaml)
set_tests_properties(resume_mismatch PROPERTIES LABELS trust ENVIRONMENT OMP_NUM_THREADS=1)

# The bond graphs selm check prints are the ones the output records.
add_test(NAME networks_output
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/networks_output.sh $<TARGET_FILE:selm>
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(networks_output PROPERTIES LABELS trust ENVIRONMENT OMP_NUM_THREADS=1)

# valgrind memcheck of a short run with every structure kind (definite leaks and
# memory errors fail; the OpenMP runtime's pool is left out with one thread).
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT SELM_SANITIZE AND NOT SELM_FUZZ)
  foreach(scene all_structures all_structures_overdamped)
    add_test(NAME valgrind_${scene}
             COMMAND ${VALGRIND} --error-exitcode=1 --leak-check=full
                     --errors-for-leak-kinds=definite -q $<TARGET_FILE:selm> run
                     ${CMAKE_CURRENT_SOURCE_DIR}/${scene}.yaml
                     -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind_${scene}.h5 --force -q)
    set_tests_properties(valgrind_${scene} PROPERTIES LABELS trust
                         ENVIRONMENT OMP_NUM_THREADS=1)
  endforeach()
endif()

# A sweep killed midway (SIGTERM, SIGKILL) and re-run completes only the missing points.
add_test(NAME sweep_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume.sh $<TARGET_FILE:selm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_scene.yaml)
set_tests_properties(sweep_resume PROPERTIES LABELS "rheology;trust" ENVIRONMENT OMP_NUM_THREADS=1)
# Every shipped scene (the sweep aside) runs to completion as shipped and, with
# structures under shear, gives a fit.
add_test(NAME shipped_scenes_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_scenes.sh $<TARGET_FILE:selm>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(shipped_scenes_run PROPERTIES LABELS trust TIMEOUT 900
                     ENVIRONMENT OMP_NUM_THREADS=1)
