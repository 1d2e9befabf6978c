//PROXY::System::Dec
//=========================================================================
// Depth-aware enhancement (paper eq. 11), on the front-most surface: the depth difference
// dD = G * D - D (Gaussian of radius R world units projected to pixels) normalised by R,
// E = sign(dD) |dD / R|^gamma, clamped to [-1, 1]. The composite pass adds lambda * E to the
// colour: brighter where a surface stands in front of its surroundings, darker behind them.
// In proxy space, like the AO: run over the stored front depth once per proxy set and setting;
// the composite looks E up at the proxy pixel that view synthesis carried to each view pixel.
// Output: E in x, 1 in w where there is a front surface.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth;
uniform int uNumLayers;
uniform float uRadius;
uniform float uContrast; // gamma

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  bool hit;
  float z = proxySurfaceZ(uDepth, p, -1, uNumLayers, hit);
  float blurred;
  if (!hit)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float e = 0.0;
  if (proxyBlurredZ(uDepth, p, -1, uNumLayers, proxyKernelPixels(uRadius, z), blurred))
  {
    float dD = clamp((blurred - z) / uRadius, -1.0, 1.0);
    e = sign(dD) * pow(abs(dD), uContrast);
  }
  gl_FragData[0] = vec4(e, 0.0, 0.0, 1.0);
}
