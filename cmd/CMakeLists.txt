# cmd: the `facestudy` executable, above every stage: main.cpp and one thin file per
# command (flags -> the library's Options -> one call -> its report).

add_library(facestudy_cli
  actors_command.cpp
  convert_command.cpp
  shared_helpers.cpp
  inspect_command.cpp
  solve_command.cpp
  solve_evaluate.cpp
  analyze_command.cpp
  analyze_ratings.cpp
  stimuli_command.cpp
  stimuli_sequences.cpp
  import_command.cpp
  plan_command.cpp
  catch_command.cpp
  run_command.cpp
  simulate_command.cpp
  export_command.cpp
  serve_command.cpp
  links_command.cpp
  approvals_command.cpp
  demo_command.cpp
  power_command.cpp
  observer_command.cpp)
facestudy_include_root(facestudy_cli cmd)
target_link_libraries(facestudy_cli
  PUBLIC facestudy_stimuli_core facestudy_stimuli_media facestudy_analysis facestudy_runner facestudy_present facestudy_web facestudy_demo facestudy_catch_movies CLI11::CLI11
  PRIVATE facestudy_warnings nlohmann_json::nlohmann_json)

add_executable(facestudy main.cpp)
target_link_libraries(facestudy PRIVATE facestudy_cli facestudy_warnings)
# The executable sits at the top of the build folder: build/release/facestudy.
set_target_properties(facestudy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
