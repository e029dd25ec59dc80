# Command-line tests (ctest -L cli): run the skyeditor binary through expect.sh, which checks the
# exit code and regexes on the output: expect.sh EXIT_CODE REGEX... -- COMMAND ARGS...
set(SKY_EXPECT "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh")
set(SKY_CLI_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(sky_cli_test name)
  add_test(NAME cli.${name} COMMAND bash "${SKY_EXPECT}" ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

set(SKY_BIN $<TARGET_FILE:skyeditor>)
string(REPLACE "." "\\." SKY_VERSION_REGEX "${PROJECT_VERSION}")

# The runner itself must be able to fail.
sky_cli_test(expect_detects_wrong_exit_code 0 "!unused" -- false)
sky_cli_test(expect_detects_missing_output 0 "never printed" -- true)
sky_cli_test(expect_detects_forbidden_output 0 "!hello" -- echo hello)
set_tests_properties(cli.expect_detects_wrong_exit_code cli.expect_detects_missing_output
                     cli.expect_detects_forbidden_output PROPERTIES WILL_FAIL TRUE)

# Global behaviour.
# Without a command the editor opens; without a display it says how to get one and exits 1.
sky_cli_test(no_arguments_opens_editor_needs_display 1 "cannot open a window" "xvfb-run" -- env -u DISPLAY -u WAYLAND_DISPLAY ${SKY_BIN})
sky_cli_test(help_lists_commands 0 "^Usage: skyeditor" "^ +validate " "^ +presets " "^ +render " "^ +bench " -- ${SKY_BIN} --help)
sky_cli_test(help 0 "^Usage: skyeditor" "validate" "presets" -- ${SKY_BIN} --help)
sky_cli_test(version 0 "^skyeditor ${SKY_VERSION_REGEX}$" -- ${SKY_BIN} --version)
sky_cli_test(unknown_option 2 "--frobnicate" -- ${SKY_BIN} --frobnicate)
sky_cli_test(unknown_subcommand 2 "frobnicate.*not a command" -- ${SKY_BIN} frobnicate)
sky_cli_test(editor_missing_preset 1 "missing.json" -- env -u DISPLAY ${SKY_BIN} missing.json)
sky_cli_test(editor_invalid_preset 1 "/mie/g" -- env -u DISPLAY ${SKY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_g.json)
sky_cli_test(editor_screenshot_needs_frames 2 "--screenshot needs --frames" -- ${SKY_BIN} --screenshot x.png)
sky_cli_test(editor_bad_size 2 "--size" -- ${SKY_BIN} --size 10x10)

# validate
sky_cli_test(validate_help 0 "^Usage: skyeditor validate" "FILE" -- ${SKY_BIN} validate --help)
sky_cli_test(validate_without_files 2 "required" -- ${SKY_BIN} validate)
sky_cli_test(validate_unknown_option 2 "--strictest" -- ${SKY_BIN} validate --strictest ${SKY_CLI_DATA}/broken.json)
sky_cli_test(validate_broken 1
  "broken\\.json: error: /mie/g: must be in \\[-0\\.999, 0\\.999\\], got 1\\.2$"
  "broken\\.json: error: /sun/elevation_deg: must be a number, got \"abc\"$"
  "broken\\.json: error: /sun/irradiance: must be an array of 3 numbers"
  "broken\\.json: error: /render/tonemap: must be one of \"aces\", \"reinhard\", \"none\", got \"filmic\"$"
  "!broken\\.json: ok"
  -- ${SKY_BIN} validate ${SKY_CLI_DATA}/broken.json)
sky_cli_test(validate_truncated 1 "truncated\\.json: error: line 4, column [0-9]+: " "!: ok$"
  -- ${SKY_BIN} validate ${SKY_CLI_DATA}/truncated.json)
sky_cli_test(validate_warning_only_is_ok 0
  "unknown_key\\.json: warning: /sun/color_temperature_k: unknown key" "unknown_key\\.json: ok$"
  -- ${SKY_BIN} validate ${SKY_CLI_DATA}/unknown_key.json)
sky_cli_test(validate_missing_file 1
  "/nonexistent-skyeditor-dir/preset\\.json: error: .*/nonexistent-skyeditor-dir/preset\\.json.*No such file"
  -- ${SKY_BIN} validate /nonexistent-skyeditor-dir/preset.json)
sky_cli_test(validate_reports_each_file 1 "unknown_key\\.json: ok$" "broken\\.json: error: " "!broken\\.json: ok"
  -- ${SKY_BIN} validate ${SKY_CLI_DATA}/unknown_key.json ${SKY_CLI_DATA}/broken.json)
sky_cli_test(validate_unknown_builtin 1 "builtin:venus: error: .*earth-clear"
  -- ${SKY_BIN} validate builtin:venus)

# presets, and each resource file through validate (as a file and as builtin:NAME)
sky_cli_test(presets_help 0 "^Usage: skyeditor presets" -- ${SKY_BIN} presets --help)
sky_cli_test(presets_print 0 "\"format\": \"skyeditor-preset\"" "\"name\": \"Mars\"" -- ${SKY_BIN} presets --print mars)
sky_cli_test(presets_print_unknown 1 "venus" -- ${SKY_BIN} presets --print venus)
file(GLOB SKY_PRESET_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/presets/*.json")
list(LENGTH SKY_PRESET_FILES SKY_PRESET_COUNT)
if(NOT SKY_PRESET_COUNT EQUAL 6)
  message(FATAL_ERROR "expected the six built-in presets under resources/presets, found ${SKY_PRESET_COUNT}")
endif()
foreach(file IN LISTS SKY_PRESET_FILES)
  get_filename_component(stem "${file}" NAME_WE)
  sky_cli_test(presets_lists_${stem} 0 "^${stem} +[^ ]" -- ${SKY_BIN} presets)
  sky_cli_test(validate_file_${stem} 0 "${stem}\\.json: ok$" "!error|warning" -- ${SKY_BIN} validate "${file}")
  sky_cli_test(validate_builtin_${stem} 0 "^builtin:${stem}: ok$" "!error|warning"
    -- ${SKY_BIN} validate builtin:${stem})
endforeach()

# render: files of each format (GL tests: skipped when no OpenGL context can be made), and failures
# that leave no file.
set(SKY_RENDER_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/render_check.sh")
function(sky_render_test name)
  add_test(NAME cli.render_${name} COMMAND bash "${SKY_RENDER_CHECK}" ${SKY_BIN} ${ARGN})
  set_tests_properties(cli.render_${name} PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
endfunction()
sky_render_test(png png 64 36 0 builtin:earth-clear)
sky_render_test(hdr hdr 48 24 0 builtin:earth-clear --projection equirect)
sky_render_test(exr exr 48 24 0 builtin:earth-clear --projection equirect)
sky_render_test(set_sun_elevation png 32 16 0 builtin:earth-sunset --set /sun/elevation_deg=5 --set /render/tonemap=reinhard)
sky_render_test(bad_g_leaves_no_file png 32 16 1 builtin:earth-clear --set /mie/g=2)
sky_render_test(bad_preset_leaves_no_file png 32 16 1 ${SKY_CLI_DATA}/broken.json)
sky_cli_test(render_help 0 "^Usage: skyeditor render" "--projection" "--set" -- ${SKY_BIN} render --help)
sky_cli_test(render_bad_preset 1 "broken\\.json: error: /mie/g: must be in \\[-0\\.999, 0\\.999\\], got 1\\.2$"
  -- ${SKY_BIN} render ${SKY_CLI_DATA}/broken.json -o x.png)
sky_cli_test(render_unknown_option 2 "--frobnicate" -- ${SKY_BIN} render builtin:earth-clear -o x.png --frobnicate)
sky_cli_test(render_missing_output 2 "output" -- ${SKY_BIN} render builtin:earth-clear)
sky_cli_test(render_bad_projection 2 "projection" -- ${SKY_BIN} render builtin:earth-clear -o x.png --projection fisheye)
sky_cli_test(render_bad_width 2 "width" -- ${SKY_BIN} render builtin:earth-clear -o x.png --width 0)
sky_cli_test(render_set_without_equals 2 "--set /mie/g: expected /json/pointer=value"
  -- ${SKY_BIN} render builtin:earth-clear -o x.png --set /mie/g)
sky_cli_test(render_set_out_of_range 1 "error: /mie/g: must be in \\[-0\\.999, 0\\.999\\], got 2$"
  -- ${SKY_BIN} render builtin:earth-clear -o x.png --set /mie/g=2)
sky_cli_test(render_set_unknown_field 1 "error: /mie/gg: no such preset field"
  -- ${SKY_BIN} render builtin:earth-clear -o x.png --set /mie/gg=0.5)
sky_cli_test(render_set_bare_word 1 "error: /sun/elevation_deg: must be a number, got \"high\""
  -- ${SKY_BIN} render builtin:earth-clear -o x.png --set /sun/elevation_deg=high)
sky_cli_test(render_unknown_extension 1 "x\\.jpg: unknown image extension" -- ${SKY_BIN} render builtin:earth-clear -o x.jpg)
sky_cli_test(render_unwritable 1 "/nonexistent-skyeditor-dir/x\\.png: .*No such file"
  -- ${SKY_BIN} render builtin:earth-clear -o /nonexistent-skyeditor-dir/x.png --width 16 --height 8)
set_tests_properties(cli.render_unwritable PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
sky_cli_test(render_reports_what_it_rendered 0 "^rendered builtin:earth-clear: 8x4 perspective, method raymarch"
  "^GPU: terrain .*, sky .*, tonemap.*, aerial_composite" "^passes: ran terrain_shadow transmittance_lut sky_irradiance_lut terrain aerial_composite sky antialias tonemap. skipped multiple_scattering_lut" "^GL_RENDERER: "
  -- bash ${SKY_RENDER_CHECK} ${SKY_BIN} png 8 4 0 builtin:earth-clear --set /render/method=raymarch)
set_tests_properties(cli.render_reports_what_it_rendered PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
sky_cli_test(render_reports_the_lut_passes 0 "^rendered builtin:earth-clear: 8x4 perspective, method lut"
  "^GPU: terrain .*, sky .*, tonemap .*, transmittance_lut "
  "^passes: ran terrain_shadow transmittance_lut (multiple_scattering_lut sky_irradiance_lut ){3}sky_view_lut aerial_perspective terrain aerial_composite sky antialias tonemap. skipped exposure. variant lut sky.*SKY_VIEW_LUT"
  -- bash ${SKY_RENDER_CHECK} ${SKY_BIN} png 8 4 0 builtin:earth-clear --set /render/method=lut)
set_tests_properties(cli.render_reports_the_lut_passes PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
# Equirect images draw no terrain, and say so; with terrain off there is no terrain timing.
sky_cli_test(render_equirect_notes_no_terrain 0 "note: equirect images draw no terrain" "^GPU: sky .*, tonemap"
  -- bash ${SKY_RENDER_CHECK} ${SKY_BIN} png 8 4 0 builtin:earth-clear --projection equirect)
set_tests_properties(cli.render_equirect_notes_no_terrain PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
sky_cli_test(render_terrain_off_has_no_terrain_pass 0 "^GPU: sky .*, tonemap" "!^GPU:.*terrain"
  -- bash ${SKY_RENDER_CHECK} ${SKY_BIN} png 8 4 0 builtin:earth-clear --set /terrain/enabled=false)
set_tests_properties(cli.render_terrain_off_has_no_terrain_pass PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
# --set takes one value per use, anywhere on the line, and every use applies.
sky_render_test(set_before_preset png 8 4 0 --set /sun/elevation_deg=5 builtin:earth-clear --set /mie/g=0.7)
sky_cli_test(render_every_set_applies 1 "error: /mie/g: must be in"
  -- ${SKY_BIN} render builtin:earth-clear -o x.png --set /sun/elevation_deg=5 --set /mie/g=2)

# The linear outputs decoded: pixels against the CPU oracle with the same overrides (HDR's RGBE keeps 8
# bits of mantissa: measured worst 0.81 %, held at 1.5 %; EXR is float: held at 3x the measured worst probe,
# 0.077 % for earth-clear, 0.148 % with the sun moved, 0.47 % for the hazy sky with g = 0.5), an
# irradiance override that scales every pixel and nothing else, a sun disk that changes its own pixels
# and no others.
add_executable(linear_image_check linear_image_check.cpp ${PROJECT_SOURCE_DIR}/tests/app/stb_image_impl.cpp)
find_package(tinyexr REQUIRED)
target_link_libraries(linear_image_check PRIVATE sky::renderer sky::presets tinyexr::tinyexr)
set(SKY_LINEAR_CHECK bash "${CMAKE_CURRENT_SOURCE_DIR}/linear_check.sh" ${SKY_BIN} $<TARGET_FILE:linear_image_check>)
function(sky_linear_test name)
  add_test(NAME cli.render_linear_${name} COMMAND ${SKY_LINEAR_CHECK} ${ARGN})
  set_tests_properties(cli.render_linear_${name} PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
endfunction()
sky_linear_test(hdr_matches_reference reference hdr 0.015 builtin:earth-clear)
sky_linear_test(exr_matches_reference reference exr 0.0025 builtin:earth-clear)
sky_linear_test(exr_set_sun_matches_reference reference exr 0.0045 builtin:earth-clear --set /sun/elevation_deg=5
  --set /sun/azimuth_deg=120)
sky_linear_test(exr_set_mie_matches_reference reference exr 0.014 builtin:earth-hazy --set /mie/g=0.5)
sky_linear_test(set_irradiance_scales_every_pixel scaled)
sky_linear_test(set_sun_disk_changes_only_the_disk_raymarch disk raymarch)
sky_linear_test(set_sun_disk_changes_only_the_disk_lut disk lut)

# bench: the JSON report (GL tests: skipped when no OpenGL context can be made), and its usage errors.
set(SKY_BENCH_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/bench_check.sh")
function(sky_bench_test name)
  add_test(NAME cli.bench_${name} COMMAND bash "${SKY_BENCH_CHECK}" ${SKY_BIN} ${ARGN})
  set_tests_properties(cli.bench_${name} PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
endfunction()
sky_bench_test(json raymarch builtin:earth-clear --width 32 --height 16 --frames 3 --warmup 1
  --set /render/method=raymarch)
sky_bench_test(json_light_off raymarch builtin:earth-clear --width 32 --height 16 --frames 2 --warmup 0
  --set /render/method=raymarch --set /render/light_samples=0)
sky_bench_test(floor floor --floor --width 32 --height 16 --frames 3)
sky_bench_test(pass_wall lut builtin:earth-clear --width 48 --height 27 --frames 1 --warmup 1 --pass-wall)
sky_bench_test(json_lut lut builtin:earth-clear --width 32 --height 16 --frames 2 --warmup 1)
sky_bench_test(json_lut_cold lut builtin:earth-clear --width 32 --height 16 --frames 2 --warmup 0 --cold
  --set /render/method=lut)
# A lut frame with nothing changed runs no LUT pass (bench_check.sh checks --cold frames run them).
sky_cli_test(bench_text_reports_the_last_frame 0 "^bench builtin:earth-clear: 16x8 perspective, method lut"
  "^last frame: ran terrain aerial_composite sky antialias tonemap. skipped terrain_shadow transmittance_lut multiple_scattering_lut sky_irradiance_lut sky_view_lut aerial_perspective exposure. variant lut "
  -- ${SKY_BIN} bench builtin:earth-clear --width 16 --height 8 --frames 1 --warmup 1 --set /render/method=lut)
set_tests_properties(cli.bench_text_reports_the_last_frame PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
sky_cli_test(bench_json_passes 0 "\"sky\": " "\"tonemap\": " "\"light_samples\": 4" "\"view_samples\": 16"
  -- ${SKY_BIN} bench builtin:earth-clear --width 16 --height 8 --frames 1 --json
  --set /render/method=raymarch --set /render/view_samples=16 --set /render/light_samples=4)
set_tests_properties(cli.bench_json_passes PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
sky_cli_test(bench_text 0 "^bench builtin:earth-clear: 16x8 perspective, method raymarch" "^frame \\(GPU, median\\): "
  "^passes \\(GPU, median\\): aerial_composite .*sky .*terrain .*tonemap" "^GL_RENDERER: "
  -- ${SKY_BIN} bench builtin:earth-clear --width 16 --height 8 --frames 2 --set /render/method=raymarch)
set_tests_properties(cli.bench_text PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
sky_cli_test(bench_help 0 "^Usage: skyeditor bench" "--frames" "--floor" "--json" -- ${SKY_BIN} bench --help)
sky_cli_test(bench_zero_frames 2 "frames" -- ${SKY_BIN} bench builtin:earth-clear --frames 0)
sky_cli_test(bench_negative_warmup 2 "warmup" -- ${SKY_BIN} bench builtin:earth-clear --warmup -1)
sky_cli_test(bench_without_preset 2 "a PRESET is required \\(or --floor\\)" -- ${SKY_BIN} bench)
sky_cli_test(bench_bad_preset 1 "broken\\.json: error: /mie/g: must be in \\[-0\\.999, 0\\.999\\], got 1\\.2$"
  -- ${SKY_BIN} bench ${SKY_CLI_DATA}/broken.json)
sky_cli_test(bench_unknown_builtin 1 "builtin:venus: error: " -- ${SKY_BIN} bench builtin:venus --json)
sky_cli_test(bench_set_out_of_range 1 "error: /mie/g: must be in \\[-0\\.999, 0\\.999\\], got 2$"
  -- ${SKY_BIN} bench builtin:earth-clear --set /mie/g=2)
sky_cli_test(bench_set_without_equals 2 "--set /mie/g: expected /json/pointer=value"
  -- ${SKY_BIN} bench builtin:earth-clear --set /mie/g)
sky_cli_test(bench_unknown_option 2 "--frobnicate" -- ${SKY_BIN} bench builtin:earth-clear --frobnicate)

# report: a small sweep (CSV rows, errors falling, deterministic error columns, the plot) and the
# stability suite at a small size (no non-finite pixel, no failed case, each figure as documented), the
# documented LUT errors of docs/performance.md; usage errors.
set(SKY_REPORT_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/report_check.sh")
set(SKY_REPORT_ARGS_sweep "")
set(SKY_REPORT_ARGS_stability "${SKY_CLI_DATA}/stability_documented.csv")
set(SKY_REPORT_ARGS_documented "${PROJECT_SOURCE_DIR}/docs/performance.md")
foreach(mode sweep stability documented)
  add_test(NAME cli.report_${mode}
           COMMAND bash "${SKY_REPORT_CHECK}" ${SKY_BIN} $<TARGET_FILE:png_check> ${mode} ${SKY_REPORT_ARGS_${mode}})
  set_tests_properties(cli.report_${mode} PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}"
                                                     TIMEOUT 600)
endforeach()
sky_cli_test(report_needs_preset 2 "a PRESET is required" -- ${SKY_BIN} report -o x)
sky_cli_test(report_stability_takes_no_preset 2 "--stability runs its own suite" -- ${SKY_BIN} report builtin:earth-clear --stability -o x)
sky_cli_test(report_bad_multiple_scattering 2 "multiple-scattering" -- ${SKY_BIN} report builtin:earth-clear -o x --multiple-scattering maybe)
sky_cli_test(report_unwritable 1 "/proc/skyeditor-report: cannot create the output folder" -- ${SKY_BIN} report builtin:earth-clear -o /proc/skyeditor-report)

# Without an OpenGL context (the EGL vendor library hidden): the GL gtests skip (77), or fail under
# SKY_REQUIRE_GL=1 as CI runs them; skyeditor says so and exits 1.
set(SKY_NO_EGL __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent-skyeditor-egl.json)
sky_cli_test(gl_tests_skip_without_context 77 "skipping the GL tests"
  -- env -u SKY_REQUIRE_GL ${SKY_NO_EGL} $<TARGET_FILE:sky_gl_tests> --gtest_filter=GpuTimerTest.MisuseThrows)
sky_cli_test(gl_tests_fail_without_context_when_required 1 "SKY_REQUIRE_GL=1 and the GL tests cannot run"
  -- env SKY_REQUIRE_GL=1 ${SKY_NO_EGL} $<TARGET_FILE:sky_gl_tests> --gtest_filter=GpuTimerTest.MisuseThrows)
sky_cli_test(render_without_context 1 "skyeditor render: no OpenGL context"
  -- env ${SKY_NO_EGL} ${SKY_BIN} render builtin:earth-clear -o x.png --width 8 --height 4)
set_tests_properties(cli.gl_tests_skip_without_context cli.gl_tests_fail_without_context_when_required
                     cli.render_without_context PROPERTIES LABELS "cli;gl")

# The GL commands leave llvmpipe's worker threads running at exit (the EGL display is shared and not
# terminated); LeakSanitizer's exit-time stop-the-world can crash on them ("Tracer caught signal 11"),
# seen once in a sanitizer run. Leaks in our GL code are still checked in-process by the gl gtests.
get_property(sky_cli_tests DIRECTORY PROPERTY TESTS)
foreach(test IN LISTS sky_cli_tests)
  get_test_property(${test} LABELS labels)
  if("gl" IN_LIST labels)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endforeach()


# render --sweep (tests/cli/sweep_check.sh): frames, progress, LUT reuse, and the usage errors (exit 2,
# naming the bad part, before any GL work or file).
foreach(case sun atmosphere time_of_day)
  add_test(NAME cli.render_sweep_${case} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sweep_check.sh" ${SKY_BIN} ${case})
  set_tests_properties(cli.render_sweep_${case} PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}")
endforeach()
sky_cli_test(render_sweep_help 0 "--sweep POINTER=FROM:TO:COUNT" -- ${SKY_BIN} render --help)
sky_cli_test(render_sweep_unknown_pointer 2 "^skyeditor render: --sweep: /mie/gg: is not a numeric preset field"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /mie/gg=0:1:3 -o "f_%d.png")
sky_cli_test(render_sweep_not_a_number 2 "--sweep: /render/method: is not a number"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /render/method=0:1:3 -o "f_%d.png")
sky_cli_test(render_sweep_out_of_range 2 "--sweep: /mie/g: TO 2 is outside the field's range \\[-0\\.999, 0\\.999\\]"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /mie/g=0:2:3 -o "f_%d.png")
sky_cli_test(render_sweep_bad_count 2 "--sweep: /sun/elevation_deg: COUNT must be a whole number from 1 to 100000, got \"2.5\""
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10:2.5 -o "f_%d.png")
sky_cli_test(render_sweep_missing_parts 2 "--sweep: \"/sun/elevation_deg=0:10\": expected FROM:TO:COUNT"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10 -o "f_%d.png")
sky_cli_test(render_sweep_needs_index 2 "--sweep: -o \"f.png\": a sequence needs exactly one frame index"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10:2 -o f.png)
sky_cli_test(render_sweep_bad_index 2 "--sweep: -o \"f_%s.png\": the frame index must be %d, %Nd or %0Nd"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10:2 -o "f_%s.png")
sky_cli_test(render_sweep_two_indices 2 "found 2"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10:2 -o "f_%d_%d.png")
sky_cli_test(render_sweep_bad_extension 2 "--sweep: -o \"f_%d.gif\": unknown image extension"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10:2 -o "f_%d.gif")
sky_cli_test(render_sweep_no_cube 2 "--sweep: a sequence is perspective or equirect frames, not --projection cube"
  -- ${SKY_BIN} render builtin:earth-clear --sweep /sun/elevation_deg=0:10:2 -o "f_%d.png" --projection cube)

# --- Hostile input (tests/cli/hostile_check.sh): deep --set values, huge numbers, non-decimal integers,
# image-size limits, non-regular files for every reader, script arguments outer and inside expect-fail,
# NUL and UTF-16 text, a read-only -o target. Each case asserts the exit code and the message.
set(SKY_HOSTILE_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/hostile_check.sh")
# The GL skip pattern: SKY_GL_SKIP_OUTPUT where the tree defines it (empty under SKY_REQUIRE_GL=1).
if(DEFINED SKY_GL_SKIP_OUTPUT)
  set(sky_reliability_gl_skip "${SKY_GL_SKIP_OUTPUT}")
else()
  set(sky_reliability_gl_skip "no OpenGL context")
endif()
foreach(case deep_set_value set_huge_number integers_are_decimal size_limits presets_print_empty
             validate_nul_and_utf16 readers_refuse_non_regular_files script_arguments)
  add_test(NAME cli.hostile_${case} COMMAND bash "${SKY_HOSTILE_CHECK}" ${SKY_BIN} ${case})
  set_tests_properties(cli.hostile_${case} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
add_test(NAME cli.hostile_render_read_only_target COMMAND bash "${SKY_HOSTILE_CHECK}" ${SKY_BIN} render_read_only_target)
set_tests_properties(cli.hostile_render_read_only_target PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${sky_reliability_gl_skip}"
                                                                    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
# A signal during render's write (tests/cli/signal_check.sh): no temporary file, the old target, the signal's status.
foreach(sig TERM HUP)
  add_test(NAME cli.signal_${sig}_during_write COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/signal_check.sh" ${SKY_BIN} ${sig})
  set_tests_properties(cli.signal_${sig}_during_write PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${sky_reliability_gl_skip}"
                                                                 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endforeach()

# Pipelines outside the editor (docs/cli.md): skyeditor test (exit codes, baselines, sidecar tolerances,
# JUnit XML read back with xmllint), cube maps (files and layout; pixels against the CPU oracle through each
# texel's direction, so a misplaced or mirrored face fails), and their usage errors.
set(SKY_PIPELINE_CHECK bash "${CMAKE_CURRENT_SOURCE_DIR}/pipeline_check.sh" ${SKY_BIN})
target_link_libraries(linear_image_check PRIVATE sky::io)
set(sky_pipeline_gl_tests)
function(sky_pipeline_gl_test name)
  add_test(NAME cli.${name} COMMAND ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}"
                                              ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endfunction()
sky_pipeline_gl_test(test_flow ${SKY_PIPELINE_CHECK} test-flow)
sky_pipeline_gl_test(render_cube_files ${SKY_PIPELINE_CHECK} cube-files)
sky_pipeline_gl_test(render_linear_cube_exr_matches_reference ${SKY_LINEAR_CHECK} cube exr 0.0025 builtin:earth-clear
                     --set /sun/azimuth_deg=120 --set /sun/elevation_deg=20)
sky_pipeline_gl_test(render_linear_cube_hdr_matches_reference ${SKY_LINEAR_CHECK} cube hdr 0.015 builtin:earth-sunset)
# A baseline approved under GL 4.5 passes under Mesa capped at GL 3.3 (the default tolerances).
sky_pipeline_gl_test(test_passes_across_gl_versions bash -c
  "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && \"$0\" test builtin:earth-sunset --width 48 --height 27 --baseline $d --update && MESA_GL_VERSION_OVERRIDE=3.3 \"$0\" test builtin:earth-sunset --width 48 --height 27 --baseline $d"
  ${SKY_BIN})
sky_cli_test(test_help 0 "^Usage: skyeditor test" "--baseline" "--update" "--junit" "--max-p99" -- ${SKY_BIN} test --help)
sky_cli_test(test_needs_baseline 2 "--baseline.*required" -- ${SKY_BIN} test builtin:earth-clear)
sky_cli_test(test_needs_preset 2 "presets.*required" -- ${SKY_BIN} test --baseline x)
sky_cli_test(test_bad_tolerance 2 "--max-p99" -- ${SKY_BIN} test builtin:earth-clear --baseline x --max-p99 -1)
sky_cli_test(test_zero_floor 2 "--floor must be > 0" -- ${SKY_BIN} test builtin:earth-clear --baseline x --floor 0)
sky_cli_test(test_shared_baseline_name 2 "would share the baseline a\\.exr" -- ${SKY_BIN} test x/a.json y/a.json --baseline x)
sky_cli_test(test_bad_set 2 "--set /mie/g: expected /json/pointer=value" -- ${SKY_BIN} test builtin:earth-clear --baseline x --set /mie/g)
sky_cli_test(test_cube_is_not_offered 2 "projection" -- ${SKY_BIN} test builtin:earth-clear --baseline x --projection cube)
sky_cli_test(render_cube_needs_square 2 "faces are square" -- ${SKY_BIN} render builtin:earth-clear -o x.png --projection cube --width 16 --height 8)
sky_cli_test(render_bad_cube_layout 2 "cube-layout" -- ${SKY_BIN} render builtin:earth-clear -o x.png --projection cube --cube-layout sphere)
# export-sh (literal brackets in the regexes are '.': an unbalanced [ would join CMake list items): the
# document and its conventions; a black atmosphere over a black ground has no irradiance;
# usage errors and an unwritable output.
set(SKY_BLACK_SKY --set /rayleigh/scattering_per_km=[0,0,0] --set /mie/scattering_per_km=[0,0,0]
                  --set /planet/ground_albedo=[0,0,0])
sky_cli_test(export_sh_prints_json 0 "\"format\": \"skyeditor-sh-irradiance\"" "\"preset\": \"builtin:earth-clear\""
  "\"irradiance_is\": \".*pi/4" "^  \"irradiance\": .$" "^    .0\\.[0-9]+, 0\\.[0-9]+, 0\\.[0-9]+.,$"
  -- ${SKY_BIN} export-sh builtin:earth-clear --map-width 32)
sky_cli_test(export_sh_black_sky_is_zero 0 "^    .0, 0, 0.,?$" "!^    .-?[0-9.]*[1-9]"
  -- ${SKY_BIN} export-sh builtin:earth-clear --map-width 32 ${SKY_BLACK_SKY})
sky_cli_test(export_sh_to_file 0 "^wrote .*sh\\.json \\(order-2 SH irradiance, JSON\\)$"
  -- bash -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && \"$0\" export-sh builtin:mars --map-width 16 -o $d/sh.json && grep -q skyeditor-sh-irradiance $d/sh.json" ${SKY_BIN})
sky_cli_test(export_sh_unwritable 1 "/nonexistent-skyeditor-dir/sh\\.json: .*No such file"
  -- ${SKY_BIN} export-sh builtin:earth-clear --map-width 16 -o /nonexistent-skyeditor-dir/sh.json)
set_tests_properties(cli.export_sh_prints_json cli.export_sh_black_sky_is_zero cli.export_sh_to_file
                     cli.export_sh_unwritable PROPERTIES LABELS "cli;gl" SKIP_REGULAR_EXPRESSION "${SKY_GL_SKIP_OUTPUT}"
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
sky_cli_test(export_sh_bad_preset 1 "broken\\.json: error: /mie/g" -- ${SKY_BIN} export-sh ${SKY_CLI_DATA}/broken.json)
sky_cli_test(export_sh_needs_preset 2 "preset.*required" -- ${SKY_BIN} export-sh)
sky_cli_test(export_sh_bad_width 2 "map-width" -- ${SKY_BIN} export-sh builtin:earth-clear --map-width 2)
# export --format unreal / unreal-python (GL-free): the T3D block on stdout, warnings and notes on stderr,
# the script, a file written, exit codes.
sky_cli_test(export_unreal 0 "^Begin Object Class=/Script/Engine\\.SkyAtmosphereComponent " "^   BottomRadius=6360\\.0+$"
  "^   RayleighScatteringScale=0\\.0331000000$" "^   MieAnisotropy=0\\.8000000000$" "^End Object$"
  "builtin:earth-clear: warning: mie\\.phase: the preset uses Cornette-Shanks" "builtin:earth-clear: note: sun: "
  -- ${SKY_BIN} export builtin:earth-clear --format unreal)
sky_cli_test(export_unreal_set 0 "^   MieAnisotropy=0\\.5000000000$" "!Cornette-Shanks"
  -- ${SKY_BIN} export builtin:earth-clear --format unreal --set /mie/g=0.5 --set /mie/phase=henyey-greenstein)
sky_cli_test(export_unreal_python 0 "^import unreal$" "\"mie_anisotropy\": 0\\.8000000000," "set_editor_property\\(name, value\\)"
  -- ${SKY_BIN} export builtin:earth-clear --format unreal-python)
sky_cli_test(export_unreal_to_file 0 "^wrote .*sky\\.t3d \\(Unreal Engine SkyAtmosphere, T3D properties\\)$"
  -- bash -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && \"$0\" export builtin:mars --format unreal -o $d/sky.t3d && grep -q '^   BottomRadius=3390' $d/sky.t3d" ${SKY_BIN})
sky_cli_test(export_unreal_unwritable 1 "/nonexistent-skyeditor-dir/sky\\.t3d: .*No such file"
  -- ${SKY_BIN} export builtin:earth-clear --format unreal -o /nonexistent-skyeditor-dir/sky.t3d)
sky_cli_test(export_bad_preset 1 "broken\\.json: error: /mie/g" -- ${SKY_BIN} export ${SKY_CLI_DATA}/broken.json --format unreal)
sky_cli_test(export_needs_format 2 "--format.*required" -- ${SKY_BIN} export builtin:earth-clear)
sky_cli_test(export_unknown_format 2 "--format" -- ${SKY_BIN} export builtin:earth-clear --format unity)

# Exit codes of every command (docs/cli.md: 0 ok, 1 failure, 2 bad command line) where the cases above
# leave one out: --help of each command; presets' usage errors; the GL commands without an OpenGL context
# (each says so and exits 1, before writing anything). No ';' in the bash -c lines: CMake would split there.
foreach(command report export-sh export)
  sky_cli_test(${command}_help 0 "^Usage: skyeditor ${command}" -- ${SKY_BIN} ${command} --help)
endforeach()
sky_cli_test(presets_unknown_option 2 "--frobnicate" -- ${SKY_BIN} presets --frobnicate)
sky_cli_test(presets_extra_argument 2 "extra" -- ${SKY_BIN} presets extra)
sky_cli_test(bench_without_context 1 "^skyeditor bench: no OpenGL context"
  -- env ${SKY_NO_EGL} ${SKY_BIN} bench builtin:earth-clear --width 8 --height 4 --frames 1)
sky_cli_test(test_without_context 1 "^skyeditor test: no OpenGL context" "!passed"
  -- env ${SKY_NO_EGL} ${SKY_BIN} test builtin:earth-clear --baseline /nonexistent-skyeditor-dir)
sky_cli_test(export_sh_without_context 1 "^skyeditor export-sh: no OpenGL context" "!skyeditor-sh-irradiance"
  -- env ${SKY_NO_EGL} ${SKY_BIN} export-sh builtin:earth-clear --map-width 16)
sky_cli_test(report_without_context 1 "^skyeditor report: no OpenGL context"
  -- bash -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && code=0 && env ${SKY_NO_EGL} \"$0\" report builtin:earth-clear --no-lut --view-samples 4 --light-samples 0 --width 16 --height 16 -o $d/r || code=$? && [ ! -e $d/r/report.csv ] && exit $code" ${SKY_BIN})
set_tests_properties(cli.bench_without_context cli.test_without_context cli.export_sh_without_context
                     cli.report_without_context PROPERTIES LABELS "cli;gl"
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# docs/cli.md has a section and an example for every subcommand --help lists (tests/cli/docs_check.sh); the
# check fails when one example is missing.
add_test(NAME cli.docs_cover_every_command
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh" ${SKY_BIN} "${PROJECT_SOURCE_DIR}/docs/cli.md")
add_test(NAME cli.docs_check_detects_a_missing_example
         COMMAND bash "${SKY_EXPECT}" 1 "^FAIL: no example of skyeditor export-sh$" "!FAIL: no section"
                 -- bash "${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh" ${SKY_BIN} "${PROJECT_SOURCE_DIR}/docs/cli.md" export-sh)
set_tests_properties(cli.docs_cover_every_command cli.docs_check_detects_a_missing_example PROPERTIES LABELS cli)
