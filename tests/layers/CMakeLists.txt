# The include graph follows the layers (check_layers.py), and the check itself catches each
# kind of violation (test_check_layers.py). Source-tree scans: host only, well under a second.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME layers.includes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
  add_test(NAME layers.check_itself
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_check_layers
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(layers.includes layers.check_itself PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 60)
endif()
