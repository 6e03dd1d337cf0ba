# SLAM algorithm plugins, one folder each, each a shared library in <build>/plugins; common/ holds
# code several plugins share (sorted first, so it is defined before them).
file(GLOB algorithm_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS algorithm_dirs)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
