# Trust: runs killed and resumed, outputs never lost or overwritten (label trust).
add_test(NAME kill_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:selm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/kill_scene.yaml)
set_tests_properties(kill_resume PROPERTIES LABELS trust)

# valgrind memcheck of a short run with every structure kind (definite leaks and
# memory errors fail; the OpenMP runtime's pool is left out with one thread).
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT SELM_SANITIZE AND NOT SELM_FUZZ)
  add_test(NAME valgrind_all_structures
           COMMAND ${VALGRIND} --error-exitcode=1 --leak-check=full
                   --errors-for-leak-kinds=definite -q $<TARGET_FILE:selm> run
                   ${CMAKE_CURRENT_SOURCE_DIR}/all_structures.yaml
                   -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind.h5 --force -q)
  set_tests_properties(valgrind_all_structures PROPERTIES LABELS trust
                       ENVIRONMENT OMP_NUM_THREADS=1)
endif()
