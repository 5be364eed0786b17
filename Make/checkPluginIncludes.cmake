# Enforces the plugin ring's dependency rule: a plugin file may include only
#   (a) headers of the B-Human host API: quoted includes that resolve (relative to the
#       including file, then to Src/) to an existing file under Src/ outside the tools
#       ring (Src/Simulation, Src/Learning, Src/Rendering, Src/Apps),
#   (b) Eigen: <Eigen/...> and <unsupported/Eigen/...>,
#   (c) the C++17 standard library (the list below; C headers only in their <cxxx> form).
#
# Usage:
#   cmake -DSOURCE_DIR=<repo> -DMANIFEST=<repo>/Make/pluginFiles.txt -P Make/checkPluginIncludes.cmake
#   cmake -DSOURCE_DIR=<repo> "-DFILES=Src/a.h;Src/b.cpp" -P Make/checkPluginIncludes.cmake
# MANIFEST: one repository-relative path per line, '#' lines are comments; Src/ entries are
# checked, Config/ entries (plugin configuration files) are ignored here. FILES (a list of
# paths relative to SOURCE_DIR, or absolute) replaces MANIFEST. Every violation is printed as
# FILE:LINE: ..., then the script fails.
cmake_minimum_required(VERSION 3.20)

if(NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "checkPluginIncludes: SOURCE_DIR is not set")
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
set(SRC_DIR "${SOURCE_DIR}/Src")
set(TOOLS_RING_DIRS Simulation Learning Rendering Apps)

set(STD_HEADERS
  # C++17 library headers
  algorithm any array atomic bitset charconv chrono codecvt complex condition_variable
  deque exception execution filesystem forward_list fstream functional future
  initializer_list iomanip ios iosfwd iostream istream iterator limits list locale map
  memory memory_resource mutex new numeric optional ostream queue random ratio regex
  scoped_allocator set shared_mutex sstream stack stdexcept streambuf string string_view
  strstream system_error thread tuple type_traits typeindex typeinfo unordered_map
  unordered_set utility valarray variant vector
  # C++17 headers for the C library
  cassert ccomplex cctype cerrno cfenv cfloat cinttypes ciso646 climits clocale cmath
  csetjmp csignal cstdalign cstdarg cstdbool cstddef cstdint cstdio cstdlib cstring
  ctgmath ctime cuchar cwchar cwctype)

# Collect the files to check.
set(entries)
set(origin "")
if(DEFINED FILES)
  set(entries ${FILES})
  set(origin "FILES")
elseif(DEFINED MANIFEST)
  if(NOT EXISTS "${MANIFEST}")
    message(FATAL_ERROR "checkPluginIncludes: manifest '${MANIFEST}' does not exist")
  endif()
  file(STRINGS "${MANIFEST}" manifest_lines)
  foreach(line IN LISTS manifest_lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "" OR line MATCHES "^#")
      continue()
    endif()
    list(APPEND entries "${line}")
  endforeach()
  set(origin "the plugin manifest")
else()
  message(FATAL_ERROR "checkPluginIncludes: set MANIFEST or FILES")
endif()

# True (in out_var) when the absolute path lies in Src/ but not in the tools ring.
function(is_host_api_path path out_var)
  set(result FALSE)
  cmake_path(IS_PREFIX SRC_DIR "${path}" NORMALIZE inside_src)
  if(inside_src)
    set(result TRUE)
    foreach(dir IN LISTS TOOLS_RING_DIRS)
      set(tools_dir "${SRC_DIR}/${dir}")
      cmake_path(IS_PREFIX tools_dir "${path}" NORMALIZE in_tools)
      if(in_tools)
        set(result FALSE)
      endif()
    endforeach()
  endif()
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()

