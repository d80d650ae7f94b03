# Trust: runs killed and resumed, outputs never lost or overwritten (label trust).
add_test(NAME kill_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:selm>
                 ${CMAKE_CURRENT_SOURCE_DIR}/kill_scene.yaml)
set_tests_properties(kill_resume PROPERTIES LABELS trust)
