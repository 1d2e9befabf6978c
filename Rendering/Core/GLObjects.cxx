#include "GLObjects.h"

#include <cstring>

namespace proxyimages
{
namespace gl
{
namespace
{
thread_local int AbandonDepth = 0;
}

ScopedAbandon::ScopedAbandon()
{
  ++AbandonDepth;
}
ScopedAbandon::~ScopedAbandon()
{
  --AbandonDepth;
}
bool ScopedAbandon::Active()
{
  return AbandonDepth > 0;
}

void DeleteTexture(GLuint id)
{
  if (!ScopedAbandon::Active())
  {
    glDeleteTextures(1, &id);
  }
}
void DeleteBuffer(GLuint id)
{
  if (!ScopedAbandon::Active())
  {
    glDeleteBuffers(1, &id);
  }
}
void DeleteFramebuffer(GLuint id)
{
  if (!ScopedAbandon::Active())
  {
    glDeleteFramebuffers(1, &id);
  }
}
void DeleteRenderbuffer(GLuint id)
{
  if (!ScopedAbandon::Active())
  {
    glDeleteRenderbuffers(1, &id);
  }
}
void DeleteVertexArray(GLuint id)
{
  if (!ScopedAbandon::Active())
  {
    glDeleteVertexArrays(1, &id);
  }
}
void DeleteProgram(GLuint id)
{
  if (!ScopedAbandon::Active())
  {
    glDeleteProgram(id);
  }
}

namespace
{
GLuint NewTexture(GLenum target)
{
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(target, id);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (target == GL_TEXTURE_3D)
  {
    glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  }
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return id;
}
}

void Texture::Allocate2D(int w, int h, const float* data, bool linear)
{
  this->Target = GL_TEXTURE_2D;
  this->W = w;
  this->H = h;
  this->D = 1;
  this->Name = Handle<DeleteTexture>(NewTexture(GL_TEXTURE_2D));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, data);
  this->SetLinear(linear);
}

void Texture::Allocate3D(int w, int h, int d, const float* data)
{
  this->Target = GL_TEXTURE_3D;
  this->W = w;
  this->H = h;
  this->D = d;
  this->Name = Handle<DeleteTexture>(NewTexture(GL_TEXTURE_3D));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, w, h, d, 0, GL_RGBA, GL_FLOAT, data);
}

void Texture::SetLinear(bool linear)
{
  glBindTexture(this->Target, this->Name.Get());
  const GLint f = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(this->Target, GL_TEXTURE_MIN_FILTER, f);
  glTexParameteri(this->Target, GL_TEXTURE_MAG_FILTER, f);
}

void Texture::Bind(int unit) const
{
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(this->Target, this->Name.Get());
}

std::vector<float> Texture::Read() const
{
  std::vector<float> pixels(4 * static_cast<size_t>(this->W) * this->H * this->D, 0.0f);
  glBindTexture(this->Target, this->Name.Get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(this->Target, 0, GL_RGBA, GL_FLOAT, pixels.data());
  return pixels;
}

void DepthBuffer::Allocate(int w, int h)
{
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  this->Name = Handle<DeleteRenderbuffer>(id);
  glBindRenderbuffer(GL_RENDERBUFFER, id);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
}

void Buffer::Upload(GLenum target, const void* data, size_t bytes)
{
  if (!this->Name)
  {
    GLuint id = 0;
    glGenBuffers(1, &id);
    this->Name = Handle<DeleteBuffer>(id);
  }
  this->Target = target;
  glBindBuffer(target, this->Name.Get());
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
}

void Buffer::Bind() const
{
  glBindBuffer(this->Target, this->Name.Get());
}

void VertexArray::Bind()
{
  if (!this->Name)
  {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    this->Name = Handle<DeleteVertexArray>(id);
  }
  glBindVertexArray(this->Name.Get());
}

void Framebuffer::Attach(std::initializer_list<const Texture*> colors, const DepthBuffer* depth)
{
  if (!this->Name)
  {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    this->Name = Handle<DeleteFramebuffer>(id);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, this->Name.Get());
  GLenum buffers[8];
  int i = 0;
  for (const Texture* t : colors)
  {
    const bool on = t && *t;
    glFramebufferTexture2D(
      GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, on ? t->Id() : 0, 0);
    buffers[i] = on ? GL_COLOR_ATTACHMENT0 + i : GL_NONE;
    ++i;
  }
  for (int k = i; k < this->Attached; ++k)
  {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + k, GL_TEXTURE_2D, 0, 0);
  }
  this->Attached = i;
  glFramebufferRenderbuffer(
    GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth ? depth->Id() : 0);
  glDrawBuffers(i, buffers);
}

void Framebuffer::Detach()
{
  if (!this->Name)
  {
    return;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, this->Name.Get());
  for (int k = 0; k < this->Attached; ++k)
  {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + k, GL_TEXTURE_2D, 0, 0);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
  this->Attached = 0;
}

namespace
{
GLuint Compile(GLenum type, const std::string& source, std::string& log)
{
  GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::string msg(static_cast<size_t>(n > 0 ? n : 1), '\0');
    glGetShaderInfoLog(s, n, nullptr, &msg[0]);
    log += (type == GL_VERTEX_SHADER ? "vertex shader: " : "fragment shader: ") + msg;
    glDeleteShader(s);
    return 0;
  }
  return s;
}
}

bool Program::Build(const std::string& vertex, const std::string& fragment)
{
  this->BuildLog.clear();
  this->Locations.clear();
  this->Name.Reset();
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertex, this->BuildLog);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, fragment, this->BuildLog);
  if (!vs || !fs)
  {
    if (vs)
    {
      glDeleteShader(vs);
    }
    if (fs)
    {
      glDeleteShader(fs);
    }
    return false;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDetachShader(p, vs);
  glDetachShader(p, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok)
  {
    GLint n = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
    std::string msg(static_cast<size_t>(n > 0 ? n : 1), '\0');
    glGetProgramInfoLog(p, n, nullptr, &msg[0]);
    this->BuildLog += "link: " + msg;
    glDeleteProgram(p);
    return false;
  }
  this->Name = Handle<DeleteProgram>(p);
  return true;
}

void Program::Use() const
{
  glUseProgram(this->Name.Get());
}

GLint Program::Uniform(const char* name)
{
  auto it = this->Locations.find(name);
  if (it == this->Locations.end())
  {
    it = this->Locations.emplace(name, glGetUniformLocation(this->Name.Get(), name)).first;
  }
  return it->second;
}

GLint Program::Attribute(const char* name) const
{
  return glGetAttribLocation(this->Name.Get(), name);
}

void Program::Set(const char* name, int v)
{
  glUniform1i(this->Uniform(name), v);
}
void Program::Set(const char* name, float v)
{
  glUniform1f(this->Uniform(name), v);
}
void Program::Set2(const char* name, const float* v)
{
  glUniform2fv(this->Uniform(name), 1, v);
}
void Program::Set3(const char* name, const float* v)
{
  glUniform3fv(this->Uniform(name), 1, v);
}
void Program::Set1v(const char* name, int n, const float* v)
{
  glUniform1fv(this->Uniform(name), n, v);
}
void Program::Set3v(const char* name, int n, const float* v)
{
  glUniform3fv(this->Uniform(name), n, v);
}
void Program::Set4v(const char* name, int n, const float* v)
{
  glUniform4fv(this->Uniform(name), n, v);
}

bool HaveGL33()
{
  return epoxy_is_desktop_gl() && epoxy_gl_version() >= 33;
}
} // namespace gl
} // namespace proxyimages
