# slamperf_explore: `slamperf explore`, design-space exploration over `slamperf run` trials
# (docs/explore.md). pagmo2 (NSGA-II, hypervolume) lives in a runtime module loaded only by
# explore, so the runner's executable links nothing more. Left out where pagmo2 is missing
# (e.g. a cross build without it in the sysroot).
find_package(Pagmo QUIET)
if(NOT Pagmo_FOUND)
  message(STATUS "slamperf: pagmo2 not found; `slamperf explore` is left out (apt-get install libpagmo-dev)")
  return()
endif()

set(SLAMPERF_EXPLORE_PAGMO_MODULE_FILE libslamperf-explore-pagmo.so)
add_library(slamperf_explore_pagmo MODULE pagmo/pagmo_module.cpp)
target_include_directories(slamperf_explore_pagmo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_explore_pagmo PRIVATE Pagmo::pagmo)
set_target_properties(slamperf_explore_pagmo PROPERTIES
  OUTPUT_NAME slamperf-explore-pagmo PREFIX lib
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SLAMPERF_RUNTIME_MODULE_DIR})
slamperf_target_defaults(slamperf_explore_pagmo)
install(TARGETS slamperf_explore_pagmo LIBRARY DESTINATION ${SLAMPERF_RUNTIME_MODULE_DIR})

add_library(slamperf_explore STATIC
  search_space.cpp
  objectives.cpp
  trials_table.cpp
  local_executor.cpp
  engine_executor.cpp
  random_search.cpp
  pagmo_module.cpp
  nsga2.cpp
  tpe.cpp
  pareto_front.cpp
  campaign.cpp)
add_library(slamperf::explore ALIAS slamperf_explore)
target_include_directories(slamperf_explore PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_explore PUBLIC slamperf::common slamperf::run slamperf::sweep nlohmann_json::nlohmann_json
  PRIVATE ${CMAKE_DL_LIBS})
# --optimizer tpe: Optuna (python3-optuna) in a python3 helper beside the runtime modules.
find_program(SLAMPERF_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SLAMPERF_PYTHON)
  find_program(SLAMPERF_PYTHON NAMES python3)
endif()
configure_file(optuna/explore_tpe.py ${CMAKE_BINARY_DIR}/${SLAMPERF_RUNTIME_MODULE_DIR}/explore_tpe.py COPYONLY)
install(FILES optuna/explore_tpe.py DESTINATION ${SLAMPERF_RUNTIME_MODULE_DIR})
target_compile_definitions(slamperf_explore PRIVATE
  SLAMPERF_EXPLORE_PAGMO_MODULE_FILE="${SLAMPERF_EXPLORE_PAGMO_MODULE_FILE}"
  SLAMPERF_EXPLORE_PYTHON="${SLAMPERF_PYTHON}")
slamperf_target_defaults(slamperf_explore)
add_dependencies(slamperf_explore slamperf_explore_pagmo)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_explore.cpp)
target_link_libraries(slamperf PRIVATE slamperf_explore)
add_dependencies(slamperf slamperf_explore_pagmo)
