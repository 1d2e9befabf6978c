//PROXY::System::Dec
//=========================================================================
// Final composite, drawn into the view over what is already there (premultiplied colour,
// blending ONE, ONE_MINUS_SRC_ALPHA).
// uColoring 0, Layers: the layers hit at the pixel are sorted by depth and composited front to
//   back with their colour and opacity; relighting, ambient occlusion and enhancement shade them.
// uColoring 1, Reference: the stored volume rendering, carried to the view by the front-most
//   depth layer or, with volume synthesis, where nearer, by the edge and back of the front
//   surface thickened along the proxy rays (uVolume); at the generating camera it is shown as
//   it is. Relighting and ambient occlusion of the front surface modulate it.
// uSetLayersOn 1 (a camera set, Layers colouring): per layer, the other chosen views' hit
//   (uSetLayers, the nearest of them) is used, unshaded, where the nearest view has no hit or
//   where it lies in front of the nearest view's hit by more than the tolerance setTolerance()
//   (the nearest view could not see that matter: outside its frame or hidden from it); within
//   the tolerance the nearest view wins.
// uMergedOn 1 (segment synthesis): the Reference colour is the merged segments' (uMerged).
// uConfidenceOn 1: the confidence map (uConfidence) is drawn over the result, half opaque: green
//   where the matter was seen by a stored view along a near ray, to red at 45 deg or unseen.
// uOutput 1 writes the front depth instead, encoded in 24 bits over uDepthRange
//   (0 = no hit; else 1 + round((t - lo) / (hi - lo) * (2^24 - 2))), blending off: a readable
//   channel for tests of the synthesized geometry.
//=========================================================================
//PROXY::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth;     // ray distance of layers 0..3 at each pixel (view or proxy)
uniform sampler2D uSource;    // synthesized: proxy pixel (xy) of the front surface, valid in w
uniform sampler2D uReference; // proxy Reference (premultiplied RGBA)
uniform sampler2D uDiffuse;   // view space (lighting pass)
uniform sampler2D uSpecular;
uniform sampler2D uAO;        // proxy space (AO per layer at each proxy pixel)
uniform sampler2D uEnhance;   // proxy space (E of the front surface at each proxy pixel)
uniform sampler2D uVolume;    // volume synthesis: the shell's Reference colour (alpha < 0: none)
uniform sampler2D uIndex;     // synthesized: proxy pixel index (j * width + i) of layers 0..3
uniform sampler2D uMerged;    // segment synthesis: premultiplied RGBA
uniform sampler2D uConfidence; // confidence map (views, angle, depth spread, unseen fraction)
uniform sampler2D uSetLayers; // a set's other views: layer depths where the nearest view missed
uniform vec2 uProxySize;
uniform vec2 uDepthRange;
// Set layers: a pixel footprint at view-ray distance t is uFootprint.x * t + uFootprint.y (the
// larger of the view's and the nearest proxy camera's).
uniform vec2 uFootprint;
// The feature switches: compile-time constants in a specialised variant (the mapper defines
// them, one variant per feature set; llvmpipe would otherwise run every branch), else uniforms.
#ifndef PROXY_SPECIALISED
uniform int uVolumeOn;
uniform int uMergedOn;
uniform int uConfidenceOn;
uniform int uSetLayersOn;
uniform int uIdentity;   // 1: the view is the generating camera, pixels map one to one
uniform int uNumLayers;
uniform int uColoring;
uniform int uOutput;
uniform int uLighting;
uniform int uAOOn;
uniform int uEnhanceOn;
#endif
uniform float uAmbient;
uniform float uDiffuseK;
uniform float uSpecularK;
uniform float uEnhanceStrength;
uniform vec3 uLayerColor[4];
uniform float uLayerOpacity[4];

// The proxy pixel that layer l at view pixel p came from (the pixel itself at the generating
// camera); x < 0 where there is none.
ivec2 sourcePixel(int l, ivec2 p)
{
  if (uIdentity != 0)
  {
    return p;
  }
  float k = texelFetch(uIndex, p, 0)[l];
  if (k < 0.0)
  {
    return ivec2(-1);
  }
  // Float maths (integer division is scalar in llvmpipe): exact for indices below 2^24.
  float j = floor((k + 0.5) / uProxySize.x);
  return ivec2(int(k - j * uProxySize.x + 0.5), int(j));
}

float shade(int l, ivec2 p, out float spec)
{
  float ao = 1.0;
  if (uAOOn != 0)
  {
    ivec2 s = sourcePixel(l, p);
    ao = s.x >= 0 ? texelFetch(uAO, s, 0)[l] : 1.0;
  }
  spec = 0.0;
  if (uLighting == 0)
  {
    return ao;
  }
  spec = uSpecularK * texelFetch(uSpecular, p, 0)[l];
  return ao * (uAmbient + uDiffuseK * texelFetch(uDiffuse, p, 0)[l]);
}

