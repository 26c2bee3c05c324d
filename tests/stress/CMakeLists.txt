# tests/stress/ — the `stress` label (issue 5): watertightness at 10^6 triangles, extreme
# coordinates, far texture coordinates, LOD extremes, huge and tiny textures and viewports,
# degenerate input and NaN/Inf everywhere, a grazing-angle plane against double precision.
# GoogleTest against gl_compat_static like tests/unit (it reuses tests/unit/GLTestUtil.h);
# each test is its own ctest. Budget: < 2 min Release, < 5 min under ASan+UBSan.
file(GLOB GL_COMPAT_STRESS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The bench scenes are plain GL code: SimdLevelStressTest renders them at every SIMD level.
add_executable(gl_compat_stress_tests ${GL_COMPAT_STRESS_TESTS}
               ${PROJECT_SOURCE_DIR}/bench/Scenes.cpp ${PROJECT_SOURCE_DIR}/bench/SceneDesc.cpp)
target_link_libraries(gl_compat_stress_tests PRIVATE gl_compat_static GTest::gtest_main Threads::Threads)
target_include_directories(gl_compat_stress_tests PRIVATE ${PROJECT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/tests/unit ${PROJECT_SOURCE_DIR}/bench)
target_compile_options(gl_compat_stress_tests PRIVATE ${GL_COMPAT_WARNINGS})
include(GoogleTest)
gtest_discover_tests(gl_compat_stress_tests PROPERTIES LABELS stress TIMEOUT 300 DISCOVERY_TIMEOUT 60)
