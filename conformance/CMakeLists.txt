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

  # Program mode (issue 8): the GLUT demos of programs/programs.txt, headless on both sides, each
  # frame a case (runner_programs.cpp). conf_glinfo_{ours,ref} tell the runner both sides' GL
  # version and extensions, for the reference's MESA_*_OVERRIDE. The demos (demo_NAME and
  # demo_NAME_ref, demos/) need the reference GLUT of tests/glut.
  set(CONF_PROGRAMS)
  if(TARGET glut_ref)
    gl_compat_dual_program(conf_glinfo SOURCES programs/GlInfo.cpp)
    # Preloaded into our side's programs: their frames' near-edge masks (programs/EdgeShim.cpp).
    add_library(conf_program_edges MODULE programs/EdgeShim.cpp)
    target_link_libraries(conf_program_edges PRIVATE gl_compat gl_compat_glut ${CMAKE_DL_LIBS})
    target_compile_options(conf_program_edges PRIVATE ${GL_COMPAT_WARNINGS})
    set_target_properties(conf_program_edges PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set(CONF_PROGRAMS --programs ${CMAKE_CURRENT_SOURCE_DIR}/programs/programs.txt
        --program-dir $<TARGET_FILE_DIR:conf_glinfo_ours> --program-dir ${CMAKE_BINARY_DIR}/demos)
  endif()
  # The gate: llvmpipe as shipped against our llvmpipe profile. Second opinions (softpipe,
  # GALLIVM_PERF=no_aos_sampling) are slow and never gate: scripts/report.sh runs them.
  add_test(NAME conformance
    COMMAND conf_runner --ours $<TARGET_FILE:conf_ours> --ref $<TARGET_FILE:conf_ref>
            --out ${CONF_OUT} --ours-env GL_COMPAT_PROFILE=llvmpipe ${CONF_MANIFESTS}
            --opinion ours-exact:GL_COMPAT_PROFILE=exact ${CONF_PROGRAMS})
  set_tests_properties(conformance PROPERTIES LABELS conformance TIMEOUT 3600)
  if(CONF_PROGRAMS)
    # A malformed program manifest is refused (exit 2) before anything runs.
    add_test(NAME conformance_programs_manifest
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_manifest_errors.sh $<TARGET_FILE:conf_runner>
              ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/programs_manifest)
    set_tests_properties(conformance_programs_manifest PROPERTIES LABELS conformance TIMEOUT 60)
  endif()
else()
  # Sanitizer (or reference-less) build: no conf_ref to compare against. Render all our cases
  # under ASan/UBSan and fail on any crash, sanitizer report or non-zero exit.
  add_test(NAME conformance_ours_sanitized
    COMMAND ${CMAKE_COMMAND} -E env GL_COMPAT_PROFILE=llvmpipe
            sh -c "d=$(mktemp -d) && \"$0\" \"$d\"; rc=$?; rm -rf \"$d\"; exit $rc" $<TARGET_FILE:conf_ours>)
  set_tests_properties(conformance_ours_sanitized PROPERTIES LABELS conformance TIMEOUT 3600)
endif()
