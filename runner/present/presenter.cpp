#include "runner/present/presenter.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <stb_truetype.h>

#include <sched.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/common/version.h"
#include "runner/playback/clip_stream.h"
#include "runner/present/swap_clock.h"
#include "runner/schedule/schedule.h"
#include "stimuli/video/h264_writer.h"
#include "stimuli/video/movie_reader.h"

namespace facestudy::present {

namespace {
using Clock = std::chrono::steady_clock;
constexpr int kW = 960, kH = 640;      // the text screen's size, pixels
constexpr int kRingFrames = 12;        // movie frames decoded ahead of display, per clip
constexpr int kMaxRepeats = 2;         // repeats of one trial for dropped frames, at most
constexpr int kRealtimePriority = 10;  // SCHED_FIFO, with --realtime

struct KeyEvent {
  int key;
  Clock::time_point time;
};

// Context travels through the GLFW window's user pointer, not a global.
struct Events {
  std::deque<KeyEvent> keys;
  std::deque<unsigned> chars;
};

void OnKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  static_cast<Events*>(glfwGetWindowUserPointer(w))->keys.push_back({key, Clock::now()});
}
void OnChar(GLFWwindow* w, unsigned c) {
  static_cast<Events*>(glfwGetWindowUserPointer(w))->chars.push_back(c);
}

int KeyCode(const std::string& name) {
  if (name == "LEFT") return GLFW_KEY_LEFT;
  if (name == "RIGHT") return GLFW_KEY_RIGHT;
  if (name == "SPACE") return GLFW_KEY_SPACE;
  if (name == "ENTER") return GLFW_KEY_ENTER;
  if (name == "ESCAPE") return GLFW_KEY_ESCAPE;
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  return GLFW_KEY_UNKNOWN;
}

// Text in DejaVu Sans, word-wrapped, white on the background, as a kW x kH RGBA image.
class TextRenderer {
 public:
  TextRenderer() {
    for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                          "/usr/share/fonts/TTF/DejaVuSans.ttf"}) {
      std::ifstream in(p, std::ios::binary);
      if (in) {
        font_.assign((std::istreambuf_iterator<char>(in)), {});
        break;
      }
    }
    if (font_.empty() ||
        !stbtt_InitFont(&info_, reinterpret_cast<const unsigned char*>(font_.data()), 0))
      throw InputError("font", 0, "DejaVu Sans not found: apt-get install fonts-dejavu-core");
  }
  // BGRA, rows top-down (text is white: only the background's order matters).
  std::vector<uint8_t> Render(const std::string& text, const double bg[3]) const {
    std::vector<uint8_t> rgb(static_cast<size_t>(kW) * kH * 4, 255);
    for (size_t i = 0; i < rgb.size(); i += 4)
      for (int c = 0; c < 3; ++c) rgb[i + 2 - c] = static_cast<uint8_t>(bg[c] * 255);
    const float scale = stbtt_ScaleForPixelHeight(&info_, 26);
    int ascent, descent, gap;
    stbtt_GetFontVMetrics(&info_, &ascent, &descent, &gap);
    const int line_h = static_cast<int>((ascent - descent + gap) * scale * 1.3);
    // Word wrap.
    std::vector<std::string> lines{""};
    std::string word;
    auto width = [&](const std::string& s) {
      int w = 0;
      for (char ch : s) {
        int adv, lsb;
        stbtt_GetCodepointHMetrics(&info_, static_cast<unsigned char>(ch), &adv, &lsb);
        w += static_cast<int>(adv * scale);
      }
      return w;
    };
    auto flush = [&]() {
      if (word.empty()) return;
      const std::string cand = lines.back().empty() ? word : lines.back() + " " + word;
      if (width(cand) > kW - 120 && !lines.back().empty())
        lines.push_back(word);
      else
        lines.back() = cand;
      word.clear();
    };
    for (char ch : text) {
      if (ch == '\n')
        flush(), lines.push_back("");
      else if (ch == ' ')
        flush();
      else
        word += ch;
    }
    flush();
    int y = kH / 2 - static_cast<int>(lines.size()) * line_h / 2 + static_cast<int>(ascent * scale);
    for (const auto& l : lines) {
      int x = (kW - width(l)) / 2;
      for (char ch : l) {
        int w, h, xo, yo;
        unsigned char* bm = stbtt_GetCodepointBitmap(
            &info_, 0, scale, static_cast<unsigned char>(ch), &w, &h, &xo, &yo);
        for (int j = 0; j < h; ++j)
          for (int i = 0; i < w; ++i) {
            const int px = x + xo + i, py = y + yo + j;
            if (px < 0 || py < 0 || px >= kW || py >= kH) continue;
            const double a = bm[j * w + i] / 255.0;
            uint8_t* d = &rgb[(static_cast<size_t>(py) * kW + px) * 4];
            for (int c = 0; c < 3; ++c) d[c] = static_cast<uint8_t>(d[c] * (1 - a) + 255 * a);
          }
        stbtt_FreeBitmap(bm, nullptr);
        int adv, lsb;
        stbtt_GetCodepointHMetrics(&info_, static_cast<unsigned char>(ch), &adv, &lsb);
        x += static_cast<int>(adv * scale);
      }
      y += line_h;
    }
    return rgb;
  }

 private:
  std::string font_;
  stbtt_fontinfo info_{};
};

