#include "PredictionPass.h"

#include "FrameContext.h"

namespace proxyimages
{
namespace render
{
bool PredictionPass::Wanted(const FrameContext& ctx) const
{
  return ctx.Predict;
}

std::vector<double> PredictionPass::Key(const FrameContext& ctx) const
{
  std::vector<double> key = { ctx.Proxies.Version, double(ctx.Proxies.PropagationMethod) };
  key.insert(key.end(), ctx.Prediction->Table.begin(), ctx.Prediction->Table.end());
  return key;
}

void PredictionPass::UploadModel(FrameContext& ctx)
{
  const ProxySet& s = ctx.Proxies;
  const ColorModel& m = s.Model;
  const int L = m.Intervals(), K = m.Clusters(), Q = (L + 3) / 4;
  const size_t n = static_cast<size_t>(s.Width) * s.Height;
  std::vector<float> buf(4 * n * Q, 0.0f);
  for (size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < L; ++k)
    {
      buf[4 * ((k / 4) * n + i) + k % 4] = s.Attenuation[i * L + k];
    }
  }
  ctx.Resources.PredAttenuation.Allocate3D(s.Width, s.Height, Q, buf.data());
  // (4Q + 1) x K texels: a_k, J_k rows R, G, B (zero padded), c_k.
  const int mw = 4 * Q + 1;
  std::vector<float> mbuf(4 * static_cast<size_t>(mw) * K, 0.0f);
  for (int k = 0; k < K; ++k)
  {
    float* row = mbuf.data() + 4 * static_cast<size_t>(mw) * k;
    for (int j = 0; j < L; ++j)
    {
      row[j] = m.Centroid(k)[j];
      for (int r = 0; r < 3; ++r)
      {
        row[4 * Q * (r + 1) + j] = m.Jacobian(k)[r * L + j];
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      row[16 * Q + r] = m.Colour(k)[r];
    }
  }
  ctx.Resources.PredModel.Allocate2D(mw, K, mbuf.data(), false);
}

bool PredictionPass::Run(FrameContext& ctx)
{
  const ColorModel& m = ctx.Proxies.Model;
  const int L = m.Intervals(), K = m.Clusters(), Q = (L + 3) / 4;
  const ShaderConstants constants = { { "PROXY_L", L }, { "PROXY_Q", Q }, { "PROXY_K", K },
    { "PROXY_METHOD", ctx.Proxies.PropagationMethod } };
  gl::Program* prog =
    ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxyColorPrediction_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  if (!r.PredAttenuation)
  {
    UploadModel(ctx);
  }
  if (!r.Predicted)
  {
    // Looked up at sub-pixel positions at synthesized views, as the stored Reference.
    r.Predicted.Allocate2D(ctx.Proxies.Width, ctx.Proxies.Height, nullptr, true);
  }
  const AttenuationPropagation& propagation = ctx.Prediction->Propagation;
  std::vector<float> ext(4 * Q, 0.0f), opr(4 * Q, 0.0f);
  for (int k = 0; k < L; ++k)
  {
    ext[k] = static_cast<float>(propagation.ExtinctionRatios()[k]);
    opr[k] = static_cast<float>(propagation.OpacityRatios()[k]);
  }
  ctx.BindTargets({ &r.Predicted }, false, true);
  prog->Use();
  r.PredAttenuation.Bind(0);
  r.PredModel.Bind(1);
  prog->Set("uAttenuation", 0);
  prog->Set("uModel", 1);
  prog->Set4v("uExtinction", Q, ext.data());
  prog->Set4v("uOpacityRatio", Q, opr.data());
  prog->Set("uMaxTau", static_cast<float>(AttenuationPropagation::MaxOpticalDepth));
  ctx.DrawQuad();
  r.FBO.Detach();
  return true;
}

void PredictionPass::Publish(FrameContext& ctx) const
{
  ctx.Predicted = static_cast<bool>(ctx.Resources.Predicted);
}
} // namespace render
} // namespace proxyimages
