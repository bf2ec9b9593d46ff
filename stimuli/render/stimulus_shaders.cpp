#include "stimuli/render/stimulus_shaders.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <stdexcept>

#include "facestudy/common/input_error.h"

namespace facestudy::render {

namespace {

GLuint Compile(GLenum type, const std::string& source) {
  const GLuint s = glCreateShader(type);
  const char* src = source.c_str();
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compile failed: ") + log);
  }
  return s;
}

// Blinn shading: a directional light from above (and slightly in front), a weak fill
// from below for soft shadow sides, an ambient term from the angle between the normal
// and the view direction. Returns the factor on the texture colour and sets the
// specular term; n and v are unit vectors in the view frame. Shared by both shaders.
const char* kLighting = R"(
float Shade(vec3 n, vec3 v, vec3 light_view, out float specular) {
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, light_view), 0.0);
  float fill = 0.15 * max(dot(n, normalize(vec3(0.0, -0.3, 1.0))), 0.0);
  float facing = max(dot(n, v), 0.0);
  vec3 h = normalize(light_view + v);
  specular = 0.12 * pow(max(dot(n, h), 0.0), 24.0);
  return 0.18 + 0.62 * diffuse + fill + 0.22 * facing;
}
)";

// What both vertex shaders take: the mesh's attributes and the camera.
const char* kVertexInputs = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
uniform mat4 view_projection;
uniform mat4 view;
)";

// Per pixel: the vertex shader passes the view-frame normal and position on.
const char* kVertexShader = R"(
out vec3 v_normal_view;
out vec3 v_position_view;
out vec2 v_uv;
void main() {
  v_normal_view = mat3(view) * normal;
  v_position_view = (view * vec4(position, 1.0)).xyz;
  v_uv = uv;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

// The texture's alpha blends the border into the background; where it is 0 the fragment
// is dropped, so a faded neck does not hide the head's far side behind it.
const char* kFragmentShader = R"(
in vec3 v_normal_view;
in vec3 v_position_view;
in vec2 v_uv;
uniform sampler2D skin;
uniform vec3 light_view;
uniform vec3 background;
out vec4 color;
void main() {
  vec4 tex = texture(skin, v_uv);
  if (tex.a < 0.01) discard;  // fully transparent: what lies behind shows
  float specular;
  float shade = Shade(normalize(v_normal_view), normalize(-v_position_view), light_view, specular);
  vec3 lit = tex.rgb * shade + vec3(specular);
  color = vec4(mix(background, lit, tex.a), 1.0);
}
)";

// The same lighting evaluated per vertex and interpolated (Gouraud): on the subdivided
// face a triangle covers about 2 pixels at 480 x 640, so the images barely differ.
const char* kVertexShaderPerVertex = R"(
uniform vec3 light_view;
out vec2 v_uv;
out float v_shade;
out float v_specular;
void main() {
  v_shade = Shade(normalize(mat3(view) * normal), normalize(-(view * vec4(position, 1.0)).xyz),
                  light_view, v_specular);
  v_uv = uv;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

const char* kFragmentShaderPerVertex = R"(
in vec2 v_uv;
in float v_shade;
in float v_specular;
uniform sampler2D skin;
uniform vec3 background;
out vec4 color;
void main() {
  vec4 tex = texture(skin, v_uv);
  if (tex.a < 0.01) discard;
  color = vec4(mix(background, tex.rgb * v_shade + vec3(v_specular), tex.a), 1.0);
}
)";

// A shader's source: the version line, the lighting function, the vertex inputs (for a
// vertex shader), the body.
std::string ShaderSource(const char* body, bool vertex) {
  return std::string("#version 330 core\n") + kLighting + (vertex ? kVertexInputs : "") + body;
}

}  // namespace

std::string StimulusShaderSource(ShaderStage stage, bool per_vertex) {
  const bool vertex = stage == ShaderStage::kVertex;
  const char* body = vertex ? (per_vertex ? kVertexShaderPerVertex : kVertexShader)
                            : (per_vertex ? kFragmentShaderPerVertex : kFragmentShader);
  return ShaderSource(body, vertex);
}

unsigned LinkStimulusProgram(bool per_vertex_lighting) {
  const GLuint vs = Compile(GL_VERTEX_SHADER,
                            StimulusShaderSource(ShaderStage::kVertex, per_vertex_lighting)),
               fs = Compile(GL_FRAGMENT_SHADER,
                            StimulusShaderSource(ShaderStage::kFragment, per_vertex_lighting));
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) throw InputError("EGL", 0, "the driver does not link the stimulus shaders");
  return program;
}

}  // namespace facestudy::render
