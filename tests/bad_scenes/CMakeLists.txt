# Scene validation: every malformed scene here is rejected before any work with
# "FILE:LINE: key.path: reason" and exit code 2 (docs/scene-format.md), and every
# scene shipped in scenes/ is accepted.
add_test(NAME bad_scenes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_scenes.sh
                 $<TARGET_FILE:selm> ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(bad_scenes PROPERTIES LABELS foundation
                     REQUIRED_FILES $<TARGET_FILE:selm>)

add_test(NAME good_scenes_check
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_good_scenes.sh
                 $<TARGET_FILE:selm> ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(good_scenes_check PROPERTIES LABELS foundation
                     REQUIRED_FILES $<TARGET_FILE:selm>)

# Scenes at or past a bound where it does not apply (tests/bad_scenes/accepted):
# each must be accepted, so a bound applied too widely is caught.
add_test(NAME bounds_accepted
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_good_scenes.sh
                 $<TARGET_FILE:selm> ${CMAKE_CURRENT_SOURCE_DIR}/accepted)
set_tests_properties(bounds_accepted PROPERTIES LABELS foundation
                     REQUIRED_FILES $<TARGET_FILE:selm>)
