// The pass library on its own EGL context, with no ParaView and no X server (issue 13: GL tests
// that do not need ParaView run on EGL; issue 14: exact pass counts, and a pass whose shader does
// not compile is not counted as run). Synthetic proxies: a sphere seen by a perspective camera,
// its depth computed here in closed form (ray-sphere intersection).
#include "EglContext.h"
#include "ProxyCamera.h"
#include "ProxyRenderer.h"

#include <epoxy/gl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
int failures = 0, passes = 0;
void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  failures += ok ? 0 : 1;
  passes += ok ? 1 : 0;
}

// A sphere of radius R at the origin seen from +z: one depth layer and a Reference.
ProxySet SphereProxies(int w, int h)
{
  ProxySet s;
  s.Version = 1.0;
  s.Camera.Model = CameraModelType::Perspective;
  s.Camera.Position = glm::dvec3(0.0, 0.0, 10.0);
  s.Camera.FocalPoint = glm::dvec3(0.0);
  s.Camera.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  s.Camera.ViewAngle = 30.0;
  s.Camera.Width = w;
  s.Camera.Height = h;
  s.Width = w;
  s.Height = h;
  s.NumLayers = 1;
  s.HasReference = true;
  s.HasBounds = true;
  const double R = 2.0;
  for (int k = 0; k < 3; ++k)
  {
    s.VolumeBounds[2 * k] = -R;
    s.VolumeBounds[2 * k + 1] = R;
  }
  s.IsoValues = { 0.5 };
  const ProxyCamera cam(s.Camera);
  s.Depth.assign(4 * static_cast<size_t>(w) * h, -1.0f);
  s.Distortion.assign(s.Depth.size(), 0.0f);
  s.Reference.assign(s.Depth.size(), 0.0f);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
      const double b = glm::dot(r.Origin, r.Direction);
      const double c = glm::dot(r.Origin, r.Origin) - R * R;
      const double disc = b * b - c;
      const size_t k = static_cast<size_t>(j) * w + i;
      if (disc >= 0.0)
      {
        s.Depth[4 * k] = static_cast<float>(-b - std::sqrt(disc));
        s.Reference[4 * k + 0] = 0.6f;
        s.Reference[4 * k + 1] = 0.3f;
        s.Reference[4 * k + 2] = 0.1f;
        s.Reference[4 * k + 3] = 0.8f;
      }
    }
  }
  return s;
}

FrameView ViewAt(const ProxySet& s, double azimuthDeg, int w, int h, GLuint fbo)
{
  FrameView v;
  v.Camera = s.Camera;
  const double a = azimuthDeg * 3.14159265358979323846 / 180.0;
  v.Camera.Position = glm::dvec3(10.0 * std::sin(a), 0.0, 10.0 * std::cos(a));
  v.Camera.Width = w;
  v.Camera.Height = h;
  v.Near = 5.0;
  v.Far = 15.0;
  v.TargetFramebuffer = fbo;
  return v;
}

// Exactly these passes ran (once each) between two counter snapshots, and in the frame's bits.
void CheckRan(const ProxyRenderer& r, const int before[NumberOfPasses], const FrameStats& st,
  std::vector<int> expected, const std::string& what)
{
  bool ok = true;
  int bits = 0;
  for (int p : expected)
  {
    bits |= 1 << p;
  }
  std::string got;
  for (int p = 0; p < NumberOfPasses; ++p)
  {
    const int d = r.PassRuns(p) - before[p];
    const int want = (bits >> p) & 1;
    ok = ok && d == want;
    if (d)
    {
      got += std::string(got.empty() ? "" : ", ") + ProxyRenderer::PassName(p);
    }
  }
  Check(ok && st.PassesRun == bits, what + ": ran [" + got + "]");
}

void Snapshot(const ProxyRenderer& r, int out[NumberOfPasses])
{
  for (int p = 0; p < NumberOfPasses; ++p)
  {
    out[p] = r.PassRuns(p);
  }
}

// Rendered pixels with alpha (the sphere) in the target.
int LitPixels(int w, int h)
{
  std::vector<unsigned char> px(4 * static_cast<size_t>(w) * h);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  int lit = 0;
  for (size_t k = 0; k < px.size(); k += 4)
  {
    lit += (px[k] | px[k + 1] | px[k + 2]) != 0 ? 1 : 0;
  }
  return lit;
}
} // namespace

