# The command line sits on top of everything (core <- ... <- analysis <- cli).
set(demo_header ${CMAKE_BINARY_DIR}/generated/demo_scene.h)
add_custom_command(
  OUTPUT ${demo_header}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/scenes/demo.yaml -DOUT=${demo_header}
          -DNAME=selm_demo_scene -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/scenes/demo.yaml ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake)
add_executable(selm main.c ${demo_header})
target_include_directories(selm PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(selm PRIVATE selm_analysis)
# The binary at the top of the build tree, where the README points.
set_target_properties(selm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
