#include "stimuli/stimulus_set/set_eyes.h"

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "stimuli/retarget/eye_gaze.h"
#include "stimuli/retarget/lid_follow.h"

namespace facestudy::stimulus_set {

namespace {

// o.eyes with kAuto resolved; tracked eyes need the model's eyeballs (`eyeballs`: its eye
// rig is valid; InputError without).
// A shard resolves auto from its own takes: give --eyes to shards of a set whose takes
// differ in having gaze.
EyeGeometry ResolveEyes(const StimulusSetOptions& o, bool eyeballs,
                        const std::vector<TakeJob>& jobs, StimulusSetSummary& sum) {
  bool gaze = false, captured_gaze = false;
  for (const TakeJob& tk : jobs)
    gaze |= tk.gaze.cols() > 0, captured_gaze |= tk.gaze.cols() > 0 && !tk.capture_format.empty();
  // Auto follows a capture's gaze only: the built-in takes' scripted gaze (ground truth)
  // moves the eyes with --eyes tracked, and the paper's set keeps none.
  if (o.eyes == EyeGeometry::kAuto)
    return eyeballs && captured_gaze ? EyeGeometry::kTracked : EyeGeometry::kNone;
  if (o.eyes == EyeGeometry::kTracked && !eyeballs)
    throw InputError(o.model.string(), 0,
                     "has no eyeballs to track (no parts eyeball*_left and eyeball*_right): "
                     "use --eyes none");
  if (o.eyes == EyeGeometry::kTracked && !gaze)
    sum.warnings.push_back("--eyes tracked: no take has gaze; the eyes look at the camera");
  return o.eyes;
}

}  // namespace

const char* EyeGeometryName(EyeGeometry eyes) {
  switch (eyes) {
    case EyeGeometry::kNone:
      return "none";
    case EyeGeometry::kStatic:
      return "static";
    case EyeGeometry::kTracked:
      return "tracked";
    case EyeGeometry::kAuto:
      break;
  }
  return "auto";
}

EyeGeometry ParseEyeGeometry(const std::string& name) {
  for (const EyeGeometry e :
       {EyeGeometry::kNone, EyeGeometry::kStatic, EyeGeometry::kTracked, EyeGeometry::kAuto})
    if (name == EyeGeometryName(e)) return e;
  throw InputError(OptionField("eyes"), 0, "'" + name + "' is not none, static, tracked or auto");
}

EyeGeometry UseEyes(const StimulusSetOptions& o, const model::BlendshapeModel& scan,
                    const std::vector<TakeJob>& jobs, MovieScene& scene, StimulusSetSummary& sum) {
  const retarget::EyeRig eye_rig = retarget::EyeRigOf(scan.neutral);
  const EyeGeometry eyes = ResolveEyes(o, eye_rig.valid(), jobs, sum);
  if (eyes == EyeGeometry::kTracked) {
    scene.eye_rig = eye_rig;
    scene.lids = retarget::LidRigOf(scan, eye_rig);
  }
  return eyes;
}

}  // namespace facestudy::stimulus_set
