/**
 * The GLSL of the pass library: the `.glsl` files beside it (Rendering/Core/Shaders, embedded
 * at build time) and the library's own replacement of its few template tags:
 * - `//PROXY::System::Dec`: `#version 330 core`, the camera-model constants, and for a
 *   specialised variant `#define PROXY_SPECIALISED 1` and its constants (which turn the
 *   matching `uniform int` switches into constants: llvmpipe runs both sides of a branch on a
 *   uniform, so a variant without the paths that are off is faster);
 * - `//PROXY::Common::Dec`: ProxyCommon.glsl (the camera maths, shared helpers);
 * - `//PROXY::Output::Dec`: `layout(location = k) out vec4 fragOutputk;` for every
 *   `gl_FragData[k]` the shader writes (replaced by that name).
 * Programs are cached per vertex shader, fragment shader and constants.
 */
#ifndef ProxyImages_ShaderLibrary_h
#define ProxyImages_ShaderLibrary_h

#include "GLObjects.h"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace proxyimages
{
namespace render
{
using ShaderConstants = std::vector<std::pair<std::string, int>>;

/// The text of an embedded shader file (e.g. "ProxyComposite_fs.glsl"); empty when unknown.
const std::string& ShaderText(const std::string& file);

/// A shader with its template tags replaced. `specialised`: the constants are defined and
/// PROXY_SPECIALISED is set.
std::string ExpandShader(const std::string& text, const ShaderConstants& constants, bool specialised);

class ShaderLibrary
{
public:
  /// The program of `vertexFile` + `fragmentFile` with `constants` (specialised when not
  /// empty), built on first use; null with Error() when it does not compile or link.
  gl::Program* Get(
    const std::string& vertexFile, const std::string& fragmentFile, const ShaderConstants& constants);
  const std::string& Error() const { return this->LastError; }
  void ClearError() { this->LastError.clear(); }
  /// Programs built since the last ResetCounters().
  int Compiled() const { return this->CompiledCount; }
  void ResetCounters() { this->CompiledCount = 0; }
  void Release()
  {
    this->Programs.clear();
    this->Failures.clear();
  }
  /// Tests: use `text` instead of the embedded file `file` (empty text: the embedded one
  /// again); the programs built so far are dropped.
  void OverrideText(const std::string& file, const std::string& text);

private:
  const std::string& Text(const std::string& file) const;
  std::map<std::string, std::unique_ptr<gl::Program>> Programs;
  std::map<std::string, std::string> Overrides;
  std::map<std::string, std::string> Failures; ///< programs that did not build, and why
  std::string LastError;
  int CompiledCount = 0;
};
} // namespace render
} // namespace proxyimages

#endif
