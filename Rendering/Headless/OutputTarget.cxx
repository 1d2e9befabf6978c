#include "OutputTarget.h"

#include "ConsoleMessages.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>

#ifndef PROXYIMAGES_VERSION
#define PROXYIMAGES_VERSION "unknown"
#endif

namespace proxyimages
{
namespace headless
{
namespace
{
// Reads the bound read framebuffer's w x h pixels of `channels` values each, top row first.
template <typename T>
void ReadRows(int w, int h, int channels, GLenum format, GLenum type, std::vector<T>& out)
{
  const size_t row = static_cast<size_t>(channels) * w;
  std::vector<T> raw(row * h);
  glReadPixels(0, 0, w, h, format, type, raw.data());
  out.resize(row * h);
  for (int j = 0; j < h; ++j)
  {
    std::copy_n(raw.data() + row * size_t(h - 1 - j), row, out.data() + row * size_t(j));
  }
}
} // namespace

OutputTarget::~OutputTarget()
{
  if (this->Fbo)
  {
    glDeleteFramebuffers(1, &this->Fbo);
    glDeleteRenderbuffers(2, this->Buffers);
  }
}

bool OutputTarget::Create(int w, int h, bool isFloat, std::string& error)
{
  this->W = w;
  this->H = h;
  this->Float = isFloat;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (w > maxSize || h > maxSize)
  {
    error = "the image size " + std::to_string(w) + "x" + std::to_string(h) +
      " exceeds this OpenGL's limit of " + std::to_string(maxSize);
    return false;
  }
  glGenFramebuffers(1, &this->Fbo);
  glGenRenderbuffers(2, this->Buffers);
  glBindRenderbuffer(GL_RENDERBUFFER, this->Buffers[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, isFloat ? GL_RGBA32F : GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, this->Buffers[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, this->Fbo);
  glFramebufferRenderbuffer(
    GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, this->Buffers[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, this->Buffers[1]);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
  {
    char b[64];
    std::snprintf(b, sizeof b, "0x%x", status);
    error = std::string("the output framebuffer is incomplete (status ") + b + ")";
    return false;
  }
  return true;
}

void OutputTarget::Clear(const double bg[3])
{
  glBindFramebuffer(GL_FRAMEBUFFER, this->Fbo);
  glViewport(0, 0, this->W, this->H);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(float(bg[0]), float(bg[1]), float(bg[2]), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

bool OutputTarget::Save(const std::string& path, std::string& error)
{
  this->Read();
  return this->Write(path, error);
}

void OutputTarget::Read()
{
  glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (this->Float)
  {
    ReadRows(this->W, this->H, 4, GL_RGBA, GL_FLOAT, this->Rgba);
  }
  else
  {
    ReadRows(this->W, this->H, 3, GL_RGB, GL_UNSIGNED_BYTE, this->Rgb);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

bool OutputTarget::Write(const std::string& path, std::string& error) const
{
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    error = "cannot write " + path + ": " + OIIO::geterror();
    return false;
  }
  const bool isFloat = this->Float;
  OIIO::ImageSpec spec(
    this->W, this->H, isFloat ? 4 : 3, isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (isFloat)
  {
    spec.attribute("compression", "zip");
  }
  spec.attribute("Software", std::string(Prog) + " " + PROXYIMAGES_VERSION);
  bool ok = out->open(path, spec);
  ok = ok &&
    (isFloat ? out->write_image(OIIO::TypeDesc::FLOAT, this->Rgba.data())
             : out->write_image(OIIO::TypeDesc::UINT8, this->Rgb.data()));
  ok = out->close() && ok;
  if (!ok)
  {
    std::string why = out->geterror();
    while (!why.empty() && why.back() == '\n')
    {
      why.pop_back();
    }
    error = "cannot write " + path + (why.empty() ? std::string() : ": " + why);
    std::remove(path.c_str());
    return false;
  }
  return true;
}
} // namespace headless
} // namespace proxyimages