const char* kVs =
    "#version 330 core\nlayout(location=0) in vec2 p; out vec2 uv; uniform vec4 rect;\n"
    "uniform float flip;\n"
    "void main(){ uv = vec2(p.x, flip > 0.5 ? 1.0 - p.y : p.y);\n"
    "  gl_Position = vec4(rect.xy + p * rect.zw, 0, 1); }\n";
const char* kFs =
    "#version 330 core\nin vec2 uv; out vec4 c; uniform sampler2D t; void main(){ c = texture(t, "
    "uv); }\n";

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}
Clock::duration Duration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

struct SwapTime {
  Clock::time_point time;
  int64_t msc = -1;  // refresh counter (GLX_OML_sync_control), -1 without
};

// The pair's size on screen, in framebuffer pixels, from degrees of visual angle.
struct PairSize {
  double width_px = 0;                    // 0: fit to the window
  double shown_deg = 0;                   // what the participant sees (0: unknown)
  std::string note;                       // why the size differs from the protocol's, if it does
  double px_per_mm = 0, distance_mm = 0;  // to recompute shown_deg after rounding
};

PairSize SizeFromVisualAngle(const protocol::Protocol& p, GLFWmonitor* monitor, int fb_w, int fb_h,
                             int win_w, double pair_aspect) {
  PairSize s;
  if (p.pair_width_deg <= 0) return s;
  int wmm = 0, hmm = 0;
  glfwGetMonitorPhysicalSize(monitor, &wmm, &hmm);
  const GLFWvidmode* mode = glfwGetVideoMode(monitor);
  const double monitor_mm = p.monitor_width_mm > 0 ? p.monitor_width_mm : wmm;
  if (monitor_mm <= 0 || !mode) {
    s.note =
        "the monitor does not report its size; set monitor_width_mm in [display]: the pair "
        "is fitted to the window";
    return s;
  }
  // Screen pixels per mm, then framebuffer pixels (HiDPI) per screen pixel.
  const double px_per_mm = mode->width / monitor_mm * (win_w > 0 ? double(fb_w) / win_w : 1.0);
  const double d_mm = p.viewing_distance_cm * 10;
  const double width_mm = 2 * d_mm * std::tan(p.pair_width_deg * M_PI / 360);
  s.width_px = width_mm * px_per_mm;
  const double fit = std::min(double(fb_w), double(fb_h) * pair_aspect);
  if (s.width_px > fit) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "%.1f degrees need %.0f px, the window has %.0f: the pair is shown smaller",
                  p.pair_width_deg, s.width_px, fit);
    s.note = b;
    s.width_px = fit;
  }
  s.px_per_mm = px_per_mm, s.distance_mm = d_mm;  // shown_deg follows from the whole pixels
  return s;
}

