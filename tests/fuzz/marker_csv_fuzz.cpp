// libFuzzer target: the marker-CSV reader must reject or read any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "facestudy/common/input_error.h"
#include "stimuli/mocap/marker_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    facestudy::mocap::ParseMarkerCsv(std::string(reinterpret_cast<const char*>(data), size),
                                     "fuzz.csv");
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
