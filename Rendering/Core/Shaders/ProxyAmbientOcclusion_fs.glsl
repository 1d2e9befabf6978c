//PROXY::System::Dec
//=========================================================================
// Proxy ambient occlusion, one channel per layer, in proxy space (the paper's proxy AO works
// on the proxy image): run over the stored depth layers once per proxy set and AO setting, not
// per view. View synthesis carries each view pixel's proxy pixel, and the composite looks the
// AO factor up there, so a camera move does not rerun this pass. Points are the world hits on
// the proxy rays, expressed in the proxy camera frame; kernel samples are placed through the
// proxy's pinhole projection (for volume distortion proxies an approximation: it only chooses
// which neighbours are sampled, their positions are exact).
// uMethod 0, anisotropic (paper eq. 5): the kernel is the disk of radius R (world units) in the
//   tangent plane of the surface point, seen in the image: an ellipse whose short axis follows
//   the projected normal. Each sample of the disk looks up the layer's depth under it; the
//   surface there occludes when it rises above the tangent plane, weighted by its height over
//   the plane and a fall-off with distance. AO = 1 - strength * mean occlusion.
// uMethod 1, Unsharp Mask (Luft et al. 2006, isotropic): dD = G * D - D with a Gaussian of
//   radius R projected to pixels; a pixel behind its surroundings (dD < 0) is darkened by
//   strength * min(1, -dD / R).
// Output: AO factor in [0, 1] per layer (1 = open, no occlusion), 1 where there is no hit.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth;
uniform sampler2D uNormals0;
uniform sampler2D uNormals1;
uniform sampler2D uNormals2;
uniform sampler2D uNormals3;
uniform int uNumLayers;
uniform int uMethod;
uniform float uRadius;   // world units
uniform float uStrength; // 0..1

// World-frame normal (normals pass) in the proxy camera frame.
vec3 normalAt(ivec2 p, int layer)
{
  vec3 n;
  if (layer == 0) n = texelFetch(uNormals0, p, 0).xyz;
  else if (layer == 1) n = texelFetch(uNormals1, p, 0).xyz;
  else if (layer == 2) n = texelFetch(uNormals2, p, 0).xyz;
  else n = texelFetch(uNormals3, p, 0).xyz;
  return vec3(dot(n, uPRight), dot(n, uPUp), dot(n, uPFwd));
}

float anisotropicAO(ivec2 p, int layer, float t)
{
  vec3 x = proxyCameraPoint(vec2(p) + vec2(0.5), t);
  vec3 n = normalAt(p, layer);
  vec3 a = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 t1 = normalize(cross(n, a));
  vec3 t2 = cross(n, t1);
  float occ = 0.0;
  float total = 0.0;
  for (int r = 1; r <= PROXY_RINGS; ++r)
  {
    float rr = uRadius * float(r) / float(PROXY_RINGS);
    for (int k = 0; k < PROXY_DIRECTIONS; ++k)
    {
      float phi = proxyKernelAngle(r, k);
      vec3 s = x + rr * (cos(phi) * t1 + sin(phi) * t2);
      ivec2 sp = ivec2(floor(proxyCameraToPixel(s)));
      float ts = proxyDepthAt(uDepth, sp, layer);
      total += 1.0;
      if (ts < 0.0)
      {
        continue;
      }
      vec3 y = proxyCameraPoint(vec2(sp) + vec2(0.5), ts);
      vec3 v = y - x;
      float h = dot(v, n);
      float dist = length(v);
      if (h > 0.02 * uRadius && dist < 2.0 * uRadius)
      {
        occ += clamp(h / uRadius, 0.0, 1.0) * (1.0 - 0.5 * dist / uRadius);
      }
    }
  }
  return 1.0 - uStrength * clamp(occ / total * 2.0, 0.0, 1.0);
}

// Luft et al.'s unsharp mask: darkens where the blurred depth G * D lies in front (dD < 0).
float unsharpMaskAO(ivec2 p, int layer, float t)
{
  float z = proxyCameraPoint(vec2(p) + vec2(0.5), t).z;
  float blurred;
  if (!proxyBlurredZ(uDepth, p, layer, uNumLayers, proxyKernelPixels(uRadius, z), blurred))
  {
    return 1.0;
  }
  return 1.0 - uStrength * clamp(-(blurred - z) / uRadius, 0.0, 1.0);
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  vec4 result = vec4(1.0);
  for (int l = 0; l < 4; ++l)
  {
    if (l >= uNumLayers)
    {
      break;
    }
    float t = proxyDepthAt(uDepth, p, l);
    if (t < 0.0)
    {
      continue;
    }
    result[l] = uMethod == 1 ? unsharpMaskAO(p, l, t) : anisotropicAO(p, l, t);
  }
  gl_FragData[0] = result;
}
