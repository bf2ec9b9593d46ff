// libFuzzer target: the stimulus manifest reader (JSON) must reject or read any bytes.
#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    facestudy::formats::ReadStimulusManifest(FuzzFile(data, size, "manifest.json"));
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
