# mcsda: Monte Carlo Search with Data Aggregation for B-Human-style SPL code.
# Three rings (see Docs/Architecture.md; Make/checkIncludes.cmake enforces what each may include):
#   mcsda_plugin  ring 1, files a team copies into its B-Human 2021 tree (C++17, host API + Eigen only)
#   mcsda_host    ring 2, our implementation of the B-Human 2021 API plus baseline behaviour
#   mcsda_tools   ring 3, everything around it (simulation, learning, command line)
#   mcsda_rendering  ring 3 too: off-screen rendering and replays, and the commands that use them
cmake_minimum_required(VERSION 3.25)
project(mcsda VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

option(MCSDA_BUILD_TESTS "Build the test suite" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The command line (ring 3): options with CLI11, results as JSON with nlohmann-json (both header-only).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
# The match logs' compressed blocks (Docs/MatchLog.md).
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# OpenCV for the learning tools (ring 3 only): core and ml. Debian ships no OpenCVConfig.cmake
# with the per-module -dev packages, so headers and libraries are found directly.
find_path(OPENCV_INCLUDE_DIR opencv2/ml.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_ML_LIBRARY opencv_ml REQUIRED)
add_library(mcsda_opencv INTERFACE)
target_include_directories(mcsda_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(mcsda_opencv INTERFACE ${OPENCV_ML_LIBRARY} ${OPENCV_CORE_LIBRARY})
# Rendering (ring 3): OSMesa for the off-screen GL context, OpenCV imgproc (overlays) and imgcodecs
# (PNG textures and stills), FFmpeg's libraries (H.264 MP4 replays with libx264). No highgui, and no libGL or
# libOpenGL: linked before libOSMesa they turn every GL call into a no-op; all GL functions are
# loaded through OSMesaGetProcAddress (Src/Rendering/GLFunctions).
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_library(OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
find_library(OPENCV_IMGCODECS_LIBRARY opencv_imgcodecs REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_library(mcsda_rendering_libraries INTERFACE)
target_include_directories(mcsda_rendering_libraries SYSTEM INTERFACE ${OSMESA_INCLUDE_DIR})
target_link_libraries(mcsda_rendering_libraries INTERFACE ${OSMESA_LIBRARY} PkgConfig::FFMPEG
  ${OPENCV_IMGCODECS_LIBRARY} ${OPENCV_IMGPROC_LIBRARY} ${OPENCV_CORE_LIBRARY})

# The B-Human 2021 API as seen by every ring: include root Src/, Eigen, and the forced
# include of the precompiled header, exactly as B-Human's own build does it.
add_library(mcsda_api INTERFACE)
target_include_directories(mcsda_api INTERFACE ${CMAKE_SOURCE_DIR}/Src)
target_link_libraries(mcsda_api INTERFACE Eigen3::Eigen)
target_compile_definitions(mcsda_api INTERFACE LINUX TARGET_SIM
  "EIGEN_MATRIXBASE_PLUGIN=\"Tools/Math/EigenMatrixBaseExtensions.h\""
  "EIGEN_MATRIX_PLUGIN=\"Tools/Math/EigenMatrixExtensions.h\"")
target_compile_options(mcsda_api INTERFACE -include Tools/Precompiled/BHumanPch.h)

# Ring 1: the plugin files are listed in Make/pluginFiles.txt (also used by Make/install-plugin).
file(STRINGS ${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt MCSDA_PLUGIN_FILES REGEX "^Src/")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt)
set(MCSDA_PLUGIN_SOURCES)
foreach(f IN LISTS MCSDA_PLUGIN_FILES)
  if(f MATCHES "\\.cpp$")
    list(APPEND MCSDA_PLUGIN_SOURCES ${CMAKE_SOURCE_DIR}/${f})
  endif()
endforeach()
list(TRANSFORM MCSDA_PLUGIN_FILES PREPEND ${CMAKE_SOURCE_DIR}/ OUTPUT_VARIABLE MCSDA_PLUGIN_PATHS)

# Ring 2: the host API and baseline behaviour; everything under Src/ that is neither plugin nor tools.
file(GLOB_RECURSE MCSDA_HOST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/Src/Platform/*.cpp
  ${CMAKE_SOURCE_DIR}/Src/Tools/*.cpp
  ${CMAKE_SOURCE_DIR}/Src/Representations/*.cpp
  ${CMAKE_SOURCE_DIR}/Src/Modules/*.cpp)
if(MCSDA_PLUGIN_PATHS)
  list(REMOVE_ITEM MCSDA_HOST_SOURCES ${MCSDA_PLUGIN_PATHS})
endif()
add_library(mcsda_host OBJECT ${MCSDA_HOST_SOURCES})
target_link_libraries(mcsda_host PUBLIC mcsda_api)

# The plugin links nothing but the host API (and through it Eigen and the standard library).
add_library(mcsda_plugin OBJECT ${MCSDA_PLUGIN_SOURCES} ${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt)
target_link_libraries(mcsda_plugin PUBLIC mcsda_api)
set_target_properties(mcsda_plugin PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF LINKER_LANGUAGE CXX)
# The build fails when a file includes what its ring may not (Docs/Architecture.md), or a plugin
# file anything beyond host API, Eigen and std.
add_custom_target(mcsda_include_check ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DMANIFEST=${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt
          -P ${CMAKE_SOURCE_DIR}/Make/checkIncludes.cmake
  COMMENT "Checking every ring's include rule"
  VERBATIM)
add_dependencies(mcsda_plugin mcsda_include_check)
add_dependencies(mcsda_host mcsda_include_check)

# Ring 3: tools. Rendering (OSMesa, FFmpeg, OpenCV imgcodecs: some 250 shared libraries, 0.25 s
# and 100 MB to load) is a library of its own: a module, mcsda-rendering.so beside the program,
# that the program loads only to render (Src/Apps/Commands/RenderingLibrary.h), and linked
# directly into the rendering tests and the benchmarks.
file(GLOB_RECURSE MCSDA_TOOLS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/Src/Simulation/*.cpp
  ${CMAKE_SOURCE_DIR}/Src/Learning/*.cpp
  ${CMAKE_SOURCE_DIR}/Src/Apps/Commands/*.cpp)
add_library(mcsda_tools OBJECT ${MCSDA_TOOLS_SOURCES})
add_dependencies(mcsda_tools mcsda_include_check)
target_link_libraries(mcsda_tools PUBLIC mcsda_api PkgConfig::TINYXML2 PkgConfig::ASSIMP PkgConfig::ZSTD mcsda_opencv CLI11::CLI11 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(mcsda_tools PUBLIC "MCSDA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
# Where a program outside the build folder's top (the test binaries) finds the rendering module.
set_source_files_properties(${CMAKE_SOURCE_DIR}/Src/Apps/Commands/RenderingLibrary.cpp PROPERTIES COMPILE_DEFINITIONS "MCSDA_RENDERING_MODULE=\"${CMAKE_BINARY_DIR}/mcsda-rendering.so\"")
# mcsda --version (on this file only, so that a new version recompiles nothing else).
set_source_files_properties(${CMAKE_SOURCE_DIR}/Src/Apps/Commands/CommandLine.cpp PROPERTIES COMPILE_DEFINITIONS "MCSDA_VERSION=\"${PROJECT_VERSION}\"")

file(GLOB_RECURSE MCSDA_RENDERING_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/Src/Rendering/*.cpp ${CMAKE_SOURCE_DIR}/Src/Apps/RenderingModule/*.cpp)
add_library(mcsda_rendering OBJECT ${MCSDA_RENDERING_SOURCES})
set_target_properties(mcsda_rendering PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(mcsda_rendering mcsda_include_check)
target_link_libraries(mcsda_rendering PUBLIC mcsda_api mcsda_rendering_libraries PkgConfig::TINYXML2 PkgConfig::ASSIMP PkgConfig::ZSTD mcsda_opencv CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(mcsda_rendering PUBLIC "MCSDA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
# The module takes everything else (simulation, logs, command-line support) from the program that
# loads it, which therefore exports its symbols.
add_library(mcsda_rendering_module MODULE)
target_link_libraries(mcsda_rendering_module PRIVATE mcsda_rendering)
set_target_properties(mcsda_rendering_module PROPERTIES PREFIX "" OUTPUT_NAME mcsda-rendering LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(mcsda ${CMAKE_SOURCE_DIR}/Src/Apps/mcsda/Main.cpp)
target_link_libraries(mcsda PRIVATE mcsda_tools mcsda_host mcsda_plugin)
set_target_properties(mcsda PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(mcsda mcsda_rendering_module)

if(MCSDA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(Tests)
endif()
