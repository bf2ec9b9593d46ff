#include "stimuli/render/offscreen_renderer.h"

#define EGL_EGLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

#include "facestudy/common/input_error.h"
#include "stimuli/render/camera_matrices.h"
#include "stimuli/render/stimulus_shaders.h"

namespace facestudy::render {

namespace {

// EGL displays are per process: eglTerminate would pull the display from under the
// renderers of other threads, so only the last renderer alive terminates it.
std::mutex g_display_mu;
int g_renderers = 0;
std::atomic<bool> g_egl_used{false};  // any renderer was ever made in this process
void ReleaseDisplay(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(g_display_mu);
  if (--g_renderers == 0) eglTerminate(d);
}

const char* kInstallHint =
    "install Mesa's EGL (apt-get install libegl-mesa0 libgl1-mesa-dri libgbm1) or a GPU driver "
    "with EGL";

}  // namespace

// Two slots, so one frame can be drawn while the other is still being rasterized: each
// has its vertex buffers (the driver may still read the other's), its framebuffer and,
// with multisampling, its multisample framebuffer.
struct Slot {
  GLuint vao = 0, vbo_pos = 0, vbo_nrm = 0;
  GLuint fbo_ms = 0, color_ms = 0, depth_ms = 0, fbo = 0, color = 0, depth = 0;
};

struct OffscreenRenderer::Impl {
  RendererOptions options;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint program = 0, vbo_uv = 0, ebo = 0, texture = 0;
  GLint u_view_projection = -1, u_view = -1, u_light = -1, u_background = -1, u_skin = -1;
  Slot slots[2];
  int next_slot = 0;        // where the next Submit draws
  int pending[2] = {0, 0};  // slots submitted and not yet collected, oldest first
  int pending_count = 0;
  GLsizei index_count = 0;
  std::string driver;
  std::vector<uint8_t> readback;
  void OpenDisplay();
  void CreateContext();
  void CreateProgram();
  void CreateSlots();
  void Release();
  // Several renderers may share a thread: each call makes its own context current.
  void MakeCurrent() const {
    if (eglGetCurrentContext() != context)
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
  }
};

// An EGL display for offscreen rendering, counted in g_renderers: surfaceless Mesa first,
// then the first EGL device (NVIDIA), then the default display.
void OffscreenRenderer::Impl::OpenDisplay() {
  Impl& m = *this;
  g_egl_used = true;
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  EGLint major = 0, minor = 0;
  std::unique_lock<std::mutex> display_lock(g_display_mu);
  auto try_display = [&](EGLDisplay d) {
    if (d == EGL_NO_DISPLAY) return false;
    if (!eglInitialize(d, &major, &minor)) return false;
    m.display = d;
    ++g_renderers;
    return true;
  };
  // FACESTUDY_EGL_PLATFORM: "device" tries only the EGL devices (a GPU's driver),
  // "surfaceless" only Mesa's surfaceless platform; unset or "auto": Mesa's first, then
  // the devices, then the default display (scripts/gpu_check.sh picks each in turn).
  const char* forced = std::getenv("FACESTUDY_EGL_PLATFORM");
  const std::string platform = forced && *forced ? forced : "auto";
  if (platform != "auto" && platform != "device" && platform != "surfaceless")
    throw InputError("FACESTUDY_EGL_PLATFORM", 0,
                     "is '" + platform + "': use auto, device or surfaceless");
  bool ok = false;
  if (get_platform_display && platform != "device")
    ok = try_display(
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
  if (!ok && get_platform_display && query_devices && platform != "surfaceless") {
    EGLDeviceEXT devices[8];
    EGLint n = 0;
    if (query_devices(8, devices, &n))
      for (EGLint i = 0; i < n && !ok; ++i)
        ok = try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
  }
  if (!ok && platform == "auto") ok = try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY));
  display_lock.unlock();
  if (!ok)
    throw InputError("EGL", 0,
                     std::string("no EGL display for offscreen rendering: ") + kInstallHint);
}

// An OpenGL 3.3 core context without a surface, made current.
void OffscreenRenderer::Impl::CreateContext() {
  Impl& m = *this;
  if (!eglBindAPI(EGL_OPENGL_API))
    throw InputError("EGL", 0, std::string("EGL has no desktop OpenGL: ") + kInstallHint);
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  eglChooseConfig(m.display, config_attribs, &config, 1, &configs);
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                3,
                                EGL_CONTEXT_MINOR_VERSION,
                                3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                EGL_NONE};
  m.context = eglCreateContext(m.display, configs > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                               ctx_attribs);
  if (m.context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, m.context))
    throw InputError("EGL", 0,
                     std::string("no OpenGL 3.3 core context without a surface: ") + kInstallHint);
  m.driver = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + "; " +
             reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

