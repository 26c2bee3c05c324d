# conformance/CMakeLists.txt — the conformance suite against OSMesa (DESIGN.md "Conformance against
# OSMesa"): conf_ours / conf_ref (the same cases, built against us and against Debian's OSMesa),
# conf_runner (renders both, compares, writes report.html and summary.json), and the CTest test.
include(${PROJECT_SOURCE_DIR}/cmake/DualBuild.cmake)

file(GLOB CONF_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.cpp)
gl_compat_dual_program(conf SOURCES Harness.cpp ${CONF_CASE_SOURCES})
# Only conformance/ (for Case.h): the reference side must see Debian's GL headers, ours sees ours
# through the gl_compat target.
target_include_directories(conf_ours PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET conf_ref)
  target_include_directories(conf_ref PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

set(CONF_OUT ${CMAKE_BINARY_DIR}/conformance)
set(CONF_MANIFESTS
  --tolerances ${CMAKE_CURRENT_SOURCE_DIR}/tolerances.txt
  --xfail ${CMAKE_CURRENT_SOURCE_DIR}/expected_failures.txt)

if(TARGET conf_ref)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  file(GLOB CONF_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runner_*.cpp)
  add_executable(conf_runner Runner.cpp ${CONF_RUNNER_SOURCES})
  target_link_libraries(conf_runner PRIVATE PkgConfig::OIIO)
  target_compile_options(conf_runner PRIVATE ${GL_COMPAT_WARNINGS})

  # The gate: llvmpipe as shipped against our llvmpipe profile. Second opinions (softpipe,
  # GALLIVM_PERF=no_aos_sampling) are slow and never gate: scripts/report.sh runs them.
  add_test(NAME conformance
    COMMAND conf_runner --ours $<TARGET_FILE:conf_ours> --ref $<TARGET_FILE:conf_ref>
            --out ${CONF_OUT} --ours-env GL_COMPAT_PROFILE=llvmpipe ${CONF_MANIFESTS}
            --opinion ours-exact:GL_COMPAT_PROFILE=exact)
  set_tests_properties(conformance PROPERTIES LABELS conformance TIMEOUT 3600)
else()
  # Sanitizer (or reference-less) build: no conf_ref to compare against. Render all our cases
  # under ASan/UBSan and fail on any crash, sanitizer report or non-zero exit.
  add_test(NAME conformance_ours_sanitized
    COMMAND ${CMAKE_COMMAND} -E env GL_COMPAT_PROFILE=llvmpipe
            sh -c "d=$(mktemp -d) && \"$0\" \"$d\"; rc=$?; rm -rf \"$d\"; exit $rc" $<TARGET_FILE:conf_ours>)
  set_tests_properties(conformance_ours_sanitized PROPERTIES LABELS conformance TIMEOUT 3600)
endif()
