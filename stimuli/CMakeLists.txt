# stimuli: from motion capture and scans to stimulus movies.
# facestudy_stimuli_core is the numeric core (mocap I/O, models, actors); it builds
# without OpenGL or FFmpeg. Rendering and video live in their own targets.

add_library(facestudy_stimuli_core
  mocap/marker_sequence.cpp
  mocap/c3d.cpp
  mocap/c3d_parameters.cpp
  mocap/c3d_write.cpp
  mocap/trc.cpp
  mocap/marker_csv.cpp
  mocap/marker_file.cpp
  mocap/gap_fill.cpp
  mocap/lowpass.cpp
  mocap/rigid_align.cpp
  mocap/marker_inspect.cpp
  model/mesh.cpp
  model/obj.cpp
  model/face_asset.cpp
  model/facexmodel_convert.cpp
  actors/facs_table.cpp
  actors/ict_head.cpp
  actors/skin_albedo.cpp
  model/ambient_occlusion.cpp
  actors/scan_actor.cpp
  actors/mocap_actor.cpp
  actors/expression_scripts.cpp
  actors/gaze_script.cpp
  actors/dataset.cpp
  solve/bounded_least_squares.cpp
  solve/take_alignment.cpp
  solve/marker_basis.cpp
  solve/decompose.cpp
  solve/technique_b.cpp
  solve/weights_file.cpp
  solve/evaluate.cpp
  model/subdivision.cpp
  model/render_topology.cpp
  model/gltf_export.cpp
  model/gltf_document.cpp
  model/gltf_import.cpp
  actors/face_model_input.cpp
  actors/input_inspect.cpp
  solve/solve_take.cpp
  solve/take_file.cpp
  solve/weights_from_take.cpp
  retarget/retarget.cpp
  retarget/eye_gaze.cpp
  retarget/lid_follow.cpp
  retarget/lid_seal.cpp
  metrics/stimulus_metrics.cpp
  capture/capture_rows.cpp
  capture/arkit_aus.cpp
  capture/take_rows.cpp
  capture/openface_csv.cpp
  capture/live_link_face_csv.cpp
  capture/blendshape_csv.cpp
  capture/mediapipe_csv.cpp
  capture/audio2face_json.cpp
  capture/capture_take.cpp
  capture/capture_solution.cpp
  capture/capture_file.cpp
  capture/capture_inspect.cpp
  model/ply.cpp
  capture/vertex_sequence.cpp
  metrics/talking_head_metrics.cpp)
facestudy_include_root(facestudy_stimuli_core stimuli/mocap stimuli/model stimuli/actors
  stimuli/solve stimuli/retarget stimuli/metrics stimuli/capture)
# The built-in face (ICT-FaceKit, converted once: assets/ict_face/PROVENANCE.md) is
# assembled into the program with .incbin; the object is rebuilt when the asset changes.
set(FACESTUDY_FACE_ASSET ${CMAKE_CURRENT_SOURCE_DIR}/assets/ict_face/ict_face.fsface)
set_source_files_properties(actors/ict_head.cpp PROPERTIES
  COMPILE_DEFINITIONS "FACESTUDY_FACE_ASSET=\"${FACESTUDY_FACE_ASSET}\""
  OBJECT_DEPENDS ${FACESTUDY_FACE_ASSET})
target_link_libraries(facestudy_stimuli_core
  PUBLIC facestudy_common facestudy_formats Eigen3::Eigen
  PRIVATE facestudy_warnings nlohmann_json::nlohmann_json PkgConfig::STB)

# Offscreen rendering (EGL + OpenGL 3.3 core).
add_library(facestudy_render render/offscreen_renderer.cpp render/stimulus_shaders.cpp
  render/camera_matrices.cpp)
facestudy_include_root(facestudy_render stimuli/render)
target_link_libraries(facestudy_render
  PUBLIC facestudy_common Eigen3::Eigen
  PRIVATE facestudy_warnings PkgConfig::EGL PkgConfig::OPENGL)

# The stimulus-set pipeline: solving, retargeting, rendering, encoding, pictures, manifest.
add_library(facestudy_stimuli_media
  stimulus_set/pictures.cpp
  stimulus_set/contact_sheet.cpp
  stimulus_set/technique.cpp
  stimulus_set/movie_jobs.cpp
  stimulus_set/mesh_movie.cpp
  stimulus_set/render_workers.cpp
  stimulus_set/sequence_set.cpp
  stimulus_set/drawn_face.cpp
  stimulus_set/stimulus_set.cpp
  stimulus_set/set_inputs.cpp
  stimulus_set/set_eyes.cpp
  stimulus_set/movie_import.cpp
  stimulus_set/movie_sound.cpp
  stimulus_set/import_clips.cpp
  stimulus_set/take_sound.cpp
  stimulus_set/set_manifest.cpp
  stimulus_set/anchor_movies.cpp
  stimulus_set/catch_movies.cpp
  stimulus_set/shards.cpp)
facestudy_include_root(facestudy_stimuli_media stimuli/stimulus_set)
target_link_libraries(facestudy_stimuli_media
  PUBLIC facestudy_stimuli_core facestudy_media facestudy_render
  PRIVATE facestudy_warnings PkgConfig::CAIRO PkgConfig::STB nlohmann_json::nlohmann_json)
