#include <cstdio>

#include "facestudy/common/atomic_output.h"
#include "cmd/commands.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/model/facexmodel_convert.h"

namespace facestudy::cli {

void AddActorsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "actors",
      "Write the built-in data set: the virtual scan actor (OBJ folder) and mocap actor "
      "(C3D recordings) with ground truth");
  auto out = std::make_shared<std::string>("results/actors");
  auto opts = std::make_shared<actors::ActorDatasetOptions>();
  cmd->add_option("--out", *out, "Folder to write (replaced if it exists)")->capture_default_str();
  cmd->add_option("--seed", opts->seed, "Random seed (noise, dropouts, head poses, texture)")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_flag("--quiet", opts->quiet, "No progress output");
  cmd->callback([out, opts] {
    const auto sum = actors::WriteActorDataset(*out, *opts);
    std::printf("wrote %s\n%s\n", out->c_str(), sum.BriefReport().c_str());
  });
}

void AddFaceAssetCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "face-asset",
      "Convert ICT-FaceKit's FaceXModel folder into the face asset the built-in actors are "
      "made of (done once; the result is committed as stimuli/assets/ict_face/ict_face.fsface)");
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto opts = std::make_shared<model::FaceXModelOptions>();
  cmd->add_option("--facexmodel", *dir, "ICT-FaceKit's FaceXModel folder")->required();
  cmd->add_option("--out", *out, "Asset file to write")->required();
  cmd->add_option("--identities", opts->identities, "Identity components kept (0-100)")
      ->capture_default_str();
  cmd->callback([dir, out, opts] {
    const model::FaceAsset a = model::ConvertFaceXModel(*dir, *opts);
    const std::string bytes = model::SerializeFaceAsset(a);
    WriteFileAtomically(*out, bytes);
    std::printf(
        "wrote %s: %d vertices, %d triangles, %zu parts, %zu shapes, %zu identities, "
        "%zu bytes\n",
        out->c_str(), a.vertex_count(), static_cast<int>(a.faces.cols()), a.parts.size(),
        a.shapes.size(), a.identities.size(), bytes.size());
  });
}

}  // namespace facestudy::cli
