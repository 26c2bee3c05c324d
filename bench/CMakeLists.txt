# bench/ — the benchmark: the same scenes built against gl_compat (bench_ours) and against
# Debian's OSMesa (bench_ref), and run_bench.py, which times both in separate processes.
#
#   cmake --build BUILD --target bench    runs the full benchmark (never part of `all` or ctest),
#                                         leaving BUILD/bench/results.json and results.md
#   ctest -L bench                        only the smoke test: every scene runs and prints JSON
include(${PROJECT_SOURCE_DIR}/cmake/DualBuild.cmake)

gl_compat_dual_program(bench SOURCES BenchMain.cpp Scenes.cpp)

# bench_ref does not exist in sanitizer builds or without Debian's OSMesa; run_bench.py then
# measures our side alone and says so.
set(BENCH_ARGS --ours $<TARGET_FILE:bench_ours> --out ${CMAKE_CURRENT_BINARY_DIR}/results.json)
set(BENCH_DEPENDS bench_ours)
if(TARGET bench_ref)
  list(APPEND BENCH_ARGS --ref $<TARGET_FILE:bench_ref>)
  list(APPEND BENCH_DEPENDS bench_ref)
endif()
add_custom_target(bench
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.py ${BENCH_ARGS}
  DEPENDS ${BENCH_DEPENDS}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Benchmark: gl_compat against llvmpipe and softpipe (bench/results.md)")

# No timing in tests: this only proves the bench code still builds, runs and speaks JSON.
add_test(NAME bench_smoke
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.py $<TARGET_FILE:bench_ours>)
set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
