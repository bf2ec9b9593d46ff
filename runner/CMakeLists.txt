# runner: the experiment runner: protocols, schedules, sessions, the window, the web server.

# The experiment runner's library: protocols, schedules, the session store, simulated
# observers and exports (the presenter will join it).
add_library(facestudy_runner
  input/keys.cpp
  protocol/protocol.cpp
  protocol/design.cpp
  protocol/exclusion_reader.cpp
  protocol/catch_reader.cpp
  protocol/questionnaire_reader.cpp
  protocol/analysis_reader.cpp
  protocol/audio_reader.cpp
  protocol/online_reader.cpp
  protocol/rating_reader.cpp
  schedule/schedule.cpp
  schedule/design_summary.cpp
  session/session.cpp
  session/admission.cpp
  session/refreshes_per_movie_frame.cpp
  store/schema.cpp
  store/study_store.cpp
  store/online_store.cpp
  store/rating_rows.cpp
  store/store_open.cpp
  store/store_check.cpp
  store/record_study.cpp
  store/opened_study.cpp
  store/study_folder.cpp
  simulate/observer.cpp
  simulate/inattentive.cpp
  simulate/power.cpp
  simulate/pilot_power.cpp
  simulate/paper_moments.cpp
  simulate/observer_fit.cpp
  simulate/observer_file.cpp
  simulate/answer_distribution.cpp
  simulate/observer_overrides.cpp
  simulate/pilot_observer.cpp
  simulate/window_observer.cpp
  simulate/power_study.cpp
  simulate/paper_model_check.cpp
  simulate/observer_fit_file.cpp
  simulate/rater.cpp
  simulate/rater_file.cpp
  simulate/rating_simulation.cpp
  simulate/rating_power.cpp
  simulate/simulated_sessions.cpp
  export/study_export.cpp
  export/analysis_tables.cpp)
facestudy_include_root(facestudy_runner runner/input runner/protocol runner/schedule
  runner/session runner/store runner/simulate runner/export)
target_link_libraries(facestudy_runner
  PUBLIC facestudy_formats facestudy_analysis
  PRIVATE facestudy_warnings SQLite::SQLite3 PkgConfig::TOMLPP nlohmann_json::nlohmann_json)

# Playback: looping clips decoded on background threads into ring buffers (no display).
find_package(Threads REQUIRED)
add_library(facestudy_playback playback/clip_stream.cpp)
facestudy_include_root(facestudy_playback runner/playback)
target_link_libraries(facestudy_playback
  PUBLIC facestudy_common facestudy_media Threads::Threads
  PRIVATE facestudy_warnings)

# The lab window's sound: a PortAudio output stream that starts a preloaded sound at a
# time on the presenter's steady clock, and the check that a protocol's device exists.
add_library(facestudy_sound sound/sound_devices.cpp sound/sound_output.cpp)
facestudy_include_root(facestudy_sound runner/sound)
target_link_libraries(facestudy_sound
  PUBLIC facestudy_common
  PRIVATE facestudy_warnings PkgConfig::PORTAUDIO)

# The session's one movie check (probing with libav), for the lab window and the page.
add_library(facestudy_movie_check session/movie_check.cpp)
target_link_libraries(facestudy_movie_check
  PUBLIC facestudy_runner
  PRIVATE facestudy_warnings facestudy_media)

# The presenter: a GLFW window with OpenGL 3.3 core, playback, swap timestamps, keys.
add_library(facestudy_present
  present/pair_layout.cpp
  present/text_renderer.cpp
  present/text_screens.cpp
  present/trial_loop.cpp
  present/trial_sound.cpp
  present/further_questions.cpp
  present/host.cpp
  present/glfw_display.cpp
  present/presenter.cpp
  present/pair_streams.cpp
  present/rating_window.cpp
  present/glfw_input.cpp
  present/swap_clock.cpp
  present/study_session.cpp
  present/simulated_session.cpp
  present/virtual_display.cpp
  present/questionnaire_keys.cpp)
facestudy_include_root(facestudy_present runner/present)
target_link_libraries(facestudy_present
  PUBLIC facestudy_runner facestudy_sound
  PRIVATE facestudy_warnings facestudy_playback facestudy_movie_check facestudy_media
          PkgConfig::GLFW PkgConfig::GL PkgConfig::STB)

