# Editor tests (label gui): the GLFW editor under xvfb-run — it starts, renders frames, saves a
# screenshot and exits by itself; a scripted session edits, undoes, saves and reopens a preset; another
# exports a cube map, the SH irradiance and Unreal's SkyAtmosphere from File > Export's actions; another
# checks auto exposure, the viewport-framed capture and its sidecar, the histogram and false colour.
# One at a time: concurrent `xvfb-run -a` can pick the same display number.
add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE sky_test_support)

foreach(case screenshot session pipeline time_of_day presets exposure history compare browser layout)
  add_test(NAME gui.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_gui.sh" $<TARGET_FILE:skyeditor> $<TARGET_FILE:png_check>
                   "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/resources/presets" ${case})
  # Mesa's and X's libraries leave allocations at exit that are not ours; the gtests check our leaks.
  set_tests_properties(gui.${case} PROPERTIES LABELS gui SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb TIMEOUT 300
                                              ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endforeach()

# --- The editor under hostile input (tests/gui/robustness.sh): non-UTF-8 paths, name edits as undo
# steps, failing window screenshots, recent.json as a FIFO or a link to /dev/zero, sizes past the limit.
foreach(case non_utf8_paths name_is_an_edit window_screenshot_failures recent_files_not_regular sizes_past_the_limit)
  add_test(NAME gui.robust_${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness.sh" $<TARGET_FILE:skyeditor>
                   "${PROJECT_SOURCE_DIR}/resources/presets" ${case})
  set_tests_properties(gui.robust_${case} PROPERTIES LABELS gui SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb TIMEOUT 300
                                                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endforeach()
