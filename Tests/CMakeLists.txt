# The test suite: one GoogleTest binary (unit, compatibility and integration tests) plus
# script tests of the build rules and the command line.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE MCSDA_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/Unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Integration/*.cpp)
add_executable(mcsda_tests ${MCSDA_TEST_SOURCES})
target_link_libraries(mcsda_tests PRIVATE mcsda_tools mcsda_host mcsda_plugin GTest::gtest GTest::gtest_main)
target_include_directories(mcsda_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mcsda_tests PRIVATE "MCSDA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
gtest_discover_tests(mcsda_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
add_subdirectory(Benchmarks)

# The compatibility fixture: a card, a module and a representation written only against the
# B-Human 2021 API, at B-Human paths under Compat/Src, in a binary of their own (their cards and
# requirements must not leak into the other tests' behaviour).
file(GLOB_RECURSE MCSDA_COMPAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Compat/*.cpp)
add_executable(mcsda_compat_tests ${MCSDA_COMPAT_SOURCES})
target_link_libraries(mcsda_compat_tests PRIVATE mcsda_host mcsda_plugin GTest::gtest GTest::gtest_main)
target_include_directories(mcsda_compat_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/Compat/Src)
target_compile_definitions(mcsda_compat_tests PRIVATE "MCSDA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
gtest_discover_tests(mcsda_compat_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60 TEST_PREFIX Compat.)

# The plugin include rule: the shipped plugin passes, a file with forbidden includes fails.
add_test(NAME PluginIncludes.ManifestPasses
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DMANIFEST=${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt
          -P ${CMAKE_SOURCE_DIR}/Make/checkPluginIncludes.cmake)
add_test(NAME PluginIncludes.ForbiddenIncludeFails
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Data/PluginIncludeViolation
          -DFILES=Src/Modules/BehaviorControl/BadModule.h -P ${CMAKE_SOURCE_DIR}/Make/checkPluginIncludes.cmake)
set_tests_properties(PluginIncludes.ForbiddenIncludeFails PROPERTIES
  PASS_REGULAR_EXPRESSION "BadModule.h:10: plugin file includes '<opencv2/core.hpp>'.*BadModule.h:11: plugin file includes '\"Simulation/Foo.h\"'")
add_test(NAME PluginIncludes.ForbiddenIncludeExitsNonZero
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Data/PluginIncludeViolation
          -DFILES=Src/Modules/BehaviorControl/BadModule.h -P ${CMAKE_SOURCE_DIR}/Make/checkPluginIncludes.cmake)
set_tests_properties(PluginIncludes.ForbiddenIncludeExitsNonZero PROPERTIES WILL_FAIL TRUE)

# The plugin compiles as C++17 with nothing but the host API, Eigen and the standard library on
# the include path: every plugin header is compiled on its own.
file(STRINGS ${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt MCSDA_PLUGIN_HEADERS REGEX "^Src/.*\\.h$")
foreach(header IN LISTS MCSDA_PLUGIN_HEADERS)
  get_filename_component(name ${header} NAME_WE)
  add_test(NAME PluginHeaderCompiles.${name}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Werror -DLINUX -DTARGET_SIM
            "-DEIGEN_MATRIXBASE_PLUGIN=\"Tools/Math/EigenMatrixBaseExtensions.h\""
            "-DEIGEN_MATRIX_PLUGIN=\"Tools/Math/EigenMatrixExtensions.h\""
            -I${CMAKE_SOURCE_DIR}/Src -isystem ${EIGEN3_INCLUDE_DIR} -include Tools/Precompiled/BHumanPch.h
            -include ${CMAKE_SOURCE_DIR}/${header} -x c++ /dev/null)
endforeach()

# The command line: the self-check passes on the shipped configuration and fails clearly on a broken one.
add_test(NAME App.SelfCheckPasses COMMAND mcsda selfcheck --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.SelfCheckPasses PROPERTIES PASS_REGULAR_EXPRESSION "self-check passed")
add_test(NAME App.SelfCheckReportsBrokenConfig
  COMMAND ${CMAKE_COMMAND} -DMCSDA=$<TARGET_FILE:mcsda> -DCONFIG=${CMAKE_SOURCE_DIR}/Config
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/BrokenConfig -P ${CMAKE_CURRENT_SOURCE_DIR}/Scripts/selfCheckBrokenConfig.cmake)

# Our shipped scenes pass "mcsda scene check" (exit code 0, no warnings printed).
foreach(scene Game5vs5 Game1vs1)
  add_test(NAME App.SceneCheck.${scene} COMMAND mcsda scene check ${CMAKE_SOURCE_DIR}/Config/Scenes/${scene}.ros2)
  set_tests_properties(App.SceneCheck.${scene} PROPERTIES FAIL_REGULAR_EXPRESSION "warning")
endforeach()

# The mesh import test scene (OBJ, STL and PLY files as appearances) passes too.
add_test(NAME App.SceneCheck.MeshImport COMMAND mcsda scene check ${CMAKE_CURRENT_SOURCE_DIR}/Data/Scenes/MeshImport.ros2)
set_tests_properties(App.SceneCheck.MeshImport PROPERTIES FAIL_REGULAR_EXPRESSION "warning")

# The match and collect commands: a short match prints its table; bad options and scenarios are refused.
add_test(NAME App.MatchShortGame COMMAND mcsda match --duration 60 --quiet --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.MatchShortGame PROPERTIES PASS_REGULAR_EXPRESSION "score: [0-9]+ : [0-9]+.*defender")
add_test(NAME App.MatchRejectsUnknownOption COMMAND mcsda match --bogus)
set_tests_properties(App.MatchRejectsUnknownOption PROPERTIES PASS_REGULAR_EXPRESSION "unknown option '--bogus'")
add_test(NAME App.MatchRejectsUnknownScenario COMMAND mcsda match --away NoSuchStyle --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.MatchRejectsUnknownScenario PROPERTIES PASS_REGULAR_EXPRESSION "no scenario 'NoSuchStyle'")
add_test(NAME App.CollectRejectsUnknownScenario COMMAND mcsda collect --opponent NoSuchStyle --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.CollectRejectsUnknownScenario PROPERTIES PASS_REGULAR_EXPRESSION "no scenario 'NoSuchStyle'")
