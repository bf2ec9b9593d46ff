#include "runner/present/glfw_display.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "runner/present/glfw_input.h"
#include "runner/present/swap_clock.h"

namespace facestudy::present {

namespace {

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

GLuint CompiledShader(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[512] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw InputError("display", 0, std::string("the driver does not compile a shader: ") + log);
  }
  return s;
}

// The arrangement centred in the framebuffer (its rows counted so that a pair sits where
// it always has: (fb_h - h) / 2 from the bottom).
TrialLayout PlacedInWindow(TrialLayout t, int fb_w, int fb_h) {
  const int x0 = (fb_w - t.width) / 2, y0 = fb_h - (fb_h - t.height) / 2 - t.height;
  for (Rect* r : {&t.left, &t.right, &t.reference, &t.question, &t.label})
    if (r->w > 0) r->x += x0, r->y += y0;
  return t;
}

}  // namespace

GlfwDisplay::GlfwDisplay(const DisplayConfig& p, int clip_w, int clip_h, int monitor_index)
    : config_(p), clip_w_(clip_w), clip_h_(clip_h) {
  if (!glfwInit())
    throw InputError("display", 0,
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
    throw InputError(OptionField("monitor"), 0,
                     "monitor " + std::to_string(monitor_index) + " does not exist (" +
                         std::to_string(count) + " connected, counted from 0)");
  }
  GLFWmonitor* primary = monitor_index == 0 ? glfwGetPrimaryMonitor() : monitors[monitor_index];
  GLFWmonitor* monitor = p.fullscreen ? primary : nullptr;
  int w = kTextWidth, h = kTextHeight;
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
  InstallInputCallbacks(window_, &input_);
  driver_ = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  swap_clock_ = SwapClock::ForWindow(window_);
  int ww, wh;
  glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);  // not resizable: asked once
  glfwGetWindowSize(window_, &ww, &wh);
  if (primary) {
    MonitorGeometry g;
    int wmm = 0, hmm = 0;
    glfwGetMonitorPhysicalSize(primary, &wmm, &hmm);
    g.width_mm = wmm;
    if (const GLFWvidmode* mode = glfwGetVideoMode(primary)) g.mode_width_px = mode->width;
    size_ =
        SizeFromVisualAngle(p.geometry, g, fb_w_, fb_h_, ww, 2.0 * clip_w / clip_h, p.arrangement);
  }
  // Each clip is scaled to its size on screen by the decoder (bicubic), so the display
  // copies it pixel for pixel at whole-pixel positions.
  layout_ = LayOutClips(size_, clip_w_, clip_h_, fb_w_, fb_h_, p.arrangement);
  size_.shown_deg = layout_.shown_deg;
  trial_ =
      PlacedInWindow(ArrangeClips(p.arrangement, layout_.shown_w, layout_.shown_h), fb_w_, fb_h_);
  try {
    CreateProgram();
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  CreateTextures();
}

void GlfwDisplay::CreateProgram() {
  const GLuint vs = CompiledShader(GL_VERTEX_SHADER, kVs);
  const GLuint fs = CompiledShader(GL_FRAGMENT_SHADER, kFs);
  program_ = glCreateProgram();
  glAttachShader(program_, vs), glAttachShader(program_, fs), glLinkProgram(program_);
  glDeleteShader(vs), glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (!linked) throw InputError("display", 0, "the driver does not link the presenter's shaders");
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
}

