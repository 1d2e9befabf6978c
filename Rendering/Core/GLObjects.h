/**
 * A small RAII layer over OpenGL 3.3 core objects for the pass library (functions through
 * libepoxy, which resolves them under GLX and EGL alike). Each object deletes its GL name in its
 * destructor; the context that made it must be current then. Move-only.
 */
#ifndef ProxyImages_GLObjects_h
#define ProxyImages_GLObjects_h

#include <epoxy/gl.h>

#include <initializer_list>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace proxyimages
{
namespace gl
{
/// A GL name with its deleter.
template <void (*Delete)(GLuint)>
class Handle
{
public:
  Handle() = default;
  explicit Handle(GLuint id)
    : Id(id)
  {
  }
  ~Handle() { this->Reset(); }
  Handle(Handle&& o) noexcept
    : Id(std::exchange(o.Id, 0))
  {
  }
  Handle& operator=(Handle&& o) noexcept
  {
    if (this != &o)
    {
      this->Reset();
      this->Id = std::exchange(o.Id, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  void Reset()
  {
    if (this->Id)
    {
      Delete(this->Id);
      this->Id = 0;
    }
  }
  GLuint Get() const { return this->Id; }
  explicit operator bool() const { return this->Id != 0; }

private:
  GLuint Id = 0;
};

void DeleteTexture(GLuint id);
void DeleteBuffer(GLuint id);
void DeleteFramebuffer(GLuint id);
void DeleteRenderbuffer(GLuint id);
void DeleteVertexArray(GLuint id);
void DeleteProgram(GLuint id);

/// A 2D or 3D float texture (clamped to edge).
class Texture
{
public:
  /// RGBA32F, `data` may be null (contents undefined). Nearest or linear filtering.
  void Allocate2D(int w, int h, const float* data, bool linear);
  /// RGBA32F W x H x D, nearest.
  void Allocate3D(int w, int h, int d, const float* data);
  void SetLinear(bool linear);
  void Bind(int unit) const;
  /// Reads level 0 back (RGBA float, 2D only).
  std::vector<float> Read() const;
  GLuint Id() const { return this->Name.Get(); }
  int Width() const { return this->W; }
  int Height() const { return this->H; }
  explicit operator bool() const { return static_cast<bool>(this->Name); }
  void Reset() { this->Name.Reset(); }

private:
  Handle<DeleteTexture> Name;
  GLenum Target = GL_TEXTURE_2D;
  int W = 0, H = 0, D = 0;
};

/// A depth renderbuffer.
class DepthBuffer
{
public:
  void Allocate(int w, int h);
  GLuint Id() const { return this->Name.Get(); }
  explicit operator bool() const { return static_cast<bool>(this->Name); }
  void Reset() { this->Name.Reset(); }

private:
  Handle<DeleteRenderbuffer> Name;
};

/// A vertex or index buffer.
class Buffer
{
public:
  void Upload(GLenum target, const void* data, size_t bytes);
  template <typename T>
  void Upload(GLenum target, const std::vector<T>& v)
  {
    this->Upload(target, v.data(), v.size() * sizeof(T));
  }
  void Bind() const;
  explicit operator bool() const { return static_cast<bool>(this->Name); }
  void Reset() { this->Name.Reset(); }

private:
  Handle<DeleteBuffer> Name;
  GLenum Target = GL_ARRAY_BUFFER;
};

class VertexArray
{
public:
  void Bind();
  void Reset() { this->Name.Reset(); }

private:
  Handle<DeleteVertexArray> Name;
};

/// One framebuffer object whose attachments change from pass to pass.
class Framebuffer
{
public:
  /// Binds it and attaches `colors` (a null entry leaves that attachment empty and its draw
  /// buffer GL_NONE) and `depth` (may be null); sets the draw buffers.
  void Attach(std::initializer_list<const Texture*> colors, const DepthBuffer* depth);
  /// Detaches everything (the textures can then be sampled).
  void Detach();
  void Reset() { this->Name.Reset(); }

private:
  Handle<DeleteFramebuffer> Name;
  int Attached = 0;
};

/// A linked program with cached uniform locations.
class Program
{
public:
  /// Compiles and links; false with Log() on failure.
  bool Build(const std::string& vertex, const std::string& fragment);
  const std::string& Log() const { return this->BuildLog; }
  void Use() const;
  GLint Uniform(const char* name);
  GLint Attribute(const char* name) const;
  void Set(const char* name, int v);
  void Set(const char* name, float v);
  void Set2(const char* name, const float* v);
  void Set3(const char* name, const float* v);
  void Set1v(const char* name, int n, const float* v);
  void Set3v(const char* name, int n, const float* v);
  void Set4v(const char* name, int n, const float* v);
  explicit operator bool() const { return static_cast<bool>(this->Name); }

private:
  Handle<DeleteProgram> Name;
  std::unordered_map<std::string, GLint> Locations;
  std::string BuildLog;
};

/// While one lives (on this thread), destroyed objects forget their GL names instead of
/// deleting them: for objects whose context is gone or not current.
class ScopedAbandon
{
public:
  ScopedAbandon();
  ~ScopedAbandon();
  ScopedAbandon(const ScopedAbandon&) = delete;
  ScopedAbandon& operator=(const ScopedAbandon&) = delete;
  static bool Active();
};

/// Whether a GL 3.3 (or newer) context is current.
bool HaveGL33();
} // namespace gl
} // namespace proxyimages

#endif
