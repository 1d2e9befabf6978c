#include "GLStateGuard.h"

namespace proxyimages
{
namespace gl
{
namespace
{
void Toggle(GLenum cap, GLboolean on)
{
  if (on)
  {
    glEnable(cap);
  }
  else
  {
    glDisable(cap);
  }
}
}

StateGuard::StateGuard()
{
  glGetIntegerv(GL_CURRENT_PROGRAM, &this->Program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &this->VertexArray);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &this->ArrayBuffer);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &this->DrawFramebuffer);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &this->ReadFramebuffer);
  glGetIntegerv(GL_RENDERBUFFER_BINDING, &this->Renderbuffer);
  glGetIntegerv(GL_VIEWPORT, this->Viewport);
  glGetIntegerv(GL_SCISSOR_BOX, this->ScissorBox);
  this->Scissor = glIsEnabled(GL_SCISSOR_TEST);
  this->Blend = glIsEnabled(GL_BLEND);
  this->Depth = glIsEnabled(GL_DEPTH_TEST);
  this->Cull = glIsEnabled(GL_CULL_FACE);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &this->DepthMask);
  glGetBooleanv(GL_COLOR_WRITEMASK, this->ColorMask);
  glGetIntegerv(GL_BLEND_SRC_RGB, &this->BlendSrcRGB);
  glGetIntegerv(GL_BLEND_DST_RGB, &this->BlendDstRGB);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &this->BlendSrcA);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &this->BlendDstA);
  glGetIntegerv(GL_BLEND_EQUATION_RGB, &this->BlendEqRGB);
  glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &this->BlendEqA);
  glGetIntegerv(GL_DEPTH_FUNC, &this->DepthFunc);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, this->ClearColor);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &this->ClearDepth);
  glGetIntegerv(GL_PACK_ALIGNMENT, &this->PackAlignment);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &this->UnpackAlignment);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &this->ActiveTexture);
  for (int u = 0; u < Units; ++u)
  {
    glActiveTexture(GL_TEXTURE0 + u);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &this->Textures2D[u]);
    glGetIntegerv(GL_TEXTURE_BINDING_3D, &this->Textures3D[u]);
  }
  glActiveTexture(static_cast<GLenum>(this->ActiveTexture));
}

StateGuard::~StateGuard()
{
  for (int u = 0; u < Units; ++u)
  {
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(this->Textures2D[u]));
    glBindTexture(GL_TEXTURE_3D, static_cast<GLuint>(this->Textures3D[u]));
  }
  glActiveTexture(static_cast<GLenum>(this->ActiveTexture));
  glUseProgram(static_cast<GLuint>(this->Program));
  glBindVertexArray(static_cast<GLuint>(this->VertexArray));
  glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(this->ArrayBuffer));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(this->DrawFramebuffer));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(this->ReadFramebuffer));
  glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(this->Renderbuffer));
  glViewport(this->Viewport[0], this->Viewport[1], this->Viewport[2], this->Viewport[3]);
  glScissor(this->ScissorBox[0], this->ScissorBox[1], this->ScissorBox[2], this->ScissorBox[3]);
  Toggle(GL_SCISSOR_TEST, this->Scissor);
  Toggle(GL_BLEND, this->Blend);
  Toggle(GL_DEPTH_TEST, this->Depth);
  Toggle(GL_CULL_FACE, this->Cull);
  glDepthMask(this->DepthMask);
  glColorMask(this->ColorMask[0], this->ColorMask[1], this->ColorMask[2], this->ColorMask[3]);
  glBlendFuncSeparate(static_cast<GLenum>(this->BlendSrcRGB), static_cast<GLenum>(this->BlendDstRGB),
    static_cast<GLenum>(this->BlendSrcA), static_cast<GLenum>(this->BlendDstA));
  glBlendEquationSeparate(
    static_cast<GLenum>(this->BlendEqRGB), static_cast<GLenum>(this->BlendEqA));
  glDepthFunc(static_cast<GLenum>(this->DepthFunc));
  glClearColor(this->ClearColor[0], this->ClearColor[1], this->ClearColor[2], this->ClearColor[3]);
  glClearDepth(this->ClearDepth);
  glPixelStorei(GL_PACK_ALIGNMENT, this->PackAlignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, this->UnpackAlignment);
}
} // namespace gl
} // namespace proxyimages