set(violations 0)
set(checked 0)
foreach(entry IN LISTS entries)
  if(IS_ABSOLUTE "${entry}")
    set(path "${entry}")
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${entry}")
  else()
    set(path "${SOURCE_DIR}/${entry}")
    set(rel "${entry}")
  endif()
  cmake_path(NORMAL_PATH path)

  if(rel MATCHES "^Config/")
    continue()  # plugin configuration files: nothing to check here
  endif()
  if(NOT rel MATCHES "^Src/")
    message("${rel}: ${origin} lists a path that is neither under Src/ nor under Config/")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  if(NOT EXISTS "${path}" OR IS_DIRECTORY "${path}")
    message("${rel}: listed in ${origin} but missing")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  is_host_api_path("${path}" file_ok)
  if(NOT file_ok)
    message("${rel}: a plugin file must not live in the tools ring (Src/Simulation, Src/Learning, Src/Rendering, Src/Apps)")
    math(EXPR violations "${violations} + 1")
  endif()
  math(EXPR checked "${checked} + 1")

  # Split into lines without letting CMake's list syntax (';', '\', '[ ]') merge or split them.
  file(READ "${path}" content)
  string(REPLACE "\r" "" content "${content}")
  string(REPLACE ";" "_" content "${content}")
  string(REPLACE "\\" "/" content "${content}")
  string(REPLACE "[" "_" content "${content}")
  string(REPLACE "]" "_" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  get_filename_component(file_dir "${path}" DIRECTORY)

  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include")
      continue()
    endif()
    set(reason "")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\"")
      set(name "${CMAKE_MATCH_1}")
      set(shown "\"${name}\"")
      # The compiler looks next to the including file first, then along the include path (Src/).
      set(resolved "")
      foreach(candidate "${file_dir}/${name}" "${SRC_DIR}/${name}")
        cmake_path(NORMAL_PATH candidate)
        if(EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
          set(resolved "${candidate}")
          break()
        endif()
      endforeach()
      if(resolved STREQUAL "")
        set(reason " (no such file next to it or under Src/)")
      else()
        is_host_api_path("${resolved}" ok)
        if(NOT ok)
          file(RELATIVE_PATH resolved_rel "${SOURCE_DIR}" "${resolved}")
          if(resolved_rel MATCHES "^Src/")
            set(reason " (${resolved_rel} belongs to the tools ring)")
          else()
            set(reason " (${resolved_rel} is outside Src/)")
          endif()
        endif()
      endif()
    elseif(line MATCHES "^[ \t]*#[ \t]*include[ \t]*<([^>]*)>")
      set(name "${CMAKE_MATCH_1}")
      set(shown "<${name}>")
      if(name MATCHES "^(unsupported/)?Eigen/[^ ]+$")
        # Eigen
      elseif(name IN_LIST STD_HEADERS)
        # C++ standard library
      else()
        set(reason " ")
        if(EXISTS "${SRC_DIR}/${name}")
          is_host_api_path("${SRC_DIR}/${name}" ok)
          if(ok)
            set(reason " (host API headers are included with quotes: \"${name}\")")
          endif()
        endif()
        string(REGEX REPLACE "^([a-z]+)\\.h$" "c\\1" c_header "${name}")
        if(NOT c_header STREQUAL name AND c_header IN_LIST STD_HEADERS)
          set(reason " (use <${c_header}>)")
        endif()
      endif()
    else()
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*" "" shown "${line}")
      set(reason " (computed includes cannot be checked)")
    endif()
    if(NOT reason STREQUAL "")
      string(STRIP "${reason}" reason)
      if(NOT reason STREQUAL "")
        set(reason " ${reason}")
      endif()
      message("${rel}:${line_number}: plugin file includes '${shown}', which is neither the B-Human host API, Eigen nor the C++ standard library${reason}")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "checkPluginIncludes: ${violations} violation(s) of the plugin dependency rule (plugin files may include only the host API under Src/, Eigen and the C++17 standard library)")
endif()
message(STATUS "checkPluginIncludes: ${checked} plugin file(s) include only the host API, Eigen and the C++ standard library")
