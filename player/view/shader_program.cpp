#include "player/view/shader_program.hpp"

#include <epoxy/gl.h>

#include <stdexcept>
#include <vector>

namespace np::view {
namespace {

GLuint compile(GLenum type, const char* src, const char* name) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len) + 1, '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw std::runtime_error(std::string("shader '") + name + "' does not compile: " + log.data());
  }
  return s;
}

}  // namespace

ShaderProgram::ShaderProgram(const char* vertex_src, const char* fragment_src, const char* name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src, name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src, name);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {0};
    glGetProgramInfoLog(program_, sizeof log - 1, nullptr, log);
    glDeleteProgram(program_);
    throw std::runtime_error(std::string("shader '") + name + "' does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

void ShaderProgram::use() const { glUseProgram(program_); }

int ShaderProgram::location(const char* name) {
  const auto it = locations_.find(std::string_view(name));
  if (it != locations_.end()) return it->second;
  const int loc = glGetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, float v) { glUniform1f(location(name), v); }
void ShaderProgram::set(const char* name, int v) { glUniform1i(location(name), v); }
void ShaderProgram::set(const char* name, const Eigen::Vector2f& v) { glUniform2fv(location(name), 1, v.data()); }
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) { glUniform3fv(location(name), 1, v.data()); }
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) { glUniform4fv(location(name), 1, v.data()); }
// Eigen is column-major like GL, so no transpose.
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) { glUniformMatrix4fv(location(name), 1, GL_FALSE, m.data()); }
void ShaderProgram::set(const char* name, const Eigen::Matrix3f& m) { glUniformMatrix3fv(location(name), 1, GL_FALSE, m.data()); }

}  // namespace np::view