// The shader program (per-vertex or per-pixel Blinn) and its uniforms.
void OffscreenRenderer::Impl::CreateProgram() {
  Impl& m = *this;
  m.program = LinkStimulusProgram(m.options.per_vertex_lighting);
  m.u_view_projection = glGetUniformLocation(m.program, "view_projection");
  m.u_view = glGetUniformLocation(m.program, "view");
  m.u_light = glGetUniformLocation(m.program, "light_view");
  m.u_background = glGetUniformLocation(m.program, "background");
  m.u_skin = glGetUniformLocation(m.program, "skin");
}

// The two slots' framebuffers (and multisample ones) and vertex arrays.
void OffscreenRenderer::Impl::CreateSlots() {
  Impl& m = *this;
  const int w = m.options.width, h = m.options.height;
  const int samples = std::max(0, m.options.msaa_samples);
  for (Slot& slot : m.slots) {
    // The single-sample framebuffer that is read back; drawn into directly without
    // multisampling, else the resolve target of the multisample one.
    glGenFramebuffers(1, &slot.fbo);
    glGenRenderbuffers(1, &slot.color);
    glBindRenderbuffer(GL_RENDERBUFFER, slot.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, slot.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, slot.color);
    if (samples == 0) {
      glGenRenderbuffers(1, &slot.depth);
      glBindRenderbuffer(GL_RENDERBUFFER, slot.depth);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, slot.depth);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("framebuffer incomplete");
    if (samples > 0) {
      glGenFramebuffers(1, &slot.fbo_ms);
      glGenRenderbuffers(1, &slot.color_ms);
      glGenRenderbuffers(1, &slot.depth_ms);
      glBindRenderbuffer(GL_RENDERBUFFER, slot.color_ms);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
      glBindRenderbuffer(GL_RENDERBUFFER, slot.depth_ms);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
      glBindFramebuffer(GL_FRAMEBUFFER, slot.fbo_ms);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                slot.color_ms);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                slot.depth_ms);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("multisample framebuffer incomplete");
    }
    glGenVertexArrays(1, &slot.vao);
  }
  m.readback.resize(static_cast<size_t>(w) * h * 4);
}

// Everything created so far deleted, and the display released once counted.
void OffscreenRenderer::Impl::Release() {
  Impl& m = *this;
  if (m.display == EGL_NO_DISPLAY) return;
  if (m.context != EGL_NO_CONTEXT) {
    m.MakeCurrent();
    GLuint buffers[] = {m.vbo_uv, m.ebo};
    glDeleteBuffers(2, buffers);
    glDeleteTextures(1, &m.texture);
    for (Slot& slot : m.slots) {
      GLuint vbos[] = {slot.vbo_pos, slot.vbo_nrm};
      glDeleteBuffers(2, vbos);
      glDeleteVertexArrays(1, &slot.vao);
      GLuint rbs[] = {slot.color_ms, slot.depth_ms, slot.color, slot.depth};
      glDeleteRenderbuffers(4, rbs);
      GLuint fbos[] = {slot.fbo_ms, slot.fbo};
      glDeleteFramebuffers(2, fbos);
    }
    glDeleteProgram(m.program);
    eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m.display, m.context);
  }
  ReleaseDisplay(m.display);
  m.display = EGL_NO_DISPLAY;
}

bool OffscreenRenderer::UsedInThisProcess() {
  return g_egl_used;
}