# The web server of `facestudy serve` (Boost.Beast over Boost.Asio, OpenSSL's libcrypto for
# the signed links) and the page it serves, embedded at build time. cpp-httplib is only the
# HTTP client of the web tests and of bench/serve_load (found here for both).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
set(FACESTUDY_PAGE_DIR ${PROJECT_SOURCE_DIR}/runner/web/page)
set(FACESTUDY_PAGE_ASSETS
  "/|${FACESTUDY_PAGE_DIR}/index.html"
  "/static/app.js|${FACESTUDY_PAGE_DIR}/app.js"
  "/static/logic.js|${FACESTUDY_PAGE_DIR}/logic.js"
  "/static/decoder.js|${FACESTUDY_PAGE_DIR}/decoder.js"
  "/static/player.js|${FACESTUDY_PAGE_DIR}/player.js"
  "/static/screens.js|${FACESTUDY_PAGE_DIR}/screens.js"
  "/static/sound.js|${FACESTUDY_PAGE_DIR}/sound.js"
  "/static/rating_screen.js|${FACESTUDY_PAGE_DIR}/rating_screen.js"
  "/static/mushra_screen.js|${FACESTUDY_PAGE_DIR}/mushra_screen.js"
  "/static/device_check.js|${FACESTUDY_PAGE_DIR}/device_check.js"
  "/static/before_trials.js|${FACESTUDY_PAGE_DIR}/before_trials.js"
  "/static/audio_sync.js|${FACESTUDY_PAGE_DIR}/audio_sync.js"
  "/static/headphone_check.js|${FACESTUDY_PAGE_DIR}/headphone_check.js"
  "/static/style.css|${FACESTUDY_PAGE_DIR}/style.css"
  "/static/mp4box.all.min.js|${FACESTUDY_PAGE_DIR}/vendor/mp4box.all.min.js"
  "/admin|${PROJECT_SOURCE_DIR}/runner/web/admin/admin.html"
  "/admin/admin.js|${PROJECT_SOURCE_DIR}/runner/web/admin/admin.js"
  "/admin/admin.css|${PROJECT_SOURCE_DIR}/runner/web/admin/admin.css")
set(page_files)
foreach(entry IN LISTS FACESTUDY_PAGE_ASSETS)
  string(REGEX REPLACE "^.*\\|" "" f "${entry}")
  list(APPEND page_files ${f})
endforeach()
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/page_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/generated/page_assets.cpp
          "-DASSETS=${FACESTUDY_PAGE_ASSETS}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_page.cmake
  DEPENDS ${page_files} ${PROJECT_SOURCE_DIR}/cmake/embed_page.cmake
  COMMENT "Embedding the participant's page"
  VERBATIM)
# The vendored mp4box.js is one string literal of 147 kB (GCC and clang take it).
set_source_files_properties(${PROJECT_BINARY_DIR}/generated/page_assets.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-overlength-strings")
add_library(facestudy_web
  web/crypto.cpp
  web/rate_limiter.cpp
  web/http_server.cpp
  web/request_schema.cpp
  web/web_study.cpp
  web/web_study_plan.cpp
  web/web_server.cpp
  web/browser_timing.cpp
  web/stop_signals.cpp
  web/serve_study.cpp
  web/signed_links.cpp
  web/prolific_ids.cpp
  web/prolific_links.cpp
  web/approvals.cpp
  web/private_file.cpp
  web/device_check.cpp
  web/online_places.cpp
  web/admin_state.cpp
  web/admin_routes.cpp
  web/web_study_online.cpp
  web/page_json.cpp
  web/rating_answers.cpp
  ${PROJECT_BINARY_DIR}/generated/page_assets.cpp)
facestudy_include_root(facestudy_web runner/web)
target_link_libraries(facestudy_web
  PUBLIC facestudy_runner
  PRIVATE facestudy_warnings facestudy_movie_check OpenSSL::Crypto Threads::Threads
          nlohmann_json::nlohmann_json)

# The catch trials' movies (`facestudy catch`, and before run, serve and simulate --visual):
# the protocol's catch pairs made by the stimulus set's frozen movies, so above both.
add_library(facestudy_catch_movies catch_movies/catch_movies.cpp)
facestudy_include_root(facestudy_catch_movies runner/catch_movies)
target_link_libraries(facestudy_catch_movies
  PUBLIC facestudy_runner facestudy_stimuli_media
  PRIVATE facestudy_warnings)

# The demo (`facestudy demo`): every stage on the built-in data, so above them all; the
# shipped protocols are compiled in, so it runs from any working directory.
file(READ ${PROJECT_SOURCE_DIR}/protocols/curio2006.toml CURIO2006_TOML)
file(READ ${PROJECT_SOURCE_DIR}/protocols/quick.toml QUICK_TOML)
configure_file(demo/protocols.h.in ${PROJECT_BINARY_DIR}/generated/facestudy/protocols.h @ONLY)
# The figures of weights over time (runner/figures: the Figure 5 of `solve --plot` and of
# `stimuli`) draw stimuli's weights with analysis' line plot, so they live here too.
add_library(facestudy_demo demo/demo.cpp figures/weight_figure.cpp)
facestudy_include_root(facestudy_demo runner/demo runner/figures)
target_include_directories(facestudy_demo PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(facestudy_demo
  PUBLIC facestudy_runner facestudy_stimuli_media facestudy_analysis
  PRIVATE facestudy_warnings facestudy_present)
