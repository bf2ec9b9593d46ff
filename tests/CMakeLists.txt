# Tests may include anything: the project root (the libraries export only their own
# folders, cmake/IncludeRoots.cmake).
include_directories(${PROJECT_SOURCE_DIR})

# GoogleTest suites mirroring the modules, and end-to-end tests of the command line.
include(GoogleTest)

# Under the sanitizers: suppress the leaks of system libraries (fontconfig through cairo),
# and skip leak checks where Mesa's llvmpipe runs (its driver keeps process-lifetime
# allocations whose stacks ASan cannot unwind). AddressSanitizer and UBSan stay on. The
# GL suites append to the caller's ASAN_OPTIONS (an ENVIRONMENT_MODIFICATION), so what
# scripts/sanitize.sh sets, such as abort_on_error and the preloaded Mesa driver's
# verify_asan_link_order=0, still holds there.
set(FACESTUDY_TEST_ENV "")
set(FACESTUDY_GL_TEST_ENV_MOD "")
if(FACESTUDY_SANITIZE)
  set(FACESTUDY_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  set(FACESTUDY_GL_TEST_ENV_MOD "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()

# Tests that use ../shared (real C3D files) skip with a message when it is absent.
set(FACESTUDY_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")

add_executable(common_tests common/formats/formats_test.cpp common/formats/bids_test.cpp common/common/atomic_output_test.cpp
  common/formats/power_table_test.cpp common/formats/weights_table_test.cpp
  common/formats/questionnaire_test.cpp
  common/formats/shard_file_test.cpp common/formats/trial_counts_test.cpp
  common/formats/stimulus_manifest_frozen_test.cpp
  common/formats/npy_test.cpp
  common/formats/wav_test.cpp common/audio/resample_test.cpp common/audio/loudness_test.cpp)
target_link_libraries(common_tests PRIVATE facestudy_formats facestudy_warnings GTest::gtest_main)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(stimuli_tests
  stimuli/mocap/c3d_test.cpp
  stimuli/mocap/trc_test.cpp
  stimuli/mocap/marker_csv_test.cpp
  stimuli/model/obj_test.cpp
  stimuli/model/gltf_export_test.cpp
  stimuli/model/gltf_import_test.cpp
  stimuli/model/face_asset_test.cpp
  stimuli/model/subdivision_test.cpp
  stimuli/mocap/lowpass_test.cpp
  stimuli/actors/actors_test.cpp
  stimuli/actors/gaze_script_test.cpp
  stimuli/solve/bounded_least_squares_test.cpp
  stimuli/solve/alignment_test.cpp
  stimuli/solve/evaluate_test.cpp
  stimuli/retarget/retarget_test.cpp
  stimuli/retarget/eye_gaze_test.cpp
  stimuli/retarget/lid_follow_test.cpp
  stimuli/metrics/stimulus_metrics_test.cpp
  stimuli/capture/capture_take_test.cpp
  stimuli/capture/capture_bad_input_test.cpp
  stimuli/capture/capture_solution_test.cpp
  stimuli/capture/capture_file_test.cpp
  stimuli/capture/capture_inspect_test.cpp
  stimuli/capture/mediapipe_csv_test.cpp
  stimuli/capture/audio2face_json_test.cpp
  stimuli/mocap/marker_inspect_test.cpp
  stimuli/actors/input_inspect_test.cpp
  stimuli/model/ply_test.cpp
  stimuli/capture/vertex_sequence_test.cpp
  stimuli/metrics/talking_head_metrics_test.cpp)
target_link_libraries(stimuli_tests PRIVATE facestudy_stimuli_core facestudy_warnings GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(stimuli_tests PRIVATE FACESTUDY_SHARED_DIR="${FACESTUDY_SHARED_DIR}")
# The capture tests write their sample files with scripts/capture_samples.py.
target_compile_definitions(stimuli_tests PRIVATE FACESTUDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FACESTUDY_PYTHON3="python3")
gtest_discover_tests(stimuli_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(media_tests stimuli/render/offscreen_renderer_test.cpp
  stimuli/render/camera_matrices_test.cpp stimuli/stimulus_set/movie_import_test.cpp stimuli/stimulus_set/movie_sound_test.cpp
  stimuli/stimulus_set/scan_face_frames.cpp stimuli/stimulus_set/scan_face_render_test.cpp
  stimuli/stimulus_set/lid_follow_render_test.cpp stimuli/stimulus_set/shards_test.cpp
  stimuli/stimulus_set/build_stimulus_set_test.cpp stimuli/stimulus_set/set_eyes_test.cpp
  stimuli/stimulus_set/stimulus_set_test.cpp stimuli/stimulus_set/catch_movies_test.cpp
  stimuli/stimulus_set/anchor_movies_test.cpp
  stimuli/stimulus_set/sequence_set_test.cpp stimuli/stimulus_set/blink_render_test.cpp
  stimuli/stimulus_set/mesh_movie_test.cpp)
target_link_libraries(media_tests PRIVATE facestudy_stimuli_media facestudy_warnings GTest::gtest_main)
gtest_discover_tests(media_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")

add_executable(analysis_tests
  analysis/stats/stats_test.cpp
  analysis/stats/binomial_test.cpp
  analysis/stats/t_test_tails_test.cpp
  analysis/stats/bayes_factor_test.cpp
  analysis/stats/glmm_test.cpp
  analysis/stats/clmm_test.cpp
  analysis/stats/lmm_test.cpp
  analysis/stats/subject_model_test.cpp
  analysis/study/ratings_test.cpp
  analysis/study/rating_consistency_test.cpp
  analysis/stats/bradley_terry_glmm_test.cpp
  analysis/stats/paired_comparison_test.cpp
  analysis/study/condition_ranking_test.cpp
  analysis/study/pair_analysis_test.cpp
  analysis/study/exclusions_test.cpp
  analysis/study/study_test.cpp
  analysis/report/line_plot_test.cpp
  analysis/report/model_check_report_test.cpp
  analysis/report/pair_report_test.cpp
  analysis/report/study_report_test.cpp
  analysis/report/ratings_report_test.cpp
  analysis/report/ratings_json_test.cpp
  analysis/study/pair_bayes_test.cpp)
target_link_libraries(analysis_tests PRIVATE facestudy_analysis facestudy_warnings GTest::gtest_main
                      PkgConfig::CAIRO)
target_compile_definitions(analysis_tests PRIVATE FACESTUDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(runner_tests
  runner/protocol/protocol_test.cpp
  runner/protocol/shipped_protocols_test.cpp
  runner/protocol/questionnaire_reader_test.cpp
  runner/protocol/exclusion_reader_test.cpp
  runner/protocol/catch_reader_test.cpp
  runner/protocol/analysis_reader_test.cpp
  runner/protocol/audio_reader_test.cpp
  runner/protocol/mushra_design_test.cpp
  runner/schedule/schedule_test.cpp
  runner/schedule/design_schedule_test.cpp
  runner/schedule/catch_schedule_test.cpp
  runner/present/swap_clock_test.cpp
  runner/store/study_store_test.cpp
  runner/store/store_open_test.cpp
  runner/store/study_folder_test.cpp
  runner/store/record_study_test.cpp
  runner/store/sound_timing_test.cpp
  runner/export/study_export_test.cpp
  runner/export/analysis_tables_test.cpp
  runner/session/session_test.cpp
  runner/session/admission_test.cpp
  runner/session/refreshes_per_movie_frame_test.cpp
  runner/session/movie_check_test.cpp
  runner/simulate/power_test.cpp
  runner/simulate/pilot_power_test.cpp
  runner/simulate/paper_moments_test.cpp
  runner/simulate/observer_file_test.cpp
  runner/simulate/answer_distribution_test.cpp
  runner/simulate/observer_overrides_test.cpp
  runner/simulate/pilot_observer_test.cpp
  runner/simulate/observer_test.cpp
  runner/simulate/inattentive_test.cpp
  runner/simulate/inattentive_exclusion_test.cpp
  runner/simulate/rater_test.cpp
  runner/simulate/rating_power_test.cpp
  runner/simulate/catch_trials_test.cpp
  runner/simulate/question_coverage_test.cpp
  runner/simulate/window_observer_test.cpp
  runner/simulate/power_study_test.cpp
  runner/simulate/paper_model_check_test.cpp
  runner/simulate/observer_fit_file_test.cpp)
target_link_libraries(runner_tests PRIVATE facestudy_runner facestudy_movie_check facestudy_media
                      facestudy_warnings GTest::gtest_main SQLite::SQLite3)
target_compile_definitions(runner_tests PRIVATE FACESTUDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(runner_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(web_tests runner/web/web_study_test.cpp runner/web/rate_limiter_test.cpp
  runner/web/http_server_test.cpp runner/web/browser_timing_test.cpp
  runner/web/stop_signals_test.cpp runner/web/signed_links_test.cpp
  runner/web/web_study_questions_test.cpp runner/web/catch_movies_served_test.cpp
  runner/web/web_study_audio_test.cpp runner/web/online_study_test.cpp
  runner/web/rating_trials_test.cpp
  runner/web/mushra_trials_test.cpp)
target_link_libraries(web_tests PRIVATE facestudy_web facestudy_media facestudy_warnings GTest::gtest_main
  PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
gtest_discover_tests(web_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(video_tests media/background_encoder_test.cpp media/h264_writer_test.cpp
  media/file_digest_test.cpp media/transcode_test.cpp media/audio_track_test.cpp)
target_link_libraries(video_tests PRIVATE facestudy_media facestudy_warnings GTest::gtest_main)
gtest_discover_tests(video_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(present_tests runner/present/trial_loop_test.cpp runner/present/pair_layout_test.cpp
  runner/present/questionnaire_keys_test.cpp runner/present/presenter_test.cpp
  runner/present/simulated_session_test.cpp runner/present/virtual_display_test.cpp
  runner/present/further_questions_test.cpp runner/present/trial_sound_test.cpp
  runner/present/rating_window_test.cpp)
target_link_libraries(present_tests PRIVATE facestudy_present facestudy_warnings GTest::gtest_main
                      nlohmann_json::nlohmann_json PkgConfig::STB)
target_compile_definitions(present_tests PRIVATE FACESTUDY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(present_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(demo_tests runner/demo/demo_test.cpp runner/figures/weight_figure_test.cpp
  runner/catch_movies/catch_movies_test.cpp)
target_link_libraries(demo_tests PRIVATE facestudy_demo facestudy_catch_movies facestudy_movie_check
                      facestudy_warnings GTest::gtest_main)
gtest_discover_tests(demo_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

add_executable(playback_tests runner/playback/clip_stream_test.cpp)
target_link_libraries(playback_tests PRIVATE facestudy_playback facestudy_media facestudy_warnings
                      GTest::gtest_main)
gtest_discover_tests(playback_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

# The lab window's sound through PortAudio, on ALSA's null device (the test writes its own
# .asoundrc into a temporary HOME): no sound card needed; skipped where PortAudio finds none.
add_executable(sound_tests runner/sound/sound_output_test.cpp runner/sound/sound_schedule_test.cpp)
target_link_libraries(sound_tests PRIVATE facestudy_sound facestudy_formats facestudy_warnings
                      GTest::gtest_main)
gtest_discover_tests(sound_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${FACESTUDY_TEST_ENV}")

find_program(PYTHON3 python3)
# The layers: no forbidden #include anywhere in the source (tests/layers/check_layers.py),
# and the check itself catches planted ones.
add_test(NAME layers.includes
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})
# ... and the build itself refuses one: analysis' include roots hold no runner/ or stimuli/.
add_test(NAME layers.build_refuses
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                 "-DINCLUDES=$<TARGET_PROPERTY:facestudy_analysis,INTERFACE_INCLUDE_DIRECTORIES>"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/build_refuses.cmake)
add_test(NAME layers.self_test
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py --self-test)
add_test(NAME cli.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:facestudy>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tools ${FACESTUDY_SHARED_DIR})
# The bad-input corpus: every case exit 2, one line naming the file, nothing left.
add_test(NAME corpus.bad_input
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.py $<TARGET_FILE:facestudy>)
set_tests_properties(corpus.bad_input PROPERTIES TIMEOUT 900)
# The page's pure modules under Node's own test runner (Debian's nodejs).
find_program(NODE node nodejs)
if(NODE)
  add_test(NAME web.page_logic COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/page_logic_test.mjs)
  add_test(NAME web.questionnaire_form COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/questionnaire_form_test.mjs)
  add_test(NAME web.trial_questions COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/trial_questions_test.mjs)
  add_test(NAME web.audio_sync COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/audio_sync_test.mjs)
  add_test(NAME web.headphone_check COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/headphone_check_test.mjs)
  add_test(NAME web.online_page COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/online_page_test.mjs)
  add_test(NAME web.rating_page COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/rating_page_test.mjs)
else()
  message(STATUS "node not found: web.page_logic is not run (scripts/setup-debian.sh installs nodejs)")
endif()
# facestudy serve with real headless chromium sessions (tests/web); 77: no chromium.
add_test(NAME web.browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.browser PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
# An online study run as a lab runs it: Prolific links, robots by mouse and touch, one
# without WebCodecs, the dashboard watched by a second browser, quotas, approvals.
add_test(NAME web.online_browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/online_browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.online_browser PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
# Rating trials (ACR and a slider) rated by mouse, keys and touch, stored, exported, analysed.
add_test(NAME web.rating_browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/rating_browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.rating_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
# Clips too large to keep whole, decoded as rings: lockstep over loops, the renderer's memory.
add_test(NAME web.mushra_browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/mushra_browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.mushra_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

add_test(NAME web.ring_browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/ring_browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.ring_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
# The page's sound in headless chromium: the page's modules served as serve does, a harness
# for app.js, movies with sound made by ffmpeg (77: chromium or ffmpeg absent).
add_test(NAME web.audio_browser COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/audio_browser_test.py)
set_tests_properties(web.audio_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
# The same end to end through facestudy serve: movies with a tone imported with --transcode,
# [audio] with the headphone check, one whole session; the store's offsets (77: a tool absent).
# Rating trials with sound: the rated clip's sound in sync with its first frame, stored.
add_test(NAME web.rating_sound
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/rating_sound_browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.rating_sound PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
add_test(NAME web.served_sound
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/served_sound_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.served_sound PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
# Lockstep of a pair and of an XAB trial's three clips, checked from outside: screen grabs
# of the lab window under Xvfb, canvas read-backs in headless chromium (77: a tool absent).
add_test(NAME cli.xab_window
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/xab_window.py $<TARGET_FILE:facestudy>)
set_tests_properties(cli.xab_window PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
# Catch trials in the lab window (frozen for a pair, identical for XAB), checked from
# outside: screen grabs under Xvfb, then the store, the export and the analysis (77: a tool absent).
add_test(NAME cli.catch_window
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/catch_window.py $<TARGET_FILE:facestudy>)
set_tests_properties(cli.catch_window PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
# An ACR session in the lab window answered by mouse clicks (XTEST), the values stored.
add_test(NAME cli.rating_window
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/rating_window.py $<TARGET_FILE:facestudy>)
set_tests_properties(cli.rating_window PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
# The window's sound (PortAudio on ALSA's null device, from an .asoundrc of the test's
# own): every trial's offset to its first frame's flip, and the refusal without a device.
add_test(NAME cli.sound_window
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sound_window.py $<TARGET_FILE:facestudy>)
set_tests_properties(cli.sound_window PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
add_test(NAME web.xab_browser
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/xab_browser_test.py $<TARGET_FILE:facestudy>)
set_tests_properties(web.xab_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                     ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
# Every libFuzzer target for 20 s (ASan + UBSan + leaks), built with the `fuzz` preset in
# build/fuzz; alone, so that it does not slow the timing tests. Skipped without clang.
if(NOT FACESTUDY_SANITIZE)
  add_test(NAME fuzz.short
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/run.sh 20 2 $<TARGET_FILE:facestudy>)
  set_tests_properties(fuzz.short PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()
# The threaded parts under ThreadSanitizer (preset tsan, build/tsan): the web server, the
# encoder thread, the decoder threads, the presenter's loop. The rest of the sanitizer
# runs (ASan + UBSan over everything, TSan end to end) is scripts/sanitize.sh.
if(NOT FACESTUDY_SANITIZE AND NOT FACESTUDY_TSAN)
  add_test(NAME sanitize.threads COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh threads)
  set_tests_properties(sanitize.threads PROPERTIES TIMEOUT 2400 RUN_SERIAL TRUE)
endif()
if(FACESTUDY_SANITIZE)
  set_tests_properties(cli.end_to_end PROPERTIES TIMEOUT 2400 ENVIRONMENT_MODIFICATION "${FACESTUDY_GL_TEST_ENV_MOD}")
else()
  set_tests_properties(cli.end_to_end PROPERTIES TIMEOUT 600)
endif()