// The depth tolerance of the set layers' test at pixel p for layer l hit at distance t: two
// pixel footprints plus the layer's depth change to its neighbours (its slope over a pixel; a
// surface seen at a grazing angle moves that much between two views' samplings of it), the
// slope capped at eight footprints (a silhouette's jump is no slope).
float setTolerance(int l, ivec2 p, float t)
{
  float fp = uFootprint.x * t + uFootprint.y;
  ivec2 size = textureSize(uDepth, 0);
  float slope = 0.0;
  ivec2 steps[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  for (int k = 0; k < 4; ++k)
  {
    ivec2 q = clamp(p + steps[k], ivec2(0), size - 1);
    float n = texelFetch(uDepth, q, 0)[l];
    slope = n >= 0.0 ? max(slope, abs(n - t)) : slope;
  }
  return 2.0 * fp + min(slope, 8.0 * fp);
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  vec4 d = texelFetch(uDepth, p, 0);
  // A set's other views win a layer where the nearest view did not hit it, or hit it behind
  // their surface by more than the tolerance (unshaded: the proxy-space effects are looked up
  // in the nearest view).
  bool filled[4] = bool[4](false, false, false, false);
  if (uSetLayersOn != 0)
  {
    vec4 m = texelFetch(uSetLayers, p, 0);
    for (int l = 0; l < 4; ++l)
    {
      if (l < uNumLayers && m[l] >= 0.0 && (d[l] < 0.0 || m[l] < d[l] - setTolerance(l, p, d[l])))
      {
        filled[l] = true;
        d[l] = m[l];
      }
    }
  }
  // Sort the layers hit here by depth (at most 4).
  int order[4];
  int n = 0;
  for (int l = 0; l < 4; ++l)
  {
    if (l < uNumLayers && d[l] >= 0.0)
    {
      order[n] = l;
      ++n;
    }
  }
  for (int i = 1; i < 4; ++i)
  {
    for (int j = i; j > 0; --j)
    {
      if (j < n && d[order[j]] < d[order[j - 1]])
      {
        int tmp = order[j];
        order[j] = order[j - 1];
        order[j - 1] = tmp;
      }
    }
  }

  if (uOutput == 1)
  {
    if (n == 0)
    {
      gl_FragData[0] = vec4(0.0, 0.0, 0.0, 1.0);
      return;
    }
    float u = clamp((d[order[0]] - uDepthRange.x) / (uDepthRange.y - uDepthRange.x), 0.0, 1.0);
    float code = 1.0 + floor(u * 16777214.0 + 0.5);
    float r = floor(code / 65536.0);
    float g = floor((code - r * 65536.0) / 256.0);
    float b = code - r * 65536.0 - g * 256.0;
    gl_FragData[0] = vec4(r / 255.0, g / 255.0, b / 255.0, 1.0);
    return;
  }

  vec4 result = vec4(0.0);
  if (uColoring == 1)
  {
    vec4 ref;
    if (uIdentity != 0)
    {
      ref = texelFetch(uReference, p, 0);
    }
    else if (uMergedOn != 0)
    {
      ref = texelFetch(uMerged, p, 0);
    }
    else
    {
      vec4 src = texelFetch(uSource, p, 0);
      ref = src.w > 0.0 ? texture(uReference, src.xy / uProxySize) : vec4(0.0);
      if (uVolumeOn != 0)
      {
        // Volume synthesis: a hit on the shell's columns or back face where it is nearer than
        // the front face (alpha >= 0), else the front face's colour above.
        vec4 v = texelFetch(uVolume, p, 0);
        ref = v.a >= 0.0 ? v : ref;
      }
    }
    if (n > 0 && (uLighting != 0 || uAOOn != 0))
    {
      float spec;
      float k = shade(order[0], p, spec);
      ref.rgb = ref.rgb * k + spec * ref.a;
    }
    result = ref;
  }
  else
  {
    float transmit = 1.0;
    for (int i = 0; i < 4; ++i)
    {
      if (i >= n)
      {
        break;
      }
      int l = order[i];
      float spec = 0.0;
      float k = filled[l] ? 1.0 : shade(l, p, spec);
      vec3 c = uLayerColor[l] * k + vec3(spec);
      float a = uLayerOpacity[l];
      result.rgb += transmit * a * c;
      transmit *= 1.0 - a;
    }
    result.a = 1.0 - transmit;
  }
  if (uEnhanceOn != 0 && result.a > 0.0)
  {
    ivec2 s = n > 0 ? sourcePixel(order[0], p) : ivec2(-1);
    vec4 e = s.x >= 0 ? texelFetch(uEnhance, s, 0) : vec4(0.0);
    if (e.w > 0.0)
    {
      result.rgb = clamp(result.rgb + uEnhanceStrength * e.x * result.a, vec3(0.0), vec3(result.a));
    }
  }
  if (uConfidenceOn != 0)
  {
    vec4 c = texelFetch(uConfidence, p, 0);
    if (c.w >= 0.0)
    {
      // q: 1 seen along a stored ray, falling with the angle (0 at 45 deg) and the unseen part.
      float q = clamp(1.0 - c.y / 45.0, 0.0, 1.0) * (1.0 - c.w) * min(c.x, 1.0);
      result = 0.5 * result + 0.5 * vec4(1.0 - q, q, 0.0, 1.0);
    }
  }
  gl_FragData[0] = result;
}
