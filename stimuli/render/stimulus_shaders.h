#pragma once
// The GLSL 3.30 core sources of the stimulus renderer: Blinn shading under a directional
// light from above with a weak fill from below, an ambient term from the angle between
// normal and view direction, the texture's alpha blending the border into the
// background; evaluated per pixel, or per vertex (Gouraud) as OpenGL's fixed pipeline did.

#include <string>

namespace facestudy::render {

enum class ShaderStage { kVertex, kFragment };

// The full source of one stage: the version line, the lighting function, the vertex
// inputs (vertex stage), the body.
std::string StimulusShaderSource(ShaderStage stage, bool per_vertex_lighting);

// Both stages compiled and linked in the current OpenGL context: the program's name
// (a GLuint). Throws std::runtime_error with the compiler's log for a shader that does
// not compile, InputError("EGL") when the driver does not link them.
unsigned LinkStimulusProgram(bool per_vertex_lighting);

}  // namespace facestudy::render
