// libFuzzer target: a glTF face (.gltf JSON or .glb, by the input's first byte), read as
// --model reads it: container, accessors, mesh, FACS mapping and the size check.
#include "facestudy/common/input_error.h"
#include "stimuli/actors/face_model_input.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool glb = size > 0 && data[0] == 'g';
  try {
    facestudy::actors::ReadFaceModel(FuzzFile(data, size, glb ? "f.glb" : "f.gltf"),
                                     facestudy::model::LengthUnit::kM);
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