int main()
{
  headless::EglContext egl;
  std::string error;
  if (!egl.Create(-1, error))
  {
    std::printf("FAILED: no EGL context: %s\n", error.c_str());
    return 1;
  }
  std::printf("EGL: %s, %s\n", egl.Platform().c_str(), egl.Renderer().c_str());
  const int W = 64, H = 48;
  GLuint fbo = 0, color = 0, depth = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  Check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "target framebuffer");

  const ProxySet proxies = SphereProxies(W, H);
  FrameSettings settings;
  settings.Colors = Coloring::Reference;
  FrameStats st;
  int before[NumberOfPasses];
  ProxyRenderer r;
  auto render = [&](double azimuth, const std::string& what, std::vector<int> expected,
                  bool expectOk) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    Snapshot(r, before);
    const bool ok = r.Render(proxies, ViewAt(proxies, azimuth, W, H, fbo), settings, st);
    Check(ok == expectOk, what + (ok ? ": drawn" : ": refused: " + r.Error()));
    CheckRan(r, before, st, expected, what);
    return LitPixels(W, H);
  };

  // Generating camera: the proxies as they are, the composite only.
  const int lit0 = render(0.0, "generating camera", { PassComposite }, true);
  Check(lit0 > 300, "the sphere is drawn at the generating camera (" + std::to_string(lit0) + " px)");
  render(0.0, "re-render", { PassComposite }, true);
  // Turned: layer and volume synthesis, composite.
  const int lit1 = render(20.0, "turned 20 deg", { PassSynthesis, PassVolumeSynthesis, PassComposite }, true);
  Check(lit1 > 300, "the turned sphere is drawn (" + std::to_string(lit1) + " px)");

  // A composite that does not compile: the frame is refused, the composite not counted, and
  // nothing is drawn; the error names the pass and the shader.
  r.OverrideShader("ProxyComposite_fs.glsl", "//PROXY::System::Dec\nthis is not GLSL\n");
  const int litBad = render(20.0, "broken composite shader", {}, false);
  Check(r.Error().find("composite") != std::string::npos &&
      r.Error().find("ProxyComposite_fs.glsl") != std::string::npos,
    "the error names the composite pass and its shader: " + r.Error());
  Check(litBad == 0, "nothing drawn with a broken composite (" + std::to_string(litBad) + " px)");
  render(20.0, "broken composite, again (remembered, not rebuilt)", {}, false);
  r.OverrideShader("ProxyComposite_fs.glsl", "");
  render(20.0, "composite restored", { PassComposite }, true);

  // A synthesis that does not compile on a camera move: not counted, and the passes that read
  // it (volume synthesis, composite) do not run.
  r.OverrideShader("ProxySynthesisLayers_fs.glsl", "//PROXY::System::Dec\nvoid main() { undefined(); }\n");
  render(25.0, "broken synthesis shader", {}, false);
  r.OverrideShader("ProxySynthesisLayers_fs.glsl", "");
  render(25.0, "synthesis restored", { PassSynthesis, PassVolumeSynthesis, PassComposite }, true);

  // The caller's GL state is as it was after a frame.
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(3, 4, 50, 40);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 2, 30, 20);
  glActiveTexture(GL_TEXTURE3);
  FrameView v = ViewAt(proxies, 30.0, W, H, fbo);
  settings.Relighting = true;
  settings.AmbientOcclusion = true;
  settings.RelightReference = true;
  r.Render(proxies, v, settings, st);
  GLint vp[4], sc[4], fb = 0, active = 0, src = 0, prog = 0;
  glGetIntegerv(GL_VIEWPORT, vp);
  glGetIntegerv(GL_SCISSOR_BOX, sc);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fb);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  glGetIntegerv(GL_BLEND_SRC_RGB, &src);
  glGetIntegerv(GL_CURRENT_PROGRAM, &prog);
  Check(vp[0] == 3 && vp[1] == 4 && vp[2] == 50 && vp[3] == 40 && sc[0] == 1 && sc[2] == 30 &&
      glIsEnabled(GL_BLEND) && glIsEnabled(GL_SCISSOR_TEST) && fb == static_cast<GLint>(fbo) &&
      active == GL_TEXTURE3 && src == GL_SRC_ALPHA && prog == 0,
    "the caller's GL state is restored after a frame with every effect");

  // Released and abandoned resources are rebuilt on the next frame.
  settings = FrameSettings();
  settings.Colors = Coloring::Reference;
  glDisable(GL_SCISSOR_TEST);
  r.ReleaseGraphics();
  const int litR = render(20.0, "after ReleaseGraphics", { PassSynthesis, PassVolumeSynthesis, PassComposite }, true);
  Check(litR == lit1, "the same picture after ReleaseGraphics (" + std::to_string(litR) + " px)");
  r.Abandon();
  const int litA = render(20.0, "after Abandon", { PassSynthesis, PassVolumeSynthesis, PassComposite }, true);
  Check(litA == lit1, "the same picture after Abandon (" + std::to_string(litA) + " px)");
  std::printf("%d checks: %d passed, %d failed\n", passes + failures, passes, failures);
  return failures ? 1 : 0;
}
