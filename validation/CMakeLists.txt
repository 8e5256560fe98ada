# Python tests of the validation package, run by pytest: the cases' shared drag references
# (validation/drag_references.py), the blockage estimates their tolerance bands are centred on
# (validation/blockage.py), the harness's tolerance bands and every case's protocol (validation/README.md, nothing
# run).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME validation_drag_references
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_drag_references.py)
add_test(NAME validation_blockage
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_blockage.py)
add_test(NAME validation_tolerance_bands
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_tolerance_bands.py)
add_test(NAME validation_case_protocol
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_case_protocol.py)
set_tests_properties(validation_drag_references validation_blockage validation_tolerance_bands
                     PROPERTIES LABELS validation TIMEOUT 60)
# The protocol test builds every mode's runs, random_arrays' 24 hard-sphere arrangements among them (~50 s on one
# idle core; CI shares the cores with other tests)
set_tests_properties(validation_case_protocol PROPERTIES LABELS validation TIMEOUT 240)
