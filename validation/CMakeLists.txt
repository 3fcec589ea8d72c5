add_executable(restitution_convergence accuracy/restitution_convergence.cpp)
target_link_libraries(restitution_convergence PRIVATE granref_lib)
set_target_properties(restitution_convergence PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/accuracy)
if(GRANREF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The work-precision study (docs/accuracy.md).
add_executable(work_precision accuracy/work_precision.cpp)
target_link_libraries(work_precision PRIVATE granref_lib)
target_compile_definitions(work_precision PRIVATE GRANREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(work_precision PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/accuracy)
# Homogeneous cooling against Haff's law at several densities (docs/validation-of-other-codes.md).
add_executable(haff_cooling accuracy/haff_cooling.cpp)
target_link_libraries(haff_cooling PRIVATE granref_lib)
set_target_properties(haff_cooling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/accuracy)
# The reference data of the validate case stick_slip_short (docs/validation-of-other-codes.md).
add_executable(stick_slip_reference accuracy/stick_slip_reference.cpp)
target_link_libraries(stick_slip_reference PRIVATE granref_lib)
set_target_properties(stick_slip_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/accuracy)
# The restitution of Tsuji's damping (docs/model.md "Hertz-Mindlin from material constants").
add_executable(tsuji_restitution accuracy/tsuji_restitution.cpp)
target_link_libraries(tsuji_restitution PRIVATE granref_lib)
set_target_properties(tsuji_restitution PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/accuracy)
