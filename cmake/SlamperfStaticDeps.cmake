# The runner's small third-party libraries (yaml-cpp, Boost.Program_options, lz4, zstd, libpng,
# libjpeg, libcrypto, libgpiod, hwloc) linked from their static archives, where Debian ships one.
# Every shared object costs a process its mapping, its symbol look-ups and the relocation of its
# own data, paid by every `slamperf` process before main(); linked statically, only the parts the
# runner calls are there, resolved by the linker. Only executables consume these targets (no
# plugin or runtime module links them), so the switch is made on the imported targets.
option(SLAMPERF_STATIC_DEPS "Link the runner's small third-party libraries from their .a archives" ON)

# Libraries the archives need that stay shared (glibc's own, and those Debian ships no .a for).
set(_slamperf_system_libs m dl pthread rt c)

# <dir>/libx.so[.N...] -> <dir>/libx.a when that file exists, else "".
function(_slamperf_archive_of out file)
  set(${out} "" PARENT_SCOPE)
  if(NOT file MATCHES "^(.*/lib[^/]+)\\.so(\\.[0-9.]+)?$")
    return()
  endif()
  if(EXISTS "${CMAKE_MATCH_1}.a")
    set(${out} "${CMAKE_MATCH_1}.a" PARENT_SCOPE)
  endif()
endfunction()

# An archive's symbols are kept out of every executable's export list (ld exports a symbol that
# a linked shared object references): exported, they would interpose on the same library loaded
# as a shared object by OpenCV, a plugin or a runtime module, mixing two copies of it.
function(_slamperf_note_archive archive)
  get_filename_component(name "${archive}" NAME)
  set_property(GLOBAL APPEND PROPERTY SLAMPERF_STATIC_ARCHIVES "${name}")
  add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--exclude-libs=${name}>")
endfunction()

# slamperf_prefer_static_archives(<imported target>...): each target's shared library replaced
# by its archive (same folder), and the libraries that archive needs (pkg-config --static, or
# `EXTRA` names) added. Targets that do not exist, or have no archive, are left as they are.
function(slamperf_prefer_static_archives)
  cmake_parse_arguments(S "" "" "EXTRA" ${ARGN})
  if(NOT SLAMPERF_STATIC_DEPS)
    return()
  endif()
  foreach(target ${S_UNPARSED_ARGUMENTS})
    if(NOT TARGET ${target})
      continue()
    endif()
    set(switched FALSE)
    # Targets from CMake package files: the location, per configuration.
    get_target_property(configs ${target} IMPORTED_CONFIGURATIONS)
    set(props IMPORTED_LOCATION)
    if(configs)
      foreach(c ${configs})
        string(TOUPPER "${c}" c)
        list(APPEND props IMPORTED_LOCATION_${c})
      endforeach()
    endif()
    foreach(p ${props})
      get_target_property(loc ${target} ${p})
      if(loc)
        _slamperf_archive_of(archive "${loc}")
        if(archive)
          set_target_properties(${target} PROPERTIES ${p} "${archive}")
          _slamperf_note_archive("${archive}")
          set(switched TRUE)
          get_filename_component(archive_dir "${archive}" DIRECTORY)
        endif()
      endif()
    endforeach()
    # pkg-config targets: full paths in the interface link list.
    get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
    if(links)
      set(new_links "")
      foreach(item ${links})
        _slamperf_archive_of(archive "${item}")
        if(archive)
          list(APPEND new_links "${archive}")
          _slamperf_note_archive("${archive}")
          set(switched TRUE)
          get_filename_component(archive_dir "${archive}" DIRECTORY)
        else()
          list(APPEND new_links "${item}")
        endif()
      endforeach()
      set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${new_links}")
    endif()
    if(NOT switched)
      continue()
    endif()
    # What the archive itself needs: pkg-config's static list (PkgConfig::X -> X_STATIC_LIBRARIES).
    set(needs ${S_EXTRA})
    if(target MATCHES "^PkgConfig::(.+)$")
      set(needs ${needs} ${${CMAKE_MATCH_1}_STATIC_LIBRARIES})
      list(REMOVE_ITEM needs ${${CMAKE_MATCH_1}_LIBRARIES})
    endif()
    list(REMOVE_DUPLICATES needs)
    set(extra "")
    foreach(lib ${needs})
      if(lib IN_LIST _slamperf_system_libs)
        continue()
      endif()
      find_library(_slamperf_static_${lib} NAMES lib${lib}.a ${lib})
      if(NOT _slamperf_static_${lib})
        # Only the run-time library is installed (no -dev package, e.g. libudev1): link it by path.
        file(GLOB runtime "${archive_dir}/lib${lib}.so.[0-9]*")
        if(runtime)
          list(GET runtime 0 runtime)
          set(_slamperf_static_${lib} "${runtime}" CACHE FILEPATH "" FORCE)
        endif()
      endif()
      if(_slamperf_static_${lib})
        list(APPEND extra "${_slamperf_static_${lib}}")
        if(_slamperf_static_${lib} MATCHES "\\.a$")
          _slamperf_note_archive("${_slamperf_static_${lib}}")
        endif()
      endif()
    endforeach()
    set_property(TARGET ${target} APPEND PROPERTY INTERFACE_LINK_LIBRARIES ${extra} Threads::Threads ${CMAKE_DL_LIBS})
    if(target MATCHES "^Boost::")
      # The shared-library define would not match the archive (harmless on ELF, but honest).
      get_target_property(defs ${target} INTERFACE_COMPILE_DEFINITIONS)
      if(defs)
        list(FILTER defs EXCLUDE REGEX "_DYN_LINK$")
        set_target_properties(${target} PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${defs}")
      endif()
    endif()
  endforeach()
endfunction()

# slamperf_lean_executable(<target>): how the board-side runner is linked so that a process
# starts with little work for the loader:
#  * not position-independent: a PIE runner has ~19,000 relative relocations, each a write to a
#    page of its own data (.data.rel.ro: vtables, type info) that every process faults in;
#  * the archives' symbols not exported, also those found in a sub-folder's scope (the runner
#    exports its own symbols, ENABLE_EXPORTS, for its malloc interposition).
function(slamperf_lean_executable target)
  if(NOT SLAMPERF_SANITIZE)
    target_link_options(${target} PRIVATE -no-pie)
  endif()
  get_property(archives GLOBAL PROPERTY SLAMPERF_STATIC_ARCHIVES)
  if(archives)
    list(REMOVE_DUPLICATES archives)
    list(JOIN archives ":" names)
    target_link_options(${target} PRIVATE "LINKER:--exclude-libs=${names}")
  endif()
endfunction()
