#include "FrameContext.h"

#include "PassGraph.h"

namespace proxyimages
{
namespace render
{
void FrameResources::ReleaseViewTargets()
{
  this->ViewDepth.Reset();
  for (gl::Texture* t :
    { &this->SynthDepth, &this->SynthSource, &this->SynthIndex, &this->Diffuse, &this->Specular,
      &this->VolumeColor, &this->MergedColor, &this->Confidence, &this->SetLayerDepth,
      &this->MergedReduced })
  {
    t->Reset();
  }
  this->LightingCleared = false;
}

void FrameResources::ReleaseProxyTargets()
{
  for (auto& n : this->Normals)
  {
    n.Reset();
  }
  for (gl::Texture* t :
    { &this->AO, &this->Enhance, &this->PredAttenuation, &this->PredModel, &this->Predicted })
  {
    t->Reset();
  }
}

gl::Texture& FrameResources::Ensure(gl::Texture& t, int w, int h)
{
  if (!t)
  {
    t.Allocate2D(w, h, nullptr, false);
  }
  return t;
}

double FrameContext::ReferenceVersion() const
{
  return this->Predicted ? this->Graph.Version(PassPrediction) : 0.0;
}

double FrameContext::GeometryVersion() const
{
  return this->Identity ? this->Proxies.Version
                        : 1e6 * this->Proxies.Version + this->Graph.Version(PassSynthesis);
}

void FrameContext::BindTargets(
  std::initializer_list<const gl::Texture*> colors, bool depth, bool proxySized)
{
  FrameResources& r = this->Resources;
  if (depth && !r.ViewDepth)
  {
    // A depth buffer of the view's size, kept with the view targets.
    r.ViewDepth.Allocate(this->VW, this->VH);
  }
  r.FBO.Attach(colors, depth ? &r.ViewDepth : nullptr);
  if (proxySized)
  {
    glViewport(0, 0, this->Proxies.Width, this->Proxies.Height);
  }
  else
  {
    glViewport(0, 0, this->VW, this->VH);
  }
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void FrameContext::SetCamera(gl::Program& prog, char which, const ProxyCamera& cam)
{
  auto name = [which](const char* suffix) { return std::string("u") + which + suffix; };
  auto set3 = [&](const char* suffix, const glm::dvec3& v) {
    const float f[3] = { static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z) };
    prog.Set3(name(suffix).c_str(), f);
  };
  const CameraSpec& s = cam.Spec();
  prog.Set(name("Model").c_str(), static_cast<int>(s.Model));
  set3("Pos", s.Position);
  set3("Right", cam.Right());
  set3("Up", cam.Up());
  set3("Fwd", cam.Forward());
  prog.Set(name("Scale").c_str(), static_cast<float>(cam.PixelsPerPlaneUnit()));
  const float pole[2] = { static_cast<float>(cam.Pole().x), static_cast<float>(cam.Pole().y) };
  prog.Set2(name("Pole").c_str(), pole);
  prog.Set(name("K").c_str(), static_cast<float>(s.DistortionStrength));
  prog.Set(name("Z0").c_str(), static_cast<float>(s.DistortionNearDepth));
}

void FrameContext::DrawQuad()
{
  this->Resources.QuadVAO.Bind();
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}
} // namespace render
} // namespace proxyimages
