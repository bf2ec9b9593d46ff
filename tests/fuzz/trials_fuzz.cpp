// libFuzzer target: the trial and participant tables (CSV) that analyze reads.
#include "facestudy/common/input_error.h"
#include "facestudy/formats/study_tables.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = FuzzFile(data, size, "trials.csv");
  try {
    facestudy::formats::ReadTrials(path);
  } catch (const facestudy::InputError&) {
  }
  try {
    facestudy::formats::ReadParticipants(path);
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
