# Python tests of scripts/lbm-shapes (scripts/shapes): one ctest per test file, run by pytest (scripts/setup
# installs it with numpy, scipy, scikit-image, h5py). -p no:cacheprovider keeps pytest from writing into the source tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(name voxio factors generators clump liggghts)
  add_test(NAME shapes_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py)
  set_tests_properties(shapes_${name} PROPERTIES LABELS shapes TIMEOUT 120)
endforeach()
# The C++ reader (lbm-run's `mask` keyword) reads what lbm-shapes writes, raw and HDF5.
add_test(NAME shapes_lbm_reader
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_lbm_reader.py)
set_tests_properties(shapes_lbm_reader PROPERTIES LABELS shapes TIMEOUT 120 ENVIRONMENT "LBM_RUN=$<TARGET_FILE:lbm-run>")