OffscreenRenderer::OffscreenRenderer(const RendererOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->OpenDisplay();
  try {
    impl_->CreateContext();
    impl_->CreateProgram();
    impl_->CreateSlots();
  } catch (...) {
    impl_->Release();  // a constructor that throws runs no destructor
    throw;
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  impl_->Release();
}

int OffscreenRenderer::width() const {
  return impl_->options.width;
}
int OffscreenRenderer::height() const {
  return impl_->options.height;
}
const std::string& OffscreenRenderer::driver() const {
  return impl_->driver;
}

void OffscreenRenderer::SetMesh(const Eigen::Matrix3Xi& faces, const Eigen::Matrix2Xf& uvs,
                                const std::vector<uint8_t>& rgba, int tw, int th) {
  Impl& m = *impl_;
  m.MakeCurrent();
  if (!m.vbo_uv) glGenBuffers(1, &m.vbo_uv), glGenBuffers(1, &m.ebo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo_uv);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(uvs.cols()) * 2 * sizeof(float), uvs.data(),
               GL_STATIC_DRAW);
  const Eigen::Matrix<unsigned, 3, Eigen::Dynamic> idx = faces.cast<unsigned>();
  const GLsizeiptr vbytes = static_cast<GLsizeiptr>(uvs.cols()) * 3 * sizeof(float);
  for (Slot& slot : m.slots) {
    glBindVertexArray(slot.vao);
    if (!slot.vbo_pos) glGenBuffers(1, &slot.vbo_pos), glGenBuffers(1, &slot.vbo_nrm);
    glBindBuffer(GL_ARRAY_BUFFER, slot.vbo_pos);
    glBufferData(GL_ARRAY_BUFFER, vbytes, nullptr, GL_STREAM_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, slot.vbo_nrm);
    glBufferData(GL_ARRAY_BUFFER, vbytes, nullptr, GL_STREAM_DRAW);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo_uv);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(2);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);  // part of the vertex array's state
  }
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)),
               idx.data(), GL_STATIC_DRAW);
  m.index_count = static_cast<GLsizei>(idx.size());
  if (!m.texture) glGenTextures(1, &m.texture);
  glBindTexture(GL_TEXTURE_2D, m.texture);
  // PNG rows run top-down; UV v runs bottom-up: upload flipped.
  std::vector<uint8_t> flipped(rgba.size());
  for (int y = 0; y < th; ++y)
    std::memcpy(&flipped[static_cast<size_t>(y) * tw * 4],
                &rgba[static_cast<size_t>(th - 1 - y) * tw * 4], static_cast<size_t>(tw) * 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void OffscreenRenderer::Render(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xf& normals,
                               const Camera& camera, std::vector<uint8_t>* rgb) {
  while (impl_->pending_count > 0) {
    std::vector<uint8_t> discard;
    Collect(&discard);
  }
  Submit(vertices, normals, camera);
  Collect(rgb);
}

void OffscreenRenderer::Submit(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xf& normals,
                               const Camera& camera) {
  Impl& m = *impl_;
  m.MakeCurrent();
  if (m.pending_count == 2)
    throw std::logic_error("OffscreenRenderer: Collect before a third Submit");
  const int w = m.options.width, h = m.options.height;
  Slot& slot = m.slots[m.next_slot];
  glBindVertexArray(slot.vao);
  glBindBuffer(GL_ARRAY_BUFFER, slot.vbo_pos);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                  vertices.data());
  glBindBuffer(GL_ARRAY_BUFFER, slot.vbo_nrm);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(normals.size() * sizeof(float)),
                  normals.data());
  glBindFramebuffer(GL_FRAMEBUFFER, slot.fbo_ms ? slot.fbo_ms : slot.fbo);
  glViewport(0, 0, w, h);
  const Eigen::Vector3f& bg = m.options.background;
  glClearColor(bg.x(), bg.y(), bg.z(), 1);
  glEnable(GL_DEPTH_TEST);
  // Triangles facing away are dropped before rasterization (13 % of a sub-frame on the
  // ICT head); every mesh drawn is counter-clockwise seen from outside.
  glEnable(GL_CULL_FACE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(m.program);
  const Eigen::Matrix4f view = LookAt(camera.eye, camera.target, Eigen::Vector3f::UnitY());
  const Eigen::Matrix4f vp =
      Perspective(camera.vertical_fov_deg, float(w) / float(h), camera.near_mm, camera.far_mm) *
      view;
  glUniformMatrix4fv(m.u_view_projection, 1, GL_FALSE, vp.data());
  glUniformMatrix4fv(m.u_view, 1, GL_FALSE, view.data());
  const Eigen::Vector3f light =
      (view.topLeftCorner<3, 3>() * Eigen::Vector3f(0.0f, 0.75f, 0.66f)).normalized();
  glUniform3f(m.u_light, light.x(), light.y(), light.z());
  glUniform3f(m.u_background, bg.x(), bg.y(), bg.z());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m.texture);
  glUniform1i(m.u_skin, 0);
  glDrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  if (slot.fbo_ms) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, slot.fbo_ms);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, slot.fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glFlush();  // starts the rasterization; Collect waits for it
  m.pending[m.pending_count++] = m.next_slot;
  m.next_slot ^= 1;
}

void OffscreenRenderer::Collect(std::vector<uint8_t>* rgb) {
  Impl& m = *impl_;
  m.MakeCurrent();
  if (m.pending_count == 0) throw std::logic_error("OffscreenRenderer: Collect without Submit");
  const int w = m.options.width, h = m.options.height;
  const Slot& slot = m.slots[m.pending[0]];
  m.pending[0] = m.pending[1];
  --m.pending_count;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, slot.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, m.readback.data());
  rgb->resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const uint8_t* src = &m.readback[static_cast<size_t>(h - 1 - y) * w * 4];
    uint8_t* dst = &(*rgb)[static_cast<size_t>(y) * w * 3];
    for (int x = 0; x < w; ++x)
      dst[3 * x] = src[4 * x], dst[3 * x + 1] = src[4 * x + 1], dst[3 * x + 2] = src[4 * x + 2];
  }
}

}  // namespace facestudy::render
