// libFuzzer target: the TRC and marker-CSV readers must reject or read any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "facestudy/common/input_error.h"
#include "stimuli/mocap/marker_csv.h"
#include "stimuli/mocap/trc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    facestudy::mocap::ParseTrc(text, "fuzz.trc");
  } catch (const facestudy::InputError&) {
  }
  try {
    facestudy::mocap::ParseMarkerCsv(text, "fuzz.csv");
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
