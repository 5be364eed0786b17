# Enforces every ring's include rule (Docs/Architecture.md). The ring of a file under Src/ is its
# first folder:
#   host        Platform, Tools, Representations, Modules: may not include Simulation, Learning,
#               Rendering or Apps
#   Simulation  may not include Learning, Rendering or Apps
#   Learning    may not include Rendering or Apps
#   Rendering   may not include Learning or Apps
#   Apps        anything
# The plugin files (Make/pluginFiles.txt) keep the host's rule and may besides include nothing
# but host headers (quoted), Eigen (<Eigen/...>, <unsupported/Eigen/...>) and the C++17 standard
# library (the list below; C headers only in their <cxxx> form).
# An include is resolved as the compiler resolves it: a quoted one next to the including file,
# then under Src/; one in <> under Src/.
#
# Usage:
#   cmake -DSOURCE_DIR=<repo> -DMANIFEST=<repo>/Make/pluginFiles.txt -P Make/checkIncludes.cmake
#   cmake -DSOURCE_DIR=<repo> "-DPLUGIN_FILES=Src/a.h;Src/b.cpp" -P Make/checkIncludes.cmake
# Every .h and .cpp under SOURCE_DIR/Src is checked. MANIFEST: one repository-relative path per
# line, '#' lines are comments; its Src/ entries are the plugin files, Config/ entries (plugin
# configuration files) are ignored here. PLUGIN_FILES (paths relative to SOURCE_DIR, or absolute)
# replaces MANIFEST; with neither there are no plugin files. Every violation is printed as
# FILE:LINE: ..., then the script fails.
cmake_minimum_required(VERSION 3.20)

if(NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "checkIncludes: SOURCE_DIR is not set")
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
set(SRC_DIR "${SOURCE_DIR}/Src")
set(HOST_DIRS Platform Tools Representations Modules)
set(FORBIDDEN_host Simulation Learning Rendering Apps)
set(FORBIDDEN_Simulation Learning Rendering Apps)
set(FORBIDDEN_Learning Rendering Apps)
set(FORBIDDEN_Rendering Learning Apps)
set(FORBIDDEN_Apps "")
set(TOOLS_RINGS Simulation Learning Rendering Apps)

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

# The ring (in out_var) of an absolute path: host, Simulation, Learning, Rendering, Apps, or
# "" outside Src/ or in a folder of no ring.
function(ring_of path out_var)
  set(result "")
  cmake_path(IS_PREFIX SRC_DIR "${path}" NORMALIZE inside_src)
  if(inside_src)
    file(RELATIVE_PATH inner "${SRC_DIR}" "${path}")
    string(REGEX REPLACE "/.*" "" folder "${inner}")
    if(folder IN_LIST HOST_DIRS)
      set(result host)
    elseif(folder IN_LIST TOOLS_RINGS AND NOT inner STREQUAL folder)
      set(result ${folder})
    endif()
  endif()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

