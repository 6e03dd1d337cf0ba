# cmake -DOUTPUT=<file.cpp> -DPROFILES="<a.yaml;b.yaml>" -P embed_profiles.cmake
# Writes a C++ source that holds every board profile as a raw string literal.
set(body "// Generated from boards/profiles/*.yaml by embed_profiles.cmake. Do not edit.\n")
string(APPEND body "#include \"boards/profile/board_profile.h\"\n\nnamespace slamperf::boards {\n\n")
string(APPEND body "const std::vector<std::pair<std::string, std::string>>& embedded_profile_texts() {\n")
string(APPEND body "  static const std::vector<std::pair<std::string, std::string>> texts = {\n")
foreach(file IN LISTS PROFILES)
  get_filename_component(name "${file}" NAME)
  file(READ "${file}" text)
  string(APPEND body "    {\"${name}\", R\"slamperf_yaml(${text})slamperf_yaml\"},\n")
endforeach()
string(APPEND body "  };\n  return texts;\n}\n\n}  // namespace slamperf::boards\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
