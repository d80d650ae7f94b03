# integrators: the ODE system over SUNDIALS N_Vectors, the modal linear solver,
# ARKStep/CVODE/ERKStep steppers, and the run driver with its output record.
add_library(selm_integrators STATIC
  suncheck.c nvector_selm.c system.c coupling.c splitting.c linsol_modal.c nls_linear.c butcher.c controller.c stepper.c stepper_ark.c stepper_cvode.c
  stepper_erk.c overdamped.c sim.c checkpoint.c record.c run.c run_files.c)
target_include_directories(selm_integrators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(selm_integrators PUBLIC selm_models
  SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::nvecmanyvector_shared)
