# stimuli: from motion capture and scans to stimulus movies.
# facestudy_stimuli_core is the numeric core (mocap I/O, models, actors); it builds
# without OpenGL or FFmpeg. Rendering and video live in their own targets.

add_library(facestudy_stimuli_core
  mocap/marker_sequence.cpp
  mocap/c3d.cpp
  mocap/trc.cpp
  mocap/marker_csv.cpp
  mocap/marker_file.cpp
  mocap/gap_fill.cpp
  mocap/rigid_align.cpp
  model/mesh.cpp
  model/obj.cpp
  actors/face_shape.cpp
  actors/action_units.cpp
  actors/scan_actor.cpp
  actors/mocap_actor.cpp
  actors/dataset.cpp
  solve/bounded_least_squares.cpp
  solve/take_alignment.cpp
  solve/marker_basis.cpp
  solve/decompose.cpp
  solve/technique_b.cpp
  solve/weights_file.cpp
  solve/evaluate.cpp
  model/subdivision.cpp
  model/gltf_export.cpp
  solve/solve_take.cpp
  retarget/retarget.cpp
  metrics/stimulus_metrics.cpp)
target_include_directories(facestudy_stimuli_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(facestudy_stimuli_core
  PUBLIC facestudy_common facestudy_formats Eigen3::Eigen
  PRIVATE facestudy_warnings nlohmann_json::nlohmann_json PkgConfig::STB)

# Offscreen rendering (EGL + OpenGL 3.3 core) and H.264 encoding (FFmpeg), and the
# stimulus-set pipeline that uses them.
add_library(facestudy_stimuli_media
  render/offscreen_renderer.cpp
  video/h264_writer.cpp
  video/movie_reader.cpp
  video/background_encoder.cpp
  stimulus_set/pictures.cpp
  stimulus_set/movie_jobs.cpp
  stimulus_set/stimulus_set.cpp)
target_link_libraries(facestudy_stimuli_media
  PUBLIC facestudy_stimuli_core
  PRIVATE facestudy_warnings PkgConfig::EGL PkgConfig::OPENGL PkgConfig::FFMPEG PkgConfig::CAIRO PkgConfig::STB
          nlohmann_json::nlohmann_json)