void GlfwDisplay::CreateTextures() {
  glGenTextures(kTextures, tex_);
  for (int i = 0; i < kTextures; ++i) {
    const bool text = i == kTextTexture;
    const Rect* band = i == kQuestionTexture ? &trial_.question
                       : i == kLabelTexture  ? &trial_.label
                                             : nullptr;
    // The clips arrive at their size on screen and are copied pixel for pixel (nearest
    // sampling, which llvmpipe also draws 30 % faster); the text screen is filtered.
    const GLint filter =
        !text || std::abs(TextScale(fb_w_, fb_h_) - 1.0) < 1e-9 ? GL_NEAREST : GL_LINEAR;
    glBindTexture(GL_TEXTURE_2D, tex_[i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    // Unsized GL_RGBA lets the driver store the texture as the BGRA it is given, so an
    // upload is a copy (llvmpipe converts a sized GL_RGBA8 to RGBA on every upload).
    const int w = text ? kTextWidth : band ? std::max(1, band->w) : layout_.shown_w;
    const int h = text ? kTextHeight : band ? std::max(1, band->h) : layout_.shown_h;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

GlfwDisplay::~GlfwDisplay() {
  glDeleteTextures(kTextures, tex_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwDisplay::SyncTest(int intervals, double* mean_s, double* sd_s) {
  std::vector<double> dt;
  SwapTime last{};
  for (int i = 0; i <= intervals; ++i) {
    glClearColor(static_cast<float>(config_.background[0]),
                 static_cast<float>(config_.background[1]),
                 static_cast<float>(config_.background[2]), 1);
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

bool GlfwDisplay::ProbeKeptBackBuffer() {
  glReadBuffer(GL_BACK);
  int base[3];
  for (int c = 0; c < 3; ++c)
    base[c] = std::clamp(static_cast<int>(std::lround(config_.background[c] * 255)), 0, 239);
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

void GlfwDisplay::UploadClip(int set, int side, const std::vector<uint8_t>& bgra) {
  glBindTexture(GL_TEXTURE_2D, tex_[ClipTexture(set, side)]);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, layout_.shown_w, layout_.shown_h, GL_BGRA,
                  GL_UNSIGNED_BYTE, bgra.data());
}

void GlfwDisplay::UploadText(const std::vector<uint8_t>& bgra) {
  glBindTexture(GL_TEXTURE_2D, tex_[kTextTexture]);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kTextWidth, kTextHeight, GL_BGRA, GL_UNSIGNED_BYTE,
                  bgra.data());
}

void GlfwDisplay::Draw(bool pair, bool clear, int set) {
  const int fw = fb_w_, fh = fb_h_;
  glViewport(0, 0, fw, fh);
  const double* bg = pair && clip_background_[0] >= 0 ? clip_background_ : config_.background;
  glClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2]), 1);
  if (clear || !pair) glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(program_);
  glBindVertexArray(vao_);
  if (pair) {
    if (clear && trial_.reference.w > 0) {  // the reference's frame: a white line, 3 px
      const Rect& r = trial_.reference;
      glEnable(GL_SCISSOR_TEST);
      glScissor(r.x - 3, fh - r.y - r.h - 3, r.w + 6, r.h + 6);
      glClearColor(1, 1, 1, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glDisable(GL_SCISSOR_TEST);
    }
    glUniform4f(rect_, -1, -1, 2, 2);
    glUniform1f(flip_, 0);
    DrawRect(trial_.left, tex_[ClipTexture(set, 0)]);
    if (trial_.right.w > 0) DrawRect(trial_.right, tex_[ClipTexture(set, 1)]);
    if (trial_.reference.w > 0) DrawRect(trial_.reference, tex_[ClipTexture(set, kReferenceSide)]);
    if (clear && (question_ || label_)) {  // premultiplied white-on-shadow letters
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glUniform1f(flip_, 1);
      if (question_) DrawRect(trial_.question, tex_[kQuestionTexture]);
      if (label_) DrawRect(trial_.label, tex_[kLabelTexture]);
      glDisable(GL_BLEND);
    }
    return;
  }
  const double s = TextScale(fw, fh);
  const float w = static_cast<float>(2 * kTextWidth * s / fw),
              h = static_cast<float>(2 * kTextHeight * s / fh);
  glBindTexture(GL_TEXTURE_2D, tex_[kTextTexture]);
  glUniform4f(rect_, -w / 2, -h / 2, w, h);
  glUniform1f(flip_, 1);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
}

// Whole-pixel viewports: texel centres fall on pixel centres. `r` from the top-left.
void GlfwDisplay::DrawBlank() {
  glViewport(0, 0, fb_w_, fb_h_);
  const double* bg = clip_background_[0] >= 0 ? clip_background_ : config_.background;
  glClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2]), 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

void GlfwDisplay::DrawRect(const Rect& r, unsigned texture) {
  glViewport(r.x, fb_h_ - r.y - r.h, r.w, r.h);
  glBindTexture(GL_TEXTURE_2D, texture);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
}

void GlfwDisplay::SetTrialText(const TextRenderer& text, const std::string& question,
                               const std::string& label) {
  const auto upload = [&](int texture, const Rect& r, const std::string& s) {
    if (r.w <= 0 || s.empty()) return false;
    glBindTexture(GL_TEXTURE_2D, tex_[texture]);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, r.w, r.h, GL_BGRA, GL_UNSIGNED_BYTE,
                    text.RenderLabel(s, r.w, r.h).data());
    return true;
  };
  question_ = upload(kQuestionTexture, trial_.question, question);
  label_ = upload(kLabelTexture, trial_.label, label);
}

void GlfwDisplay::DrawPhotodiode(bool white) {
  const int side = std::min({kPhotodiodePx, fb_w_, fb_h_});
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, fb_h_ - side, side, side);  // framebuffer rows run bottom-up
  const float v = white ? 1.0f : 0.0f;
  glClearColor(v, v, v, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void GlfwDisplay::Finish() {
  glFinish();
}

SwapTime GlfwDisplay::Swap() {
  glfwSwapBuffers(window_);
  SwapTime t;
  if (swap_clock_ && swap_clock_->WaitForSwaps(&t.time, &t.msc)) return t;
  glFinish();
  t.time = Clock::now();
  t.msc = -1;
  return t;
}

void GlfwDisplay::Poll() {
  glfwPollEvents();
}

void GlfwDisplay::WaitEventsUntil(Clock::time_point deadline) {
  // glfwWaitEventsTimeout may wake a little late; the last 1.5 ms is slept precisely.
  while (true) {
    const double left = Seconds(deadline - Clock::now());
    if (left <= 1.5e-3) break;
    glfwWaitEventsTimeout(left - 1.5e-3);
  }
  glfwPollEvents();
  std::this_thread::sleep_until(deadline);
}

bool GlfwDisplay::Closed() const {
  return glfwWindowShouldClose(window_);
}

std::string GlfwDisplay::timestamp_source() const {
  return swap_clock_ ? "GLX_OML_sync_control" : "glFinish + steady clock";
}

void GlfwDisplay::SetClipBackground(const std::vector<uint8_t>& bgra) {
  const int y = layout_.shown_h - 1 - std::min(8, layout_.shown_h / 2);
  for (int c = 0; c < 3; ++c) {
    std::vector<uint8_t> row(static_cast<size_t>(layout_.shown_w));
    for (int x = 0; x < layout_.shown_w; ++x)
      row[static_cast<size_t>(x)] =
          bgra[(static_cast<size_t>(y) * layout_.shown_w + x) * 4 + static_cast<size_t>(2 - c)];
    std::nth_element(row.begin(), row.begin() + row.size() / 2, row.end());
    clip_background_[c] = row[row.size() / 2] / 255.0;
  }
}

}  // namespace facestudy::present
