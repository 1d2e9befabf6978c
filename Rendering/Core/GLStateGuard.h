/**
 * Saves the OpenGL state that the pass graph changes and restores it on destruction, so that a
 * host renderer with its own state cache (VTK's vtkOpenGLState) finds the context as it left it:
 * program, vertex array, buffers, framebuffer bindings, viewport, scissor, blending, depth,
 * colour mask, face culling, clear values, pixel alignment, the active texture unit and the
 * 2D/3D textures of the units the passes use.
 */
#ifndef ProxyImages_GLStateGuard_h
#define ProxyImages_GLStateGuard_h

#include <epoxy/gl.h>

namespace proxyimages
{
namespace gl
{
class StateGuard
{
public:
  /// Texture units 0 .. Units-1 are saved.
  static constexpr int Units = 12;
  StateGuard();
  ~StateGuard();
  StateGuard(const StateGuard&) = delete;
  StateGuard& operator=(const StateGuard&) = delete;

private:
  GLint Program = 0, VertexArray = 0, ArrayBuffer = 0, DrawFramebuffer = 0, ReadFramebuffer = 0;
  GLint Renderbuffer = 0;
  GLint Viewport[4] = {}, ScissorBox[4] = {};
  GLboolean Scissor = GL_FALSE, Blend = GL_FALSE, Depth = GL_FALSE, Cull = GL_FALSE;
  GLboolean DepthMask = GL_TRUE, ColorMask[4] = { GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE };
  GLint BlendSrcRGB = 0, BlendDstRGB = 0, BlendSrcA = 0, BlendDstA = 0;
  GLint BlendEqRGB = 0, BlendEqA = 0, DepthFunc = 0;
  GLfloat ClearColor[4] = {};
  GLfloat ClearDepth = 1.0f;
  GLint PackAlignment = 4, UnpackAlignment = 4;
  GLint ActiveTexture = 0;
  GLint Textures2D[Units] = {}, Textures3D[Units] = {};
};
} // namespace gl
} // namespace proxyimages

#endif
