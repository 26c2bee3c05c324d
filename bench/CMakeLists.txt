# bench/ — the benchmark: the same scenes built against gl_compat (bench_ours) and against
# Debian's OSMesa (bench_ref), and run_bench.py, which times both in separate processes.
#
#   cmake --build BUILD --target bench    runs the full benchmark (never part of `all` or ctest),
#                                         leaving BUILD/bench/results.json, results.md, the PNG
#                                         plots, images/ (every rendered image and the truths as
#                                         PNG) and truth/ (the ground-truth cache)
#   ctest -L bench                        only the smoke test: every scene runs and prints JSON
include(${PROJECT_SOURCE_DIR}/cmake/DualBuild.cmake)

gl_compat_dual_program(bench SOURCES BenchMain.cpp Scenes.cpp SceneDesc.cpp)
# 100k triangles from immediate mode, a display list and a buffer object (ListBench.cpp; run by hand).
gl_compat_dual_program(list_bench SOURCES ListBench.cpp)

# bench_truth: the ground truth of each scene (SceneDesc.cpp evaluated in double, no GL at all)
# and the error metrics of rendered images against it; reads and writes images with OpenImageIO.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(bench_truth TruthMain.cpp Truth.cpp SceneDesc.cpp)
find_package(Threads REQUIRED)
target_link_libraries(bench_truth PRIVATE PkgConfig::OIIO Threads::Threads)
target_compile_options(bench_truth PRIVATE ${GL_COMPAT_WARNINGS})

# bench_ref does not exist in sanitizer builds or without Debian's OSMesa; run_bench.py then
# measures our side alone and says so.
set(BENCH_ARGS --ours $<TARGET_FILE:bench_ours> --truth $<TARGET_FILE:bench_truth>
    --out ${CMAKE_CURRENT_BINARY_DIR}/results.json)
set(BENCH_DEPENDS bench_ours bench_truth)
if(TARGET bench_ref)
  list(APPEND BENCH_ARGS --ref $<TARGET_FILE:bench_ref>)
  list(APPEND BENCH_DEPENDS bench_ref)
endif()
add_custom_target(bench
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.py ${BENCH_ARGS}
  DEPENDS ${BENCH_DEPENDS}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Benchmark: gl_compat against llvmpipe and softpipe, time and error against the ground truth (bench/results.md)")

# No timing in tests: this only proves the bench code still builds, runs and speaks JSON.
add_test(NAME bench_smoke
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.py $<TARGET_FILE:bench_ours>)
set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 300)
# The ground truth against closed forms (affine colour, bilinear texels): bench_truth --selftest.
add_test(NAME bench_truth_selftest COMMAND bench_truth --selftest)
set_tests_properties(bench_truth_selftest PROPERTIES LABELS bench TIMEOUT 120)
