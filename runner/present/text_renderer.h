#pragma once
// Text screens as images: DejaVu Sans at 26 px, word-wrapped and centred, white on the
// protocol's background, kTextWidth x kTextHeight BGRA, rows top-down (stb_truetype).

#include <cstdint>
#include <string>
#include <vector>

#include <stb_truetype.h>

namespace facestudy::present {

class TextRenderer {
 public:
  // Loads DejaVu Sans; throws InputError when the font is not installed.
  TextRenderer();
  // `text` (ASCII; '\n' breaks a line) on `background` (RGB, 0..1).
  std::vector<uint8_t> Render(const std::string& text, const double background[3]) const;

 private:
  std::string font_;
  stbtt_fontinfo info_{};
};

}  // namespace facestudy::present
