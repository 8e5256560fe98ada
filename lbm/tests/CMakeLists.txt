# Each test is one physical case or one component, run by ctest under mpirun with a fixed rank count.
#   lbm_add_test(<name> <source.cpp> <ranks> [LABELS ...] [ARGS ...])
function(lbm_add_test name source ranks)
  cmake_parse_arguments(T "" "" "LABELS;ARGS" ${ARGN})
  if(NOT TARGET ${name})
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE lbm GTest::gtest)
  endif()
  set(test_name ${name})
  if(T_ARGS)
    string(REPLACE ";" "_" suffix "${T_ARGS}")
    string(REGEX REPLACE "[^A-Za-z0-9_]" "" suffix "${suffix}")
    set(test_name ${name}_${suffix})
  endif()
  add_test(NAME ${test_name}_np${ranks}
           COMMAND ${LBM_MPIRUN} -np ${ranks} $<TARGET_FILE:${name}> ${T_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${test_name}_np${ranks} PROPERTIES PROCESSORS ${ranks} LABELS "${T_LABELS}")
endfunction()

# gtest main that initialises and finalises MPI, shared by all tests.
add_library(lbm_test_main STATIC test_main.cpp)
target_link_libraries(lbm_test_main PUBLIC lbm GTest::gtest)
link_libraries(lbm_test_main)

# --- tests (one line each) ---
lbm_add_test(test_units test_units.cpp 1)
lbm_add_test(test_hdf5_output test_hdf5_output.cpp 1)
lbm_add_test(test_hdf5_output test_hdf5_output.cpp 2)
lbm_add_test(test_hdf5_output test_hdf5_output.cpp 4)
lbm_add_test(test_checkpoint test_checkpoint.cpp 1)
lbm_add_test(test_checkpoint test_checkpoint.cpp 2)
lbm_add_test(test_checkpoint test_checkpoint.cpp 4)
lbm_add_test(test_voxel_mask test_voxel_mask.cpp 1)