class Screen {
 public:
  // clip_w x clip_h: the size of every clip (checked before), pixels.
  // monitor_index: which of GLFW's monitors (0: the primary) shows the full-screen window
  // and whose size the visual angle uses.
  Screen(const protocol::Protocol& p, Events* events, int clip_w, int clip_h, int monitor_index)
      : p_(p), clip_w_(clip_w), clip_h_(clip_h) {
    if (!glfwInit())
      throw InputError(
          "display", 0,
          "no display for the presenter: run on X11/Wayland, or under Xvfb (xvfb-run)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    // No depth or stencil buffer: nothing here needs them, and without them llvmpipe
    // takes its fast path for a textured rectangle (copying whole tiles).
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    if (monitor_index < 0 || (monitor_index > 0 && monitor_index >= count)) {
      glfwTerminate();
      throw InputError("--monitor", 0,
                       "monitor " + std::to_string(monitor_index) + " does not exist (" +
                           std::to_string(count) + " connected, counted from 0)");
    }
    GLFWmonitor* primary = monitor_index == 0 ? glfwGetPrimaryMonitor() : monitors[monitor_index];
    GLFWmonitor* monitor = p.fullscreen ? primary : nullptr;
    int w = kW, h = kH;
    if (monitor) {
      const GLFWvidmode* mode = glfwGetVideoMode(monitor);
      w = mode->width, h = mode->height;
    }
    window_ = glfwCreateWindow(w, h, "facestudy", monitor, nullptr);
    if (!window_) {
      glfwTerminate();
      throw InputError(
          "display", 0,
          "cannot open an OpenGL 3.3 core window (install libgl1-mesa-dri, or a GPU driver)");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window_, events);
    glfwSetKeyCallback(window_, OnKey);
    glfwSetCharCallback(window_, OnChar);
    driver_ = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    swap_clock_ = SwapClock::ForWindow(window_);
    int fw, fh, ww, wh;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glfwGetWindowSize(window_, &ww, &wh);
    fb_w_ = fw, fb_h_ = fh;  // the window cannot be resized: asked once, not per refresh
    if (primary) size_ = SizeFromVisualAngle(p, primary, fw, fh, ww, 2.0 * clip_w / clip_h);
    // Each clip is scaled to its size on screen by the decoder (bicubic), so the display
    // copies it pixel for pixel at whole-pixel positions.
    // The width is rounded to an even number of pixels: odd widths make the decoders'
    // scaling about 10x slower (see MovieReader), starving the presenter of its cores.
    const double scale = Scale(true, fw, fh);
    shown_w_ = 2 * static_cast<int>(std::lround(clip_w_ * scale / 2));
    if (2 * shown_w_ > fw) shown_w_ -= 2;
    shown_w_ = std::max(2, shown_w_);
    shown_h_ = std::max(1, static_cast<int>(std::lround(clip_h_ * scale)));
    if (size_.px_per_mm > 0)
      size_.shown_deg =
          2 * std::atan(2.0 * shown_w_ / size_.px_per_mm / 2 / size_.distance_mm) * 180 / M_PI;
    const GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(vs, 1, &kVs, nullptr), glCompileShader(vs);
    glShaderSource(fs, 1, &kFs, nullptr), glCompileShader(fs);
    program_ = glCreateProgram();
    glAttachShader(program_, vs), glAttachShader(program_, fs), glLinkProgram(program_);
    glDeleteShader(vs), glDeleteShader(fs);
    rect_ = glGetUniformLocation(program_, "rect");
    flip_ = glGetUniformLocation(program_, "flip");
    // A fan of four vertices: llvmpipe recognises a fan (or a pair of triangles, not a
    // strip) as a screen-aligned rectangle, and a rectangle of one texel per pixel as a
    // copy of memory (a strip is shaded pixel by pixel, several times slower).
    const float quad[] = {0, 0, 1, 0, 1, 1, 0, 1};
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glGenTextures(5, tex_);
    for (int i = 0; i < 5; ++i) {
      const bool text = i == kTextTexture;
      // The clips arrive at their size on screen and are copied pixel for pixel (nearest
      // sampling, which llvmpipe also draws 30 % faster); the text screen is filtered.
      const GLint filter =
          !text || std::abs(Scale(false, fw, fh) - 1.0) < 1e-9 ? GL_NEAREST : GL_LINEAR;
      glBindTexture(GL_TEXTURE_2D, tex_[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      // Unsized GL_RGBA lets the driver store the texture as the BGRA it is given, so an
      // upload is a copy (llvmpipe converts a sized GL_RGBA8 to RGBA on every upload).
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, text ? kW : shown_w_, text ? kH : shown_h_, 0,
                   GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~Screen() {
    glDeleteTextures(5, tex_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  // Measures `intervals` (>= 50) refresh intervals with swap interval 1.
  void SyncTest(int intervals, double* mean_s, double* sd_s) {
    std::vector<double> dt;
    SwapTime last{};
    for (int i = 0; i <= intervals; ++i) {
      glClearColor(static_cast<float>(p_.background[0]), static_cast<float>(p_.background[1]),
                   static_cast<float>(p_.background[2]), 1);
      glClear(GL_COLOR_BUFFER_BIT);
      const SwapTime now = Swap();
      if (i > 0) dt.push_back(Seconds(now.time - last.time));
      last = now;
    }
    double m = 0, v = 0;
    for (double x : dt) m += x / static_cast<double>(dt.size());
    for (double x : dt) v += (x - m) * (x - m) / static_cast<double>(dt.size() - 1);
    *mean_s = m, *sd_s = std::sqrt(v);
  }
  // Whether the back buffer keeps what was drawn over a swap, as a copy swap does (Mesa's
  // software drivers, EGL_BUFFER_PRESERVED), so a held refresh can swap without redrawing.
  // GLX does not say (GLFW chooses a config whose swap method is undefined, and Xvfb has no
  // GLX_EXT_buffer_age), so it is measured: eight swaps of eight colours one or two levels
  // from the background (invisible), each read back after its swap at five points. A
  // flipping driver reads back an older colour and is redrawn every refresh.
  bool ProbeKeptBackBuffer() {
    glReadBuffer(GL_BACK);
    int base[3];
    for (int c = 0; c < 3; ++c)
      base[c] = std::clamp(static_cast<int>(std::lround(p_.background[c] * 255)), 0, 239);
    const int xs[5] = {0, fb_w_ - 1, 0, fb_w_ - 1, fb_w_ / 2};
    const int ys[5] = {0, 0, fb_h_ - 1, fb_h_ - 1, fb_h_ / 2};
    bool kept = true;
    for (int i = 0; i < 8; ++i) {
      const int want[3] = {base[0] + (i & 1), base[1] + ((i >> 1) & 1), base[2] + 2 * (i >> 2)};
      glClearColor(want[0] / 255.f, want[1] / 255.f, want[2] / 255.f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      Swap();
      for (int k = 0; k < 5; ++k) {
        uint8_t px[4];
        glReadPixels(xs[k], ys[k], 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        for (int c = 0; c < 3; ++c) kept = kept && px[c] == want[c];
      }
    }
    return kept;
  }
  // One clip of texture set `set` (0 or 1: two sets, so the next movie frame can be
  // uploaded while the current one is still shown), `side` 0 left, 1 right; shown_w x
  // shown_h, BGRA, rows bottom-up, so the clips are drawn unflipped: one texel per pixel in
  // both directions, which llvmpipe copies instead of shading. BGRA is the layout drivers,
  // llvmpipe included, copy and sample without conversion.
  void UploadClip(int set, int side, const std::vector<uint8_t>& bgra) {
    glBindTexture(GL_TEXTURE_2D, tex_[ClipTexture(set, side)]);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, shown_w_, shown_h_, GL_BGRA, GL_UNSIGNED_BYTE,
                    bgra.data());
  }
  // The text screen: kW x kH, BGRA, rows top-down.
  void UploadText(const std::vector<uint8_t>& bgra) {
    glBindTexture(GL_TEXTURE_2D, tex_[kTextTexture]);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kW, kH, GL_BGRA, GL_UNSIGNED_BYTE, bgra.data());
  }
  // Draws the pair (the clips of texture set `set`) at its size in degrees, or fitted; or
  // the text. Without `clear` only the clips are drawn over what the back buffer holds:
  // for a kept back buffer (ProbeKeptBackBuffer) whose background around the pair is
  // already drawn.
  void Draw(bool pair, bool clear = true, int set = 0) {
    const int fw = fb_w_, fh = fb_h_;
    glViewport(0, 0, fw, fh);
    const double* bg = pair && clip_background_[0] >= 0 ? clip_background_ : p_.background;
    glClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2]),
                 1);
    if (clear || !pair) glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program_);
    glBindVertexArray(vao_);
    if (pair) {
      // Whole-pixel viewports: texel centres fall on pixel centres.
      const int left = (fw - 2 * shown_w_) / 2, bottom = (fh - shown_h_) / 2;
      glUniform4f(rect_, -1, -1, 2, 2);
      glUniform1f(flip_, 0);
      for (int i = 0; i < 2; ++i) {
        glViewport(left + i * shown_w_, bottom, shown_w_, shown_h_);
        glBindTexture(GL_TEXTURE_2D, tex_[ClipTexture(set, i)]);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
      }
      return;
    }
    const double s = Scale(false, fw, fh);
    const float w = static_cast<float>(2 * kW * s / fw), h = static_cast<float>(2 * kH * s / fh);
    glBindTexture(GL_TEXTURE_2D, tex_[kTextTexture]);
    glUniform4f(rect_, -w / 2, -h / 2, w, h);
    glUniform1f(flip_, 1);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  }
  // Framebuffer pixels per image pixel: the pair at its size in degrees, or fitted.
  double Scale(bool pair, int fw, int fh) const {
    const double cw = pair ? 2.0 * clip_w_ : kW, ch = pair ? clip_h_ : kH;
    if (pair && size_.width_px > 0) return size_.width_px / cw;
    return std::min(fw / cw, fh / ch);
  }
  // Waits until the drawing issued so far is done (Psychtoolbox's DrawingFinished): a
  // software renderer such as llvmpipe rasterizes only now, and doing it before the
  // deadline leaves the swap itself short and steady.
  void Finish() { glFinish(); }
  // Swaps and waits for the swap to complete: the OML time of the vertical blank where
  // the driver offers it, else glFinish and the steady clock.
  SwapTime Swap() {
    glfwSwapBuffers(window_);
    SwapTime t;
    if (swap_clock_ && swap_clock_->WaitForSwaps(&t.time, &t.msc)) return t;
    glFinish();
    t.time = Clock::now();
    t.msc = -1;
    return t;
  }
  void Poll() { glfwPollEvents(); }
  // Handles events (keys get their timestamps in the callbacks) until `deadline`.
  void WaitEventsUntil(Clock::time_point deadline) {
    // glfwWaitEventsTimeout may wake a little late; the last 1.5 ms is slept precisely.
    while (true) {
      const double left = Seconds(deadline - Clock::now());
      if (left <= 1.5e-3) break;
      glfwWaitEventsTimeout(left - 1.5e-3);
    }
    glfwPollEvents();
    std::this_thread::sleep_until(deadline);
  }
  bool Closed() const { return glfwWindowShouldClose(window_); }
  const std::string& driver() const { return driver_; }
  std::string timestamp_source() const {
    return swap_clock_ ? "GLX_OML_sync_control" : "glFinish + steady clock";
  }
  const PairSize& pair_size() const { return size_; }
  // Around the pair, the background of the clips themselves: the protocol's colour after
  // an H.264 round trip is a shade off, which would show the clips' edges as a faint box.
  // Per channel, the median of a row 8 pixels below the top of the frame (BGRA, rows
  // bottom-up); the outermost rows differ again (chroma at the edge).
  void SetClipBackground(const std::vector<uint8_t>& bgra) {
    const int y = shown_h_ - 1 - std::min(8, shown_h_ / 2);
    for (int c = 0; c < 3; ++c) {
      std::vector<uint8_t> row(static_cast<size_t>(shown_w_));
      for (int x = 0; x < shown_w_; ++x)
        row[static_cast<size_t>(x)] =
            bgra[(static_cast<size_t>(y) * shown_w_ + x) * 4 + static_cast<size_t>(2 - c)];
      std::nth_element(row.begin(), row.begin() + row.size() / 2, row.end());
      clip_background_[c] = row[row.size() / 2] / 255.0;
    }
  }
  int shown_width() const { return shown_w_; }  // of one clip on screen, pixels
  int shown_height() const { return shown_h_; }

 private:
  const protocol::Protocol& p_;
  int clip_w_, clip_h_, shown_w_ = 0, shown_h_ = 0;
  double clip_background_[3] = {-1, -1, -1};  // RGB 0..1; -1: the protocol's
  GLFWwindow* window_ = nullptr;
  // tex_: the text screen, then the clips of set 0 (left, right) and of set 1.
  static constexpr int kTextTexture = 0;
  static int ClipTexture(int set, int side) { return 1 + 2 * set + side; }
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, tex_[5] = {0, 0, 0, 0, 0};
  GLint rect_ = -1, flip_ = -1;
  int fb_w_ = 0, fb_h_ = 0;  // framebuffer size, pixels
  std::string driver_;
  std::unique_ptr<SwapClock> swap_clock_;
  PairSize size_;
};

// "host (Linux 6.1.0 x86_64, 16 cores)": where a session ran, for the session record.
std::string MachineName() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  utsname u{};
  uname(&u);
  return std::string(host) + " (" + u.sysname + " " + u.release + " " + u.machine + ", " +
         std::to_string(std::thread::hardware_concurrency()) + " cores)";
}

// The two clips of a trial, decoding ahead of display.
struct PairStreams {
  std::string expression;
  bool a_left = false;
  std::unique_ptr<playback::ClipStream> left, right;
};

}  // namespace

SessionSummary RunSession(const protocol::Protocol& p, store::StudyStore& store,
                          const SessionOptions& o) {
  if (store.IsFinished(o.participant) && !o.allow_finished)
    throw InputError(o.participant, 0,
                     "has already finished this study (pass --again to run more)");
  // Every stimulus is opened and decoded before anything is shown; all clips must have
  // one size, so both sides of every pair are drawn at the same scale.
  std::map<std::string, int> movie_frames;
  int clip_w = 0, clip_h = 0;
  for (const auto& pair : p.pairs)
    for (const auto& m : {pair.movie_a, pair.movie_b}) {
      const video::MovieInfo info = video::ProbeMovie(p.stimuli / m);
      if (info.frames < 1) throw InputError((p.stimuli / m).string(), 0, "has no decodable frames");
      if (clip_w == 0) clip_w = info.width, clip_h = info.height;
      if (info.width != clip_w || info.height != clip_h)
        throw InputError((p.stimuli / m).string(), 0,
                         "is " + std::to_string(info.width) + " x " + std::to_string(info.height) +
                             " pixels; the other clips are " + std::to_string(clip_w) + " x " +
                             std::to_string(clip_h));
      movie_frames[m] = info.frames;
    }
  // Real-time priority before the window exists, so the driver's threads inherit it;
  // dropped again when the session ends, however it ends.
  SessionSummary sum;
  struct Scheduling {
    bool raised = false;
    ~Scheduling() {
      if (!raised) return;
      sched_param normal{};
      normal.sched_priority = 0;
      sched_setscheduler(0, SCHED_OTHER, &normal);
    }
  } scheduling;
  if (o.realtime) {
    sched_param rt{};
    rt.sched_priority = kRealtimePriority;
    if (sched_setscheduler(0, SCHED_FIFO, &rt) == 0) {
      scheduling.raised = true;
      sum.scheduling = "SCHED_FIFO " + std::to_string(kRealtimePriority);
    } else {
      std::fprintf(stderr,
                   "facestudy: warning: no real-time priority (%s; needs root, CAP_SYS_NICE or "
                   "an rtprio limit): running at normal priority\n",
                   std::strerror(errno));
    }
  }
  Events events;
  Screen screen(p, &events, clip_w, clip_h, o.monitor);
  TextRenderer text;
  sum.driver = screen.driver();
  sum.timestamp_source = screen.timestamp_source();
  sum.pair_width_deg = screen.pair_size().shown_deg;
  if (!screen.pair_size().note.empty())
    std::fprintf(stderr, "facestudy: warning: pair size: %s\n", screen.pair_size().note.c_str());
  const double period = 1.0 / p.refresh_hz;
  double mean = 0, sd = 0;
  screen.SyncTest(60, &mean, &sd);
  const bool vsync = std::abs(mean - period) < 0.1 * period && sd < 0.2e-3;
  sum.timing_mode = vsync ? "vsync" : "paced";
  sum.measured_refresh_hz = mean > 0 ? 1.0 / mean : 0;
  if (!vsync && o.timing_policy == "vsync")
    throw InputError("display", 0,
                     "no real vsync (measured interval " + std::to_string(mean * 1e3) +
                         " ms) and the timing policy is \"vsync\" (the protocol's [timing] "
                         "policy, or --strict): refusing to run the study; --timing-policy "
                         "paced-ok runs it with paced timing, recorded as such");
  // The plan is stored only once the display is known to work and the timing allowed.
  store.SavePlan(o.participant, schedule::MakeSchedule(p, o.participant));
  auto plan = store.Plan(o.participant);  // with the repeats planned in earlier sessions
  if (!vsync) {
    std::fprintf(stderr,
                 "facestudy: warning: no real vsync (measured interval %.3f ms, sd %.3f ms, "
                 "nominal %.3f ms): pacing swaps by the clock; timing = paced\n",
                 mean * 1e3, sd * 1e3, period * 1e3);
  }
  // Held refreshes swap without drawing where the back buffer is kept (measured);
  // FACESTUDY_REDRAW=1 draws every refresh whole, for comparison.
  const bool kept = !std::getenv("FACESTUDY_REDRAW") && screen.ProbeKeptBackBuffer();
  sum.back_buffer = kept ? "kept" : "redrawn";
  const long long session = store.StartSession(
      o.participant,
      {MachineName(), sum.driver, sum.timing_mode, kVersion, sum.measured_refresh_hz,
       sum.timestamp_source, sum.pair_width_deg, sum.scheduling, sum.back_buffer, o.timing_policy});

  // Paced mode: swaps at the nominal rate by the clock, handling events (and so
  // timestamping keys) while waiting. With vsync the swap itself waits for the refresh.
  auto next_time = Clock::now();
  double swap_call_s = 0;  // duration of the last swap call (paced: the driver's work)
  auto swap_paced = [&]() {
    if (!vsync) {
      next_time = NextPacedDeadline(next_time, Duration(period), Clock::now());
      screen.WaitEventsUntil(next_time);
    }
    const auto t0 = Clock::now();
    const SwapTime t = screen.Swap();
    swap_call_s = Seconds(Clock::now() - t0);
    return t;
  };
  // One poll for a key (any key when `accepted` is empty); a pending autopilot key is
  // pressed once its delay after `shown` has passed. Returns GLFW_KEY_UNKNOWN for none yet.
  auto poll_key = [&](const std::vector<int>& accepted, std::string& auto_key, double delay,
                      Clock::time_point shown) -> KeyEvent {
    screen.Poll();
    if (screen.Closed()) return {GLFW_KEY_ESCAPE, Clock::now()};
    if (!auto_key.empty() && Clock::now() >= shown + Duration(delay)) {
      events.keys.push_back({KeyCode(auto_key), Clock::now()});
      auto_key.clear();
    }
    while (!events.keys.empty()) {
      const KeyEvent k = events.keys.front();
      events.keys.pop_front();
      if (k.key == GLFW_KEY_ESCAPE) return k;
      if (accepted.empty() || std::find(accepted.begin(), accepted.end(), k.key) != accepted.end())
        return k;
    }
    return {GLFW_KEY_UNKNOWN, {}};
  };
  auto show_text = [&](const std::string& t) {
    screen.UploadText(text.Render(t, p.background));
    screen.Draw(false);
    return swap_paced().time;
  };
  // A text screen until a key; Escape pauses, Escape again quits.
  auto text_screen = [&](const std::string& t, const std::vector<int>& accepted,
                         const std::string& item) -> int {
    auto shown = show_text(t);
    double delay = 0;
    std::string auto_key =
        o.autopilot ? o.autopilot(item.empty() ? "instructions" : "question", false, item, &delay)
                    : "";
    while (true) {
      const KeyEvent k = poll_key(accepted, auto_key, delay, shown);
      if (k.key == GLFW_KEY_UNKNOWN) {
        screen.Draw(false);
        swap_paced();
        continue;
      }
      if (k.key != GLFW_KEY_ESCAPE) return k.key;
      shown = show_text(
          "Paused. Press Escape again to quit (everything so far is saved), any other key to go "
          "on.");
      std::string none;
      KeyEvent again{GLFW_KEY_UNKNOWN, {}};
      while (again.key == GLFW_KEY_UNKNOWN) {
        again = poll_key({}, none, 0, shown);
        screen.Draw(false);
        swap_paced();
      }
      if (again.key == GLFW_KEY_ESCAPE) return GLFW_KEY_ESCAPE;
      shown = show_text(t);
    }
  };

  // The clips of a planned trial, opened (decoding starts at once on two threads).
  // The clips of one trial pass their frame buffers on to those of the next.
  auto frame_pool = std::make_shared<playback::FramePool>();
  auto open_pair = [&](const schedule::PlannedTrial& tr) {
    const protocol::Pair* pair = nullptr;
    for (const auto& q : p.pairs)
      if (q.expression == tr.expression) pair = &q;
    if (!pair) throw InputError(p.file.string(), 0, "no pair for expression " + tr.expression);
    // Both loop over the shorter clip's frames, so they stay frame-locked.
    const int n = std::min(movie_frames[pair->movie_a], movie_frames[pair->movie_b]);
    auto streams = std::make_unique<PairStreams>();
    streams->expression = tr.expression, streams->a_left = tr.a_left;
    const int w = screen.shown_width(), h = screen.shown_height();
    streams->left = std::make_unique<playback::ClipStream>(
        p.stimuli / (tr.a_left ? pair->movie_a : pair->movie_b), n, kRingFrames, w, h,
        video::MovieReader::Pixels::kBgraBottomUp, frame_pool);
    streams->right = std::make_unique<playback::ClipStream>(
        p.stimuli / (tr.a_left ? pair->movie_b : pair->movie_a), n, kRingFrames, w, h,
        video::MovieReader::Pixels::kBgraBottomUp, frame_pool);
    return streams;
  };

  const int left_key = KeyCode(p.key_left), right_key = KeyCode(p.key_right);
  const int fpm = p.refreshes_per_movie_frame();
  const int first = store.FirstUnanswered(o.participant);
  std::unique_ptr<PairStreams> prefetched;
  if (first <= static_cast<int>(plan.size())) prefetched = open_pair(plan[first - 1]);
  if (first <= static_cast<int>(plan.size()) &&
      text_screen(first == 1 ? p.instructions_start : "Welcome back. Press any key to continue.",
                  {}, "") == GLFW_KEY_ESCAPE) {
    sum.quit_early = true;
    return sum;
  }
  for (int t = first; t <= static_cast<int>(plan.size()); ++t) {
    const schedule::PlannedTrial tr = plan[t - 1];  // a copy: a repeat replaces `plan`
    if (t > first && tr.block != plan[t - 2].block &&
        text_screen(p.instructions_block_break, {}, "") == GLFW_KEY_ESCAPE) {
      sum.quit_early = true;
      return sum;
    }
    std::unique_ptr<PairStreams> streams;
    if (prefetched && prefetched->expression == tr.expression && prefetched->a_left == tr.a_left)
      streams = std::move(prefetched);
    else
      streams = open_pair(tr);
    prefetched.reset();
    streams->left->WaitFilled(kRingFrames);
    streams->right->WaitFilled(kRingFrames);
    SwapTime onset{}, last{};
    int dropped = 0, refreshes = 0;
    double interval_max = 0;
    std::vector<double> work_ms, new_frame_ms;
    int shown_set = 0;  // the texture set on screen (Screen::UploadClip)
    KeyEvent key{GLFW_KEY_UNKNOWN, {}};
    double delay = 0;
    std::string auto_key =
        o.autopilot ? o.autopilot("trial", tr.a_left, tr.expression, &delay) : "";
    next_time = Clock::now();
    events.keys.clear();
    while (true) {
      const auto work_start = Clock::now();
      // Movie frame k of both clips shows from refresh k * fpm on, in the same swap; the
      // streams wrap n-1 -> 0 exactly. With held refreshes (fpm > 1) frame k+1 goes into
      // the other texture set on the refresh after frame k first shows, so no refresh
      // both uploads and draws; with a kept back buffer the held ones draw nothing.
      const int phase = refreshes % fpm;
      auto upload = [&](int set) {
        const std::vector<uint8_t>& left_frame = streams->left->Pop();
        if (refreshes == 0) screen.SetClipBackground(left_frame);
        screen.UploadClip(set, 0, left_frame);
        screen.UploadClip(set, 1, streams->right->Pop());
      };
      if (refreshes == 0 || (phase == 0 && fpm == 1))
        upload(shown_set);
      else if (phase == 0)
        shown_set = 1 - shown_set;
      if (fpm > 1 && phase == 1) upload(1 - shown_set);
      if (phase == 0 || !kept) screen.Draw(true, refreshes == 0 || !kept, shown_set);
      screen.Finish();
      const double draw_s = Seconds(Clock::now() - work_start);
      const SwapTime when = swap_paced();
      // Work per refresh: upload, draw and, when paced, the swap call (with vsync the
      // swap call includes the wait for the refresh and is left out).
      work_ms.push_back(1e3 * (draw_s + (vsync ? 0 : swap_call_s)));
      if (phase == 0) new_frame_ms.push_back(work_ms.back());
      if (refreshes == 0) {
        onset = when;
      } else {
        const double dt = Seconds(when.time - last.time);
        interval_max = std::max(interval_max, dt);
        if (when.msc >= 0 && last.msc >= 0)
          dropped += static_cast<int>(std::max<int64_t>(0, when.msc - last.msc - 1));
        else
          dropped += DroppedByInterval(dt, period);
      }
      last = when;
      ++refreshes;
      if (vsync) screen.Poll();  // paced: events were handled while waiting
      if (!auto_key.empty() && when.time >= onset.time + Duration(delay)) {
        events.keys.push_back({KeyCode(auto_key), Clock::now()});
        auto_key.clear();
      }
      while (!events.keys.empty() && key.key == GLFW_KEY_UNKNOWN) {
        const KeyEvent k = events.keys.front();
        events.keys.pop_front();
        if (k.time < onset.time) continue;  // pressed before the first frame was shown
        if (k.key == left_key || k.key == right_key || k.key == GLFW_KEY_ESCAPE) key = k;
      }
      if (screen.Closed()) key = {GLFW_KEY_ESCAPE, Clock::now()};
      if (key.key != GLFW_KEY_UNKNOWN) break;
    }
    // The next trial's clips start decoding now, while this one is stored.
    if (key.key != GLFW_KEY_ESCAPE && t < static_cast<int>(plan.size()))
      prefetched = open_pair(plan[t]);
    if (key.key == GLFW_KEY_ESCAPE) {
      streams.reset();
      if (text_screen("Paused. Press Escape again to quit (everything so far is saved), any other "
                      "key to repeat this trial.",
                      {}, "") == GLFW_KEY_ESCAPE) {
        sum.quit_early = true;
        return sum;
      }
      --t;  // the trial was not answered: show it again
      continue;
    }
    const bool response_left = key.key == left_key;
    // Keys pressed before the first frame were left out above, so rt >= 0.
    const double rt = Seconds(key.time - onset.time);
    store::TrialRecord rec{o.participant,
                           tr.expression,
                           tr.block,
                           tr.index,
                           tr.a_left,
                           response_left,
                           response_left == tr.a_left ? 1 : 0,
                           rt,
                           refreshes,
                           dropped};
    std::sort(work_ms.begin(), work_ms.end());
    std::sort(new_frame_ms.begin(), new_frame_ms.end());
    rec.timing = {work_ms[work_ms.size() / 2], work_ms.back(), 1e3 * interval_max,
                  streams->left->underruns() + streams->right->underruns(),
                  new_frame_ms[new_frame_ms.size() / 2]};
    rec.repeat_of = tr.repeat_of;
    const bool repeat = p.repeat_dropped_trials && dropped > 0 &&
                        store.RepeatCount(o.participant, tr.index) < kMaxRepeats;
    store.RecordTrial(session, rec, repeat);
    if (repeat) {
      std::fprintf(stderr,
                   "facestudy: trial %d (%s) dropped %d frame(s): shown again at the end of "
                   "block %d\n",
                   tr.index, tr.expression.c_str(), dropped, tr.block);
      plan = store.Plan(o.participant);
      ++sum.repeated_trials;
      prefetched.reset();  // the next planned trial may have changed
      if (t < static_cast<int>(plan.size())) prefetched = open_pair(plan[t]);
    }
    sum.dropped_refreshes += dropped;
    sum.max_work_ms = std::max(sum.max_work_ms, rec.timing.work_ms_max);
    sum.work_ms_medians.push_back(rec.timing.work_ms_median);
    ++sum.trials;
  }
  // The questionnaire.
  if (!p.instructions_end.empty()) text_screen(p.instructions_end, {}, "");
  std::map<std::string, std::string> answers;
  for (const auto& q : p.questionnaire) {
    if (q.type == "number") {
      std::string value;
      events.chars.clear();
      auto shown = show_text(q.prompt + "\n\n(type the number, then Enter)\n\n" + value);
      double delay = 0;
      std::string typed = o.autopilot ? o.autopilot("question", false, q.id, &delay) : "";
      bool done = false;
      while (!done) {
        screen.Poll();
        if (!typed.empty() && Clock::now() >= shown + std::chrono::duration_cast<Clock::duration>(
                                                          std::chrono::duration<double>(delay))) {
          for (char c : typed) events.chars.push_back(static_cast<unsigned>(c));
          events.keys.push_back({GLFW_KEY_ENTER, Clock::now()});
          typed.clear();
        }
        bool changed = false;
        while (!events.chars.empty()) {
          const unsigned c = events.chars.front();
          events.chars.pop_front();
          if (c >= '0' && c <= '9' && value.size() < 4)
            value += static_cast<char>(c), changed = true;
        }
        while (!events.keys.empty()) {
          const int k = events.keys.front().key;
          events.keys.pop_front();
          if ((k == GLFW_KEY_ENTER || k == GLFW_KEY_KP_ENTER) && !value.empty()) done = true;
          if (k == GLFW_KEY_BACKSPACE && !value.empty()) value.pop_back(), changed = true;
        }
        if (changed)
          shown = show_text(q.prompt + "\n\n(type the number, then Enter)\n\n" + value);
        else
          screen.Draw(false), swap_paced();
      }
      answers[q.id] = value;
      continue;
    }
    std::vector<std::string> options = q.options;
    if (q.type == "scale") options = {"1", "2", "3", "4", "5"};
    std::string prompt = q.prompt + "\n\n";
    std::vector<int> keys;
    for (size_t i = 0; i < options.size() && i < 9; ++i) {
      prompt += std::to_string(i + 1) + " = " + options[i] + "   ";
      keys.push_back(GLFW_KEY_1 + static_cast<int>(i));
      keys.push_back(GLFW_KEY_KP_1 + static_cast<int>(i));
    }
    const int k = text_screen(prompt, keys, q.id);
    if (k == GLFW_KEY_ESCAPE) break;
    const int idx = k >= GLFW_KEY_KP_1 ? k - GLFW_KEY_KP_1 : k - GLFW_KEY_1;
    answers[q.id] = options[static_cast<size_t>(idx)];
  }
  store.SaveAnswers(o.participant, answers);
  store.Finish(o.participant, session);
  return sum;
}

}  // namespace facestudy::present
