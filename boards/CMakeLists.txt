# Board profiles (YAML, compiled in), board detection, the sensor simulator and the `boards`
# command.
set(SLAMPERF_BOARD_PROFILES
  profiles/odroid-xu3.yaml profiles/odroid-xu4.yaml
  profiles/jetson-tx1.yaml profiles/jetson-tx2.yaml profiles/jetson-nano.yaml
  profiles/jetson-xavier-nx.yaml profiles/jetson-agx-xavier.yaml
  profiles/jetson-orin-nx.yaml profiles/jetson-orin-nano.yaml profiles/jetson-agx-orin.yaml
  profiles/linux-host.yaml)
list(TRANSFORM SLAMPERF_BOARD_PROFILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE profile_paths)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_profiles.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DPROFILES=${profile_paths}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/profile/embed_profiles.cmake
  DEPENDS ${profile_paths} ${CMAKE_CURRENT_SOURCE_DIR}/profile/embed_profiles.cmake
  COMMENT "Embedding board profiles" VERBATIM)

add_library(slamperf_boards STATIC
  profile/board_profile.cpp
  detect/board_detect.cpp
  simulate/sensor_simulator.cpp
  ${embedded})
add_library(slamperf::boards ALIAS slamperf_boards)
target_include_directories(slamperf_boards PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamperf_boards PUBLIC slamperf::power yaml-cpp)
slamperf_target_defaults(slamperf_boards)

target_sources(slamperf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_boards.cpp)
target_link_libraries(slamperf PRIVATE slamperf::boards)
