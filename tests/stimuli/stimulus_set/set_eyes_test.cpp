// The --eyes words (stimuli/stimulus_set/set_eyes.cpp): each of EyeGeometryName's words
// parses to its geometry, and any other word (another case, an empty one) is refused
// naming the flag.

#include <gtest/gtest.h>

#include "facestudy/common/input_error.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {
namespace {

TEST(ParseEyeGeometry, ReadsEachNameBack) {
  EXPECT_EQ(ParseEyeGeometry("none"), EyeGeometry::kNone);
  EXPECT_EQ(ParseEyeGeometry("static"), EyeGeometry::kStatic);
  EXPECT_EQ(ParseEyeGeometry("tracked"), EyeGeometry::kTracked);
  EXPECT_EQ(ParseEyeGeometry("auto"), EyeGeometry::kAuto);
  for (const EyeGeometry e :
       {EyeGeometry::kNone, EyeGeometry::kStatic, EyeGeometry::kTracked, EyeGeometry::kAuto})
    EXPECT_EQ(ParseEyeGeometry(EyeGeometryName(e)), e);
}

TEST(ParseEyeGeometry, RefusesOtherWords) {
  for (const char* bad : {"", "Tracked", "open", "none "}) {
    try {
      ParseEyeGeometry(bad);
      ADD_FAILURE() << "'" << bad << "' was taken";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("`eyes`: '") + bad + "' is not none, static, tracked or auto");
    }
  }
}

}  // namespace
}  // namespace facestudy::stimulus_set
