#include "runner/present/presenter.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <stb_truetype.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <map>
#include <thread>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/common/version.h"
#include "runner/schedule/schedule.h"
#include "stimuli/video/h264_writer.h"

namespace facestudy::present {

namespace {
using Clock = std::chrono::steady_clock;
constexpr int kW = 960, kH = 640;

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

// Text in DejaVu Sans, word-wrapped, white on the background, as a kW x kH RGB image.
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
  std::vector<uint8_t> Render(const std::string& text, const double bg[3]) const {
    std::vector<uint8_t> rgb(static_cast<size_t>(kW) * kH * 3);
    for (size_t i = 0; i < rgb.size(); i += 3)
      for (int c = 0; c < 3; ++c) rgb[i + c] = static_cast<uint8_t>(bg[c] * 255);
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
            uint8_t* d = &rgb[(static_cast<size_t>(py) * kW + px) * 3];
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
    "void main(){ uv = vec2(p.x, 1.0 - p.y); gl_Position = vec4(rect.xy + p * rect.zw, 0, 1); }\n";
const char* kFs =
    "#version 330 core\nin vec2 uv; out vec4 c; uniform sampler2D t; void main(){ c = texture(t, "
    "uv); }\n";

class Screen {
 public:
  Screen(const protocol::Protocol& p, Events* events) : p_(p) {
    if (!glfwInit())
      throw InputError(
          "display", 0,
          "no display for the presenter: run on X11/Wayland, or under Xvfb (xvfb-run)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    GLFWmonitor* monitor = p.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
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
    const GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(vs, 1, &kVs, nullptr), glCompileShader(vs);
    glShaderSource(fs, 1, &kFs, nullptr), glCompileShader(fs);
    program_ = glCreateProgram();
    glAttachShader(program_, vs), glAttachShader(program_, fs), glLinkProgram(program_);
    const float quad[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    GLuint vbo;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glGenTextures(3, tex_);
    for (int i = 0; i < 3; ++i) {
      glBindTexture(GL_TEXTURE_2D, tex_[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, i == 2 ? kW : 480, kH, 0, GL_RGB, GL_UNSIGNED_BYTE,
                   nullptr);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~Screen() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  // Measures >= 50 refresh intervals with swap interval 1.
  void SyncTest(int intervals, double* mean_s, double* sd_s) {
    std::vector<double> dt;
    auto last = Clock::now();
    for (int i = 0; i <= intervals; ++i) {
      glClearColor(p_.background[0], p_.background[1], p_.background[2], 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glfwSwapBuffers(window_);
      glFinish();
      const auto now = Clock::now();
      if (i > 0) dt.push_back(std::chrono::duration<double>(now - last).count());
      last = now;
    }
    double m = 0, v = 0;
    for (double x : dt) m += x / dt.size();
    for (double x : dt) v += (x - m) * (x - m) / (dt.size() - 1);
    *mean_s = m, *sd_s = std::sqrt(v);
  }
  void Upload(int which, const std::vector<uint8_t>& rgb) {
    glBindTexture(GL_TEXTURE_2D, tex_[which]);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, which == 2 ? kW : 480, kH, GL_RGB, GL_UNSIGNED_BYTE,
                    rgb.data());
  }
  // Draws the pair (0, 1) or the text (2), fitted into the window keeping the aspect.
  void Draw(bool pair) {
    int fw, fh;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(p_.background[0], p_.background[1], p_.background[2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program_);
    glBindVertexArray(vao_);
    const double s = std::min(fw / double(kW), fh / double(kH));
    const float w = static_cast<float>(2 * kW * s / fw), h = static_cast<float>(2 * kH * s / fh);
    const GLint rect = glGetUniformLocation(program_, "rect");
    if (pair) {
      for (int i = 0; i < 2; ++i) {
        glBindTexture(GL_TEXTURE_2D, tex_[i]);
        glUniform4f(rect, -w / 2 + i * w / 2, -h / 2, w / 2, h);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
      }
    } else {
      glBindTexture(GL_TEXTURE_2D, tex_[2]);
      glUniform4f(rect, -w / 2, -h / 2, w, h);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
  }
  Clock::time_point Swap() {
    glfwSwapBuffers(window_);
    glFinish();
    return Clock::now();
  }
  void Poll() { glfwPollEvents(); }
  bool Closed() const { return glfwWindowShouldClose(window_); }
  const std::string& driver() const { return driver_; }

 private:
  const protocol::Protocol& p_;
  GLFWwindow* window_ = nullptr;
  GLuint program_ = 0, vao_ = 0, tex_[3] = {0, 0, 0};
  std::string driver_;
};

}  // namespace

SessionSummary RunSession(const protocol::Protocol& p, store::StudyStore& store,
                          const SessionOptions& o) {
  if (store.IsFinished(o.participant) && !o.allow_finished)
    throw InputError(o.participant, 0,
                     "has already finished this study (pass --again to run more)");
  // Every stimulus is opened and checked before anything is shown.
  for (const auto& pair : p.pairs)
    for (const auto& m : {pair.movie_a, pair.movie_b}) {
      const video::MovieInfo info = video::ProbeMovie(p.stimuli / m);
      if (info.frames < 1) throw InputError((p.stimuli / m).string(), 0, "has no decodable frames");
    }
  const auto plan = schedule::MakeSchedule(p, o.participant);
  store.SavePlan(o.participant, plan);
  Events events;
  Screen screen(p, &events);
  TextRenderer text;
  SessionSummary sum;
  sum.driver = screen.driver();
  const double period = 1.0 / p.refresh_hz;
  double mean = 0, sd = 0;
  screen.SyncTest(60, &mean, &sd);
  const bool vsync = std::abs(mean - period) < 0.1 * period && sd < 0.2e-3;
  sum.timing_mode = vsync ? "vsync" : "paced";
  sum.measured_refresh_hz = mean > 0 ? 1.0 / mean : 0;
  if (!vsync && o.strict)
    throw InputError("display", 0,
                     "no real vsync (measured interval " + std::to_string(mean * 1e3) +
                         " ms) and --strict: refusing to run the study");
  if (!vsync) {
    std::fprintf(stderr,
                 "facestudy: warning: no real vsync (measured interval %.3f ms, sd %.3f ms, "
                 "nominal %.3f ms): pacing swaps by the clock; timing = paced\n",
                 mean * 1e3, sd * 1e3, period * 1e3);
  }
  const long long session = store.StartSession(
      o.participant, {"", sum.driver, sum.timing_mode, kVersion, sum.measured_refresh_hz});

  auto next_time = Clock::now();
  auto swap_paced = [&]() {
    if (!vsync) {
      next_time +=
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
      std::this_thread::sleep_until(next_time);
    }
    return screen.Swap();
  };
  // One poll for a key (any key when `accepted` is empty); a pending autopilot key is
  // pressed once its delay after `shown` has passed. Returns GLFW_KEY_UNKNOWN for none yet.
  auto poll_key = [&](const std::vector<int>& accepted, std::string& auto_key, double delay,
                      Clock::time_point shown) -> KeyEvent {
    screen.Poll();
    if (screen.Closed()) return {GLFW_KEY_ESCAPE, Clock::now()};
    if (!auto_key.empty() && Clock::now() >= shown + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(delay))) {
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
    screen.Upload(2, text.Render(t, p.background));
    screen.Draw(false);
    return swap_paced();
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

  const int left_key = KeyCode(p.key_left), right_key = KeyCode(p.key_right);
  const int fpm = p.frames_per_movie_frame();
  const int first = store.FirstUnanswered(o.participant);
  if (first <= static_cast<int>(plan.size()) &&
      text_screen(first == 1 ? p.instructions_start : "Welcome back. Press any key to continue.",
                  {}, "") == GLFW_KEY_ESCAPE) {
    sum.quit_early = true;
    return sum;
  }
  for (int t = first; t <= static_cast<int>(plan.size()); ++t) {
    const auto& tr = plan[t - 1];
    if (t > first && tr.block != plan[t - 2].block &&
        text_screen(p.instructions_block_break, {}, "") == GLFW_KEY_ESCAPE) {
      sum.quit_early = true;
      return sum;
    }
    const protocol::Pair* pair = nullptr;
    for (const auto& q : p.pairs)
      if (q.expression == tr.expression) pair = &q;
    std::vector<std::vector<uint8_t>> fa, fb;
    video::ProbeMovie(p.stimuli / pair->movie_a, &fa);
    video::ProbeMovie(p.stimuli / pair->movie_b, &fb);
    const auto& left = tr.a_left ? fa : fb;
    const auto& right = tr.a_left ? fb : fa;
    const int n = static_cast<int>(std::min(left.size(), right.size()));
    Clock::time_point onset{}, last{};
    int dropped = 0, refreshes = 0;
    KeyEvent key{GLFW_KEY_UNKNOWN, {}};
    double delay = 0;
    std::string auto_key =
        o.autopilot ? o.autopilot("trial", tr.a_left, tr.expression, &delay) : "";
    next_time = Clock::now();
    while (true) {
      if (refreshes % fpm == 0) {
        const int k = (refreshes / fpm) % n;  // exact wrap: frame n-1 is followed by frame 0
        screen.Upload(0, left[k]);
        screen.Upload(1, right[k]);
      }
      screen.Draw(true);
      const auto when = swap_paced();
      if (refreshes == 0)
        onset = when;
      else if (std::chrono::duration<double>(when - last).count() > 1.5 * period)
        dropped += static_cast<int>(
                       std::lround(std::chrono::duration<double>(when - last).count() / period)) -
                   1;
      last = when;
      ++refreshes;
      screen.Poll();
      if (!auto_key.empty() && when >= onset + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(delay))) {
        events.keys.push_back({KeyCode(auto_key), Clock::now()});
        auto_key.clear();
      }
      while (!events.keys.empty() && key.key == GLFW_KEY_UNKNOWN) {
        const KeyEvent k = events.keys.front();
        events.keys.pop_front();
        if (k.key == left_key || k.key == right_key || k.key == GLFW_KEY_ESCAPE) key = k;
      }
      if (screen.Closed()) key = {GLFW_KEY_ESCAPE, Clock::now()};
      if (key.key != GLFW_KEY_UNKNOWN) break;
    }
    if (key.key == GLFW_KEY_ESCAPE) {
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
    const double rt = std::chrono::duration<double>(key.time - onset).count();
    store.RecordTrial(session,
                      {o.participant, tr.expression, tr.block, tr.index, tr.a_left, response_left,
                       response_left == tr.a_left ? 1 : 0, rt, refreshes, dropped});
    sum.dropped_frames += dropped;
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
