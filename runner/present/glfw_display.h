#pragma once
// The real display: a GLFW window with OpenGL 3.3 core and swap interval 1 (full screen
// on the chosen monitor, or windowed), textures for two sets of clips and the text
// screen, the trial's text labels, swap timestamps (GLX_OML_sync_control where offered, else
// glFinish plus the steady clock), and key presses translated to key names in the event callbacks.
// With glfw_input.cpp (its callbacks), the one file of the presenter that includes GLFW and
// OpenGL.

#include <memory>
#include <string>

#include "runner/present/display.h"
#include "runner/present/pair_layout.h"
#include "runner/present/text_renderer.h"
#include "runner/protocol/protocol.h"

struct GLFWwindow;

namespace facestudy::present {

class SwapClock;

// What the window needs of a protocol: full screen or not, the background (RGB, 0-1)
// and the pair's geometry.
struct DisplayConfig {
  bool fullscreen = false;
  double background[3] = {0.42, 0.42, 0.45};
  PairGeometry geometry;
  Arrangement arrangement;  // a pair, or an XAB trial's three clips; the question band
  static DisplayConfig Of(const protocol::Protocol& p) {
    return {p.fullscreen,
            {p.background[0], p.background[1], p.background[2]},
            PairGeometry::Of(p),
            Arrangement::Of(p)};
  }
};

class GlfwDisplay final : public Display {
 public:
  // clip_w x clip_h: the size of every clip (checked before), pixels. monitor_index:
  // which of GLFW's monitors (0: the primary) shows the full-screen window and whose size
  // the visual angle uses. Throws InputError for no display, a monitor that does not
  // exist, no OpenGL 3.3 core context, or shaders the driver does not compile.
  GlfwDisplay(const DisplayConfig& config, int clip_w, int clip_h, int monitor_index);
  ~GlfwDisplay() override;
  GlfwDisplay(const GlfwDisplay&) = delete;
  GlfwDisplay& operator=(const GlfwDisplay&) = delete;

  void UploadClip(int set, int side, const std::vector<uint8_t>& bgra) override;
  void UploadText(const std::vector<uint8_t>& bgra) override;
  void SetClipBackground(const std::vector<uint8_t>& bgra) override;
  void Draw(bool pair, bool clear, int set) override;
  void DrawPhotodiode(bool white) override;
  void DrawBlank() override;
  void Finish() override;
  SwapTime Swap() override;
  void Poll() override;
  void WaitEventsUntil(Clock::time_point deadline) override;
  bool Closed() const override;
  input::InputQueue& input() override { return input_; }
  int shown_width() const override { return layout_.shown_w; }
  int shown_height() const override { return layout_.shown_h; }

  // Measures `intervals` (>= 50) refresh intervals with swap interval 1: mean and sd, s.
  void SyncTest(int intervals, double* mean_s, double* sd_s);
  // Whether the back buffer keeps what was drawn over a swap (measured: eight swaps of
  // colours one or two levels off the background, each read back at five points).
  bool ProbeKeptBackBuffer();
  const std::string& driver() const { return driver_; }
  std::string timestamp_source() const;
  const PairSize& pair_size() const { return size_; }
  const ClipLayout& layout() const { return layout_; }
  // The trial's arrangement in the window (framebuffer pixels from its top-left).
  const TrialLayout& trial_layout() const { return trial_; }
  // The trial's text, drawn with every full redraw of a trial: `question` in its band (if
  // the arrangement has one) and `label` over the reference (an XAB trial), each blended
  // over the clips' ground; the reference is framed by a white line.
  void SetTrialText(const TextRenderer& text, const std::string& question,
                    const std::string& label);

 private:
  void CreateProgram();
  void CreateTextures();

  const DisplayConfig config_;
  int clip_w_, clip_h_;
  double clip_background_[3] = {-1, -1, -1};  // RGB 0..1; -1: the protocol's
  GLFWwindow* window_ = nullptr;
  input::InputQueue input_;
  void DrawRect(const Rect& r, unsigned texture);
  // tex_: the text screen, the clips of set 0 (left, right, reference) and of set 1, then
  // the trial's question and the reference's label.
  static constexpr int kTextTexture = 0, kQuestionTexture = 7, kLabelTexture = 8, kTextures = 9;
  static int ClipTexture(int set, int side) { return 1 + 3 * set + side; }
  unsigned program_ = 0, vao_ = 0, vbo_ = 0, tex_[kTextures] = {};
  bool question_ = false, label_ = false;  // their textures hold text
  int rect_ = -1, flip_ = -1;
  int fb_w_ = 0, fb_h_ = 0;  // framebuffer size, pixels
  std::string driver_;
  std::unique_ptr<SwapClock> swap_clock_;
  PairSize size_;
  ClipLayout layout_;
  TrialLayout trial_;
};

}  // namespace facestudy::present
