// facestudy inspect: what a marker file, a blendshape capture or a face model holds
// (stimuli/actors/input_inspect.h).
#include <cstdio>

#include "cmd/capture_flags.h"
#include "cmd/commands.h"
#include "stimuli/actors/input_inspect.h"

namespace facestudy::cli {

void AddInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "inspect",
      "Show what a C3D/TRC/CSV file, a blendshape capture (OpenFace, Live Link Face, blendshape "
      "CSV) or an OBJ folder holds");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  cmd->add_option("FILE", *path,
                  "Marker file (C3D, TRC, CSV), blendshape capture (CSV), OBJ folder or glTF "
                  "face (.glb, .gltf)")
      ->required();
  cmd->add_flag("--json", *as_json, "Machine-readable output");
  auto flags = std::make_shared<CaptureFlags>();
  AddCaptureFlags(cmd, *flags, CaptureFlagSet::kFormat);
  cmd->callback([path, as_json, flags] {
    const mocap::InspectReport r = actors::InspectInput(*path, CaptureOptionsOf(*flags));
    std::fputs((*as_json ? r.json : r.text).c_str(), stdout);
  });
}

}  // namespace facestudy::cli