# The file (in out_var) an include names, "" if none: a quoted one next to the including file
# (in file_dir) first.
function(resolve_include name quoted file_dir out_var)
  set(candidates "${SRC_DIR}/${name}")
  if(quoted)
    list(PREPEND candidates "${file_dir}/${name}")
  endif()
  set(result "")
  foreach(candidate IN LISTS candidates)
    cmake_path(NORMAL_PATH candidate)
    if(EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
      set(result "${candidate}")
      break()
    endif()
  endforeach()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

# The lines of a file as a list, without letting CMake's list syntax (';', '\', '[ ]') merge or
# split them.
function(read_lines path out_var)
  file(READ "${path}" content)
  string(REPLACE "\r" "" content "${content}")
  string(REPLACE ";" "_" content "${content}")
  string(REPLACE "\\" "/" content "${content}")
  string(REPLACE "[" "_" content "${content}")
  string(REPLACE "]" "_" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()

# Collect the plugin files.
set(plugin_entries)
set(origin "")
if(DEFINED PLUGIN_FILES)
  set(plugin_entries ${PLUGIN_FILES})
  set(origin "PLUGIN_FILES")
elseif(DEFINED MANIFEST)
  if(NOT EXISTS "${MANIFEST}")
    message(FATAL_ERROR "checkIncludes: manifest '${MANIFEST}' does not exist")
  endif()
  file(STRINGS "${MANIFEST}" manifest_lines)
  foreach(line IN LISTS manifest_lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "" OR line MATCHES "^#")
      continue()
    endif()
    list(APPEND plugin_entries "${line}")
  endforeach()
  set(origin "the plugin manifest")
endif()

set(violations 0)
set(plugin_paths)
foreach(entry IN LISTS plugin_entries)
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
  ring_of("${path}" ring)
  if(NOT ring STREQUAL "host")
    message("${rel}: a plugin file must live in the host ring's folders (Src/Platform, Src/Tools, Src/Representations, Src/Modules)")
    math(EXPR violations "${violations} + 1")
  endif()
  list(APPEND plugin_paths "${path}")
endforeach()

# The plugin rule: host headers, Eigen and the standard library only.
foreach(path IN LISTS plugin_paths)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${path}")
  get_filename_component(file_dir "${path}" DIRECTORY)
  read_lines("${path}" lines)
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
      resolve_include("${name}" TRUE "${file_dir}" resolved)
      if(resolved STREQUAL "")
        set(reason " (no such file next to it or under Src/)")
      else()
        ring_of("${resolved}" target_ring)
        if(NOT target_ring STREQUAL "host")
          file(RELATIVE_PATH resolved_rel "${SOURCE_DIR}" "${resolved}")
          if(target_ring STREQUAL "")
            set(reason " (${resolved_rel} is outside the host ring's folders)")
          else()
            set(reason " (${resolved_rel} belongs to the ${target_ring} ring)")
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
          ring_of("${SRC_DIR}/${name}" target_ring)
          if(target_ring STREQUAL "host")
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

# The rings' rules for every other file. Only a file with an include that could cross a ring
# (one naming a ring's folder or going up with ../) is read line by line.
file(GLOB_RECURSE tree_files LIST_DIRECTORIES FALSE "${SRC_DIR}/*.h" "${SRC_DIR}/*.cpp")
list(SORT tree_files)
if(plugin_paths)
  list(REMOVE_ITEM tree_files ${plugin_paths})
endif()
set(checked 0)
foreach(path IN LISTS tree_files)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${path}")
  ring_of("${path}" ring)
  if(ring STREQUAL "")
    message("${rel}: a file in a folder of no ring (Docs/Architecture.md lists the rings' folders)")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  set(forbidden ${FORBIDDEN_${ring}})
  if(NOT forbidden)
    continue()
  endif()
  file(STRINGS "${path}" suspects REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"][^>\"]*(\\.\\./|Simulation/|Learning/|Rendering/|Apps/)")
  if(NOT suspects)
    continue()
  endif()
  get_filename_component(file_dir "${path}" DIRECTORY)
  list(JOIN forbidden ", " forbidden_text)
  read_lines("${path}" lines)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\"")
      set(quoted TRUE)
      set(shown "\"${CMAKE_MATCH_1}\"")
    elseif(line MATCHES "^[ \t]*#[ \t]*include[ \t]*<([^>]*)>")
      set(quoted FALSE)
      set(shown "<${CMAKE_MATCH_1}>")
    else()
      continue()
    endif()
    resolve_include("${CMAKE_MATCH_1}" ${quoted} "${file_dir}" resolved)
    if(resolved STREQUAL "")
      continue()  # not a file of this tree (a system or library header)
    endif()
    ring_of("${resolved}" target_ring)
    if(target_ring IN_LIST forbidden)
      file(RELATIVE_PATH resolved_rel "${SOURCE_DIR}" "${resolved}")
      message("${rel}:${line_number}: ${ring} file includes '${shown}' (${resolved_rel}, ${target_ring} ring); the ${ring} ring may not include ${forbidden_text}")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "checkIncludes: ${violations} violation(s) of the rings' include rules (Docs/Architecture.md)")
endif()
list(LENGTH plugin_paths plugins)
message(STATUS "checkIncludes: ${checked} file(s) keep their ring's include rule, ${plugins} plugin file(s) include only the host API, Eigen and the C++ standard library")
