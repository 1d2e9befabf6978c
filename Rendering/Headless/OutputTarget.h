/**
 * proxyimages-render's own framebuffer, RGBA8 (PNG) or RGBA32F (EXR) colour and a depth buffer,
 * and the image written from it with OpenImageIO.
 */
#ifndef ProxyImages_OutputTarget_h
#define ProxyImages_OutputTarget_h

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace proxyimages
{
namespace headless
{
class OutputTarget
{
public:
  OutputTarget() = default;
  ~OutputTarget();
  OutputTarget(const OutputTarget&) = delete;
  OutputTarget& operator=(const OutputTarget&) = delete;

  /// Makes the framebuffer (needs a current context). False with a one-line `error`.
  bool Create(int w, int h, bool isFloat, std::string& error);
  /// Binds it, the viewport the whole of it, and clears it to `bg` and depth 1.
  void Clear(const double bg[3]);
  /// Reads the colour back and writes it to `path` (PNG: 8-bit RGB; EXR: float RGBA, zip). False
  /// with a one-line `error` (and no file left behind).
  bool Save(const std::string& path, std::string& error);
  GLuint Framebuffer() const { return this->Fbo; }

private:
  /// Reads the colour back, top row first (OpenGL's rows are bottom first).
  void Read();
  bool Write(const std::string& path, std::string& error) const;

  GLuint Fbo = 0;
  GLuint Buffers[2] = { 0, 0 };
  int W = 0, H = 0;
  bool Float = false;
  std::vector<unsigned char> Rgb;
  std::vector<float> Rgba;
};
} // namespace headless
} // namespace proxyimages

#endif
