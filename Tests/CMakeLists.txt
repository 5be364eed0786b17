# The test suite: one GoogleTest binary (unit, compatibility and integration tests) plus
# script tests of the build rules and the command line.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE MCSDA_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/Unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Integration/*.cpp)
file(GLOB_RECURSE MCSDA_RENDERING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Unit/Rendering/*.cpp)
list(REMOVE_ITEM MCSDA_TEST_SOURCES ${MCSDA_RENDERING_TEST_SOURCES})
add_executable(mcsda_tests ${MCSDA_TEST_SOURCES})
target_link_libraries(mcsda_tests PRIVATE mcsda_tools mcsda_host mcsda_plugin GTest::gtest GTest::gtest_main)
target_include_directories(mcsda_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mcsda_tests PRIVATE "MCSDA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"" "MCSDA_PROGRAM=\"$<TARGET_FILE:mcsda>\"")
add_dependencies(mcsda_tests mcsda) # for the tests that run the program in a process of its own
gtest_discover_tests(mcsda_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The rendering tests: a binary of their own, since the rendering libraries take 0.4 s to load.
add_executable(mcsda_rendering_tests ${MCSDA_RENDERING_TEST_SOURCES})
target_link_libraries(mcsda_rendering_tests PRIVATE mcsda_rendering mcsda_tools mcsda_host mcsda_plugin GTest::gtest GTest::gtest_main)
target_include_directories(mcsda_rendering_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mcsda_rendering_tests PRIVATE "MCSDA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
gtest_discover_tests(mcsda_rendering_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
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

# The fuzz targets (Tests/Fuzz, run under libFuzzer by Make/fuzz) in the normal build: each with
# a plain main (ReplayCorpus.cpp) that feeds it every file of its corpus Tests/Fuzz/Corpus/TARGET
# once, so that every corpus input keeps passing.
file(GLOB MCSDA_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/*Fuzzer.cpp)
set(MCSDA_FUZZ_LIST "")
foreach(source IN LISTS MCSDA_FUZZ_TARGETS)
  get_filename_component(fuzzer ${source} NAME_WE)
  string(REGEX REPLACE "Fuzzer$" "" target ${fuzzer})
  string(APPEND MCSDA_FUZZ_LIST "${target}\n")
  add_executable(mcsda_fuzz_${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/ReplayCorpus.cpp)
  target_link_libraries(mcsda_fuzz_${target} PRIVATE mcsda_tools mcsda_host mcsda_plugin)
  target_include_directories(mcsda_fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME FuzzCorpus.${target} COMMAND mcsda_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/Corpus/${target})
  set_tests_properties(FuzzCorpus.${target} PROPERTIES PASS_REGULAR_EXPRESSION "[1-9][0-9]* inputs replayed")
endforeach()
# Make/fuzz lists exactly these targets, and without one it is a usage error (exit 2) naming them
# (neither needs clang).
add_test(NAME Fuzz.ListNamesEveryTarget COMMAND ${CMAKE_SOURCE_DIR}/Make/fuzz --list)
set_tests_properties(Fuzz.ListNamesEveryTarget PROPERTIES PASS_REGULAR_EXPRESSION "^${MCSDA_FUZZ_LIST}$")
add_test(NAME Fuzz.NoTargetIsAUsageError COMMAND bash -c "\"$0\"; echo \"exit $?\"" ${CMAKE_SOURCE_DIR}/Make/fuzz)
set_tests_properties(Fuzz.NoTargetIsAUsageError PROPERTIES PASS_REGULAR_EXPRESSION "Make/fuzz: no target given \\(targets: ConfigFile Dataset .*TrainerCheckpoint; see --help\\)\nexit 2\n$")

# The rings' include rules (Make/checkIncludes.cmake): the source tree passes; a plugin file and
# files of every other ring with forbidden includes fail, naming file and line.
set(MCSDA_INCLUDE_CHECK -P ${CMAKE_SOURCE_DIR}/Make/checkIncludes.cmake)
add_test(NAME RingIncludes.SourceTreePasses
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DMANIFEST=${CMAKE_SOURCE_DIR}/Make/pluginFiles.txt ${MCSDA_INCLUDE_CHECK})
add_test(NAME PluginIncludes.ForbiddenIncludeFails
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Data/PluginIncludeViolation
          -DPLUGIN_FILES=Src/Modules/BehaviorControl/BadModule.h ${MCSDA_INCLUDE_CHECK})
set_tests_properties(PluginIncludes.ForbiddenIncludeFails PROPERTIES
  PASS_REGULAR_EXPRESSION "BadModule.h:10: plugin file includes '<opencv2/core.hpp>'.*BadModule.h:11: plugin file includes '\"Simulation/Foo.h\"'")
add_test(NAME PluginIncludes.ForbiddenIncludeExitsNonZero
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Data/PluginIncludeViolation
          -DPLUGIN_FILES=Src/Modules/BehaviorControl/BadModule.h ${MCSDA_INCLUDE_CHECK})
set_tests_properties(PluginIncludes.ForbiddenIncludeExitsNonZero PROPERTIES WILL_FAIL TRUE)
add_test(NAME RingIncludes.ForbiddenIncludesFail
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Data/RingIncludeViolation ${MCSDA_INCLUDE_CHECK})
set_tests_properties(RingIncludes.ForbiddenIncludesFail PROPERTIES
  PASS_REGULAR_EXPRESSION "Src/Learning/BadLearning.h:4: Learning file includes '\"Rendering/Thing.h\"'.*Src/Rendering/BadRendering.h:3: Rendering file includes '\"Learning/Thing.h\"'.*Src/Rendering/BadRendering.h:4: Rendering file includes '\"Apps/Thing.h\"'.*Src/Representations/BadRepresentation.h:3: host file includes '<Rendering/Thing.h>'.*Src/Simulation/World/BadSimulation.cpp:3: Simulation file includes '\"../../Learning/Thing.h\"'.*Src/Tools/BadTool.h:3: host file includes '\"Simulation/World/Thing.h\"'.*6 violation")
add_test(NAME RingIncludes.ForbiddenIncludesExitNonZero
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Data/RingIncludeViolation ${MCSDA_INCLUDE_CHECK})
set_tests_properties(RingIncludes.ForbiddenIncludesExitNonZero PROPERTIES WILL_FAIL TRUE)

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

# A test script (Tests/Scripts) given the mcsda binary, the configuration and a work folder of its
# own; it passes when it prints the message.
function(mcsda_script_test name script folder message)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Scripts/${script} $<TARGET_FILE:mcsda> ${CMAKE_SOURCE_DIR}/Config ${CMAKE_CURRENT_BINARY_DIR}/${folder})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}")
endfunction()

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
set_tests_properties(App.MatchRejectsUnknownOption PROPERTIES PASS_REGULAR_EXPRESSION "^mcsda match: unknown option --bogus \\(see mcsda match --help\\)\n$")
add_test(NAME App.MatchRejectsUnknownScenario COMMAND mcsda match --opponent NoSuchStyle --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.MatchRejectsUnknownScenario PROPERTIES PASS_REGULAR_EXPRESSION "no scenario 'NoSuchStyle' in .*/Scenarios \\(there are: DeepDefense, Default, DirectAttack, HighPress, MCSDA, PassingAttack\\)")
add_test(NAME App.CollectRejectsUnknownScenario COMMAND mcsda collect --opponent NoSuchStyle --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.CollectRejectsUnknownScenario PROPERTIES PASS_REGULAR_EXPRESSION "no scenario 'NoSuchStyle' in .*/Scenarios \\(there are: DeepDefense, Default, DirectAttack, HighPress, MCSDA, PassingAttack\\)")
# The program's exit codes and usage errors, as a shell sees them (Docs/CommandLine.md).
mcsda_script_test(App.CommandLineExitCodesAndUsageErrors commandLine.sh CommandLine "command line: all checks passed")
# A steady-state frame allocates nothing (Docs/Benchmarks.md, "heap allocations").
add_test(NAME Match.SteadyStateFramesDoNotAllocate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Scripts/steadyStateAllocations.sh $<TARGET_FILE:mcsda_benchmarks>)
set_tests_properties(Match.SteadyStateFramesDoNotAllocate PROPERTIES PASS_REGULAR_EXPRESSION "steady-state allocations: [0-9.]+ per behaviour frame")

# ---------------------------------------------------------------------------------------------
# Make/install-plugin (Docs/Integration.md) on small fake B-Human 2021-style trees written by the
# test: files copied, providers and deck entry in, idempotent, --uninstall restores the originals
# byte for byte, changed files and non-trees refused. Needs only bash and coreutils.
add_test(NAME Plugin.InstallIntoTree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Scripts/installPlugin.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/InstallPlugin)
set_tests_properties(Plugin.InstallIntoTree PROPERTIES PASS_REGULAR_EXPRESSION "install-plugin: all checks passed")

# ---- mcsda learn and mcsda policy info (Docs/MCSDA.md, Classifiers) ----
add_test(NAME App.PolicyInfoShippedPolicy COMMAND mcsda policy info ${CMAKE_SOURCE_DIR}/Config/Policies/mcsdaDefender.cfg)
set_tests_properties(App.PolicyInfoShippedPolicy PROPERTIES PASS_REGULAR_EXPRESSION "iteration: 500\ntrees: 10\nnodes: [0-9]+.*goal-line offset [0-9]+.*check: valid")
add_test(NAME App.PolicyInfoRejectsMalformed COMMAND mcsda policy info ${CMAKE_CURRENT_SOURCE_DIR}/Data/Policies/malformed.cfg)
set_tests_properties(App.PolicyInfoRejectsMalformed PROPERTIES PASS_REGULAR_EXPRESSION "malformed.cfg:8: .*jump")
add_test(NAME App.PolicyInfoRejectsMalformedExitsNonZero COMMAND mcsda policy info ${CMAKE_CURRENT_SOURCE_DIR}/Data/Policies/malformed.cfg)
set_tests_properties(App.PolicyInfoRejectsMalformedExitsNonZero PROPERTIES WILL_FAIL TRUE)
add_test(NAME App.LearnRejectsMissingDataset COMMAND mcsda learn ${CMAKE_CURRENT_BINARY_DIR}/no-such-dataset.dat)
set_tests_properties(App.LearnRejectsMissingDataset PROPERTIES PASS_REGULAR_EXPRESSION "^mcsda learn: .*no-such-dataset.dat: cannot read the file \\(No such file or directory\\)")
add_test(NAME App.LearnRejectsMissingDatasetExitsNonZero COMMAND mcsda learn ${CMAKE_CURRENT_BINARY_DIR}/no-such-dataset.dat)
set_tests_properties(App.LearnRejectsMissingDatasetExitsNonZero PROPERTIES WILL_FAIL TRUE)
add_test(NAME App.LearnRejectsUnknownClassifier COMMAND mcsda learn data.dat --classifier svm)
set_tests_properties(App.LearnRejectsUnknownClassifier PROPERTIES PASS_REGULAR_EXPRESSION "^mcsda learn: --classifier: svm not in {tree,forest,knn,mlp} \\(see mcsda learn --help\\)\n$")


# ---- mcsda train and mcsda evaluate (Docs/MCSDA.md, "The MCSDA trainer") ----
# Killed (SIGKILL) or interrupted (Ctrl-C) mid-training and resumed: the same policy and dataset,
# byte for byte, as an uninterrupted run.
mcsda_script_test(App.TrainKilledAndResumedEqualsUninterrupted trainKillResume.sh TrainKillResume "train kill and resume: all checks passed")
mcsda_script_test(App.RenderReplayDecodesAndRejectsBadInput renderReplay.sh RenderReplay "render replay: all checks passed")
mcsda_script_test(App.ReplayPlaysInABrowser browserPlayback.sh BrowserPlayback "browser playback: all checks passed")
mcsda_script_test(App.ExperimentPipelineReusesAndResumes experimentPipeline.sh ExperimentPipeline "experiment pipeline: all checks passed")
# mcsda report's page in headless Chromium: every image loads, the video plays, no console error.
mcsda_script_test(App.ReportOpensInABrowser reportInBrowser.sh ReportInBrowser "report in browser: all checks passed")
mcsda_script_test(App.TrainLogsRollInsWhoseSearchesRender renderSearches.sh RenderSearches "render searches: all checks passed")
add_test(NAME App.TrainRejectsMalformedParameters
  COMMAND mcsda train --parameters ${CMAKE_CURRENT_SOURCE_DIR}/Data/Training/badParameters.cfg --work ${CMAKE_CURRENT_BINARY_DIR}/TrainBadParameters)
set_tests_properties(App.TrainRejectsMalformedParameters PROPERTIES PASS_REGULAR_EXPRESSION "badParameters.cfg:4: unknown attribute 'horizn'")
add_test(NAME App.TrainRejectsCorruptedCheckpoint
  COMMAND mcsda train --work ${CMAKE_CURRENT_SOURCE_DIR}/Data/Training/corrupted --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.TrainRejectsCorruptedCheckpoint PROPERTIES PASS_REGULAR_EXPRESSION "corrupted/checkpoint.dat: byte [0-9]+: checksum mismatch")
add_test(NAME App.TrainRejectsCorruptedCheckpointExitsNonZero
  COMMAND mcsda train --work ${CMAKE_CURRENT_SOURCE_DIR}/Data/Training/corrupted --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.TrainRejectsCorruptedCheckpointExitsNonZero PROPERTIES WILL_FAIL TRUE)
add_test(NAME App.EvaluateRejectsMalformedPolicy
  COMMAND mcsda evaluate ${CMAKE_CURRENT_SOURCE_DIR}/Data/Policies/malformed.cfg --baseline ${CMAKE_SOURCE_DIR}/Config/Policies/mcsdaDefender.cfg --config ${CMAKE_SOURCE_DIR}/Config)
set_tests_properties(App.EvaluateRejectsMalformedPolicy PROPERTIES PASS_REGULAR_EXPRESSION "malformed.cfg:8: ")
