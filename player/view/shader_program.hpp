#pragma once
/// \file shader_program.hpp
/// A linked GLSL 3.30 core program with cached uniform locations.

#include <Eigen/Core>

#include <string>
#include <map>
#include <string_view>

namespace np::view {

class ShaderProgram {
 public:
  /// Compiles and links; throws std::runtime_error with the GL info log on failure.
  ShaderProgram(const char* vertex_src, const char* fragment_src, const char* name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  unsigned id() const { return program_; }
  /// Location of `name` (-1 if the compiler removed it), looked up once.
  int location(const char* name);

  void set(const char* name, float v);
  void set(const char* name, int v);
  void set(const char* name, const Eigen::Vector2f& v);
  void set(const char* name, const Eigen::Vector3f& v);
  void set(const char* name, const Eigen::Vector4f& v);
  void set(const char* name, const Eigen::Matrix4f& m);
  void set(const char* name, const Eigen::Matrix3f& m);

 private:
  unsigned program_ = 0;
  std::map<std::string, int, std::less<>> locations_;  ///< transparent: lookups never allocate
};

}  // namespace np::view
