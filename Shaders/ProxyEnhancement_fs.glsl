//VTK::System::Dec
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
//VTK::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth;
uniform int uNumLayers;
uniform float uRadius;
uniform float uContrast; // gamma

const int NDIR = 8;
const int NRING = 3;

// Proxy camera depth of the hit at proxy pixel px, ray distance t.
float proxyZ(vec2 px, float t)
{
  vec3 origin, dir;
  proxyRay(px, origin, dir);
  return dot(origin + t * dir - uPPos, uPFwd);
}

float frontZ(ivec2 p, out bool hit)
{
  ivec2 size = textureSize(uDepth, 0);
  hit = false;
  if (p.x < 0 || p.y < 0 || p.x >= size.x || p.y >= size.y)
  {
    return 0.0;
  }
  vec4 d = texelFetch(uDepth, p, 0);
  float best = -1.0;
  for (int l = 0; l < 4; ++l)
  {
    if (l < uNumLayers && d[l] >= 0.0 && (best < 0.0 || d[l] < best))
    {
      best = d[l];
    }
  }
  hit = best >= 0.0;
  return hit ? proxyZ(vec2(p) + vec2(0.5), best) : 0.0;
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  bool hit;
  float z = frontZ(p, hit);
  if (!hit)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float rpx = uPModel == 1 ? uRadius * uPScale : uRadius * uPScale / max(z, 1e-6);
  rpx = clamp(rpx, 1.0, 64.0);
  float sigma = 0.5 * rpx;
  float sum = 0.0;
  float wsum = 0.0;
  for (int r = 1; r <= NRING; ++r)
  {
    float rr = rpx * float(r) / float(NRING);
    for (int k = 0; k < NDIR; ++k)
    {
      float phi = 6.2831853 * (float(k) + 0.5 * float(r & 1)) / float(NDIR);
      bool h;
      float zs = frontZ(p + ivec2(floor(rr * vec2(cos(phi), sin(phi)) + 0.5)), h);
      if (!h)
      {
        continue;
      }
      float w = exp(-0.5 * rr * rr / (sigma * sigma));
      sum += w * zs;
      wsum += w;
    }
  }
  float e = 0.0;
  if (wsum > 0.0)
  {
    float dD = clamp((sum / wsum - z) / uRadius, -1.0, 1.0);
    e = sign(dD) * pow(abs(dD), uContrast);
  }
  gl_FragData[0] = vec4(e, 0.0, 0.0, 1.0);
}
