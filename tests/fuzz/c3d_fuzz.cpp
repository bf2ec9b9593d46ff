// libFuzzer target: the C3D reader must reject or read any bytes without crashing.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "facestudy/common/input_error.h"
#include "stimuli/mocap/c3d.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    facestudy::mocap::ParseC3d(std::string_view(reinterpret_cast<const char*>(data), size),
                               "fuzz.c3d");
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
