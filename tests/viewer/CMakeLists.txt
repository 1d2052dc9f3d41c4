# tests/viewer: the viewer's parts on their own (unit: script parser, orbit camera, adaptive
# scale, time, saved scenes) and `frep view` end to end under xvfb-run (render): a scripted
# view against frep render of the saved scene on each backend, live reload, the adaptive
# scale, time, the compare view, and the exits without a display or with a bad script.
add_executable(viewer_unit_tests viewer_unit_test.cpp)
target_link_libraries(viewer_unit_tests PRIVATE frep_viewer frep_render GTest::gtest_main)
gtest_discover_tests(viewer_unit_tests PROPERTIES LABELS unit)

add_executable(viewer_session_tests viewer_session_test.cpp)
target_link_libraries(viewer_session_tests PRIVATE frep_image GTest::gtest_main)
add_dependencies(viewer_session_tests frep)
target_compile_definitions(viewer_session_tests PRIVATE FREP_BIN="$<TARGET_FILE:frep>"
  FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# Without a window: a bad script and no display.
add_test(NAME viewer_exits COMMAND viewer_session_tests --gtest_filter=ViewExit.*)
set_tests_properties(viewer_exits PROPERTIES LABELS render TIMEOUT 60)
# the window tests need a display: xvfb-run (scripts/setup.sh installs it)
find_program(XVFB_RUN xvfb-run REQUIRED)
foreach(t ScriptedView.MatchesRenderOfSavedScene/cpu ScriptedView.MatchesRenderOfSavedScene/gpu
          LiveReload.ReplaceBreakAndFix AdaptiveScale.DragThenIdle Time.TwoTimesMatchRenderParams
          CompareView.SideBySideAndDiffMatchFrepCompare Hud.CountsNanColourAsFrepRender)
  string(REPLACE "/" "_" name ${t})
  add_test(NAME viewer.${name}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
                   $<TARGET_FILE:viewer_session_tests> --gtest_filter=${t})
  set_tests_properties(viewer.${name} PROPERTIES LABELS render TIMEOUT 120
    ENVIRONMENT "LP_NUM_THREADS=2" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()
