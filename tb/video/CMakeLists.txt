# SPDX-License-Identifier: Apache-2.0
# The video board (docs/formats.md, "The video board: the shader racing the
# beam"): its checks against beams made here (no RTL), its tables against a
# fresh generation, and polardot-video-sim on the Verilated core as a user
# runs it (two frames, the faults put into the design, the exit statuses,
# the window under Xvfb).  Label video: all of it in make test, about 10 s.
polardot_catch_test(test_video_check video SOURCES test_video_check.cpp LINKS polardot_video_check)

# The committed tables equal a fresh generation (make prom writes them).
add_test(NAME video.tables_committed
         COMMAND $<TARGET_FILE:polardot-video-tables> --check
                 --line ${PROJECT_SOURCE_DIR}/rtl/prom/polardot_video_line_r200.hex
                 --asin ${PROJECT_SOURCE_DIR}/rtl/prom/polardot_video_asin_q9.hex)
add_test(NAME video.bump_table_committed
         COMMAND $<TARGET_FILE:polardot-shader-tables> --check --bump-log2 4
                 --bump ${PROJECT_SOURCE_DIR}/rtl/prom/polardot_shader_bump_b4_p8.hex)
set_tests_properties(video.tables_committed video.bump_table_committed PROPERTIES
                     LABELS "video;prom")

if(TARGET polardot-video-sim)
  polardot_catch_test(test_video_sim video SOURCES test_video_sim.cpp LINKS polardot_common
                      TIMEOUT 120)
  add_dependencies(test_video_sim polardot-video-sim)
  target_compile_definitions(test_video_sim PRIVATE
      POLARDOT_VIDEO_SIM_EXE="$<TARGET_FILE:polardot-video-sim>")
  # --window under Xvfb: a screenshot equals the PNG (Debian's xvfb, imagemagick).
  add_test(NAME video.window_screenshot
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_screenshot.sh
                   $<TARGET_FILE:polardot-video-sim> ${CMAKE_CURRENT_BINARY_DIR}/window)
  set_tests_properties(video.window_screenshot PROPERTIES LABELS video TIMEOUT 60)
  polardot_window_test_env(video.window_screenshot)
endif()

# Longer (label board, make board-check): 70 frames, through the light's
# wrap at frame 64 (beta_l 4088 -> 0), about 15 s.
if(TARGET polardot-video-sim)
  add_test(NAME video.light_wrap_70_frames
           COMMAND $<TARGET_FILE:polardot-video-sim> --frames 70)
  set_tests_properties(video.light_wrap_70_frames PROPERTIES LABELS board TIMEOUT 300)
endif()
