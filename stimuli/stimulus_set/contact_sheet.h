#pragma once
// The stimulus set's contact sheet, pictures/contact_sheet.png: the scan model's neutral
// face and each of its shapes at full weight, drawn as the movies draw the face.

#include <filesystem>
#include <string>

#include "stimuli/model/mesh.h"
#include "stimuli/stimulus_set/movie_jobs.h"

namespace facestudy::stimulus_set {

// Renders `scan`'s neutral (mm, model frame) and neutral + deltas[k] for every shape k
// with `scene`'s drawn mesh, texture, renderer options and camera (scene.sub set), each
// scene.video.width x height, and writes them to root/pictures/contact_sheet.png
// atomically: 8 columns, each shrunk 4 times, captioned "neutral" and the shapes' labels
// (ImageGridPng). Returns the renderer's driver string (GL_RENDERER and GL_VERSION).
std::string WriteContactSheet(const MovieScene& scene, const model::BlendshapeModel& scan,
                              const std::filesystem::path& root);

}  // namespace facestudy::stimulus_set
