# Micro-benchmarks (Google Benchmark): built with the tests, but not registered with CTest.
# Run: build/Tests/Benchmarks/mcsda_benchmarks (see Docs/Benchmarks.md).
find_package(benchmark REQUIRED)

file(GLOB MCSDA_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mcsda_benchmarks ${MCSDA_BENCHMARK_SOURCES})
target_link_libraries(mcsda_benchmarks PRIVATE mcsda_rendering mcsda_tools mcsda_host mcsda_plugin benchmark::benchmark_main)
# Unit/TemporaryFolder.h, the tests' temporary-folder helper.
target_include_directories(mcsda_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
