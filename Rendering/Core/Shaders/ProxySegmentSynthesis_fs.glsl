//PROXY::System::Dec
//=========================================================================
// Segment synthesis: the view's volume rendering rebuilt from the depth segments of up to four
// stored views (one proxy image, or the nearest views of a camera set), merged per sample.
//
// Each view's segments define, along its own rays, a piecewise-constant medium: segment k of a
// pixel spans [near - pad, far + pad] with optical depth tau = -ln(1 - a_k) spread evenly over
// it, and emission rgb_k / a_k (the segment's premultiplied colour composited alone). The view
// ray is marched through the volume bounds in uSteps steps over the bounds' diagonal; at each
// sample x every view that has x in its frame gives its extinction and emission at x (bilinear
// over the four source pixels about x's projection, each at x's distance along its ray), with
// the weight
//   w_v = (T_v(x) + 1e-4) (1 - 0.95 D_v(x)) / (angle_v^2 + a0^2)
// where T_v(x) is the view's transmittance from its eye to x (what it saw of x), D_v(x) how much
// those four pixels disagree about matter at x (a silhouette of that view), and angle_v the
// angle between the view ray and the source ray through x. The views' extinctions are averaged
// with these weights (their optical depths averaged, so matter seen by two views is not counted
// twice; for two equal weights this is the 1 - (1 - a)^(1/2) split of each view's runs), the
// emission is extinction-weighted, and the samples are composited front to back. Samples in the
// cells of a conservative occupancy grid of the views' segments (SegmentOccupancy.h) that hold
// no segment are skipped.
//
// PROXY_CONFIDENCE 0 writes the premultiplied RGBA (gl_FragData[0]);
// PROXY_CONFIDENCE 1 writes the confidence map instead (gl_FragData[0]):
//   x: the views that saw the ray's matter squarely (with a transmittance over 0.1 from their eye,
//      each counted 1 - D_v: a view at its own silhouette there counts less; the opacity-
//      weighted mean count; for a ray that meets no matter, the mean over its samples),
//   y: the angle (degrees) to the nearest stored ray through that matter (weighted as x),
//   z: the spread (standard deviation) of the matter's depth along the view ray,
//   w: the part of what the view ray sees (weighted by its own transmittance) that no stored view
//      saw: 1 - the best view's transmittance to the point, 1 outside every frame (-1: the ray
//      misses the bounds).
//=========================================================================
//PROXY::Output::Dec
//PROXY::Common::Dec

in vec2 texCoord;

#ifndef PROXY_CONFIDENCE
#define PROXY_CONFIDENCE 0
#endif

uniform vec2 uViewSize;
uniform vec3 uBoundsMin;
uniform vec3 uBoundsMax;
uniform float uNear;
uniform float uFar;
uniform int uSteps;
uniform float uFloorAngle; // a0, radians
uniform int uNumViews;     // 1..4

// The stored views: camera, size, slots, padding of each segment's extent.
uniform int uSModel[4];
uniform vec3 uSPos[4];
uniform vec3 uSRight[4];
uniform vec3 uSUp[4];
uniform vec3 uSFwd[4];
uniform float uSScale[4];
uniform vec2 uSPole[4];
uniform vec2 uSSize[4];
uniform int uSSlots[4];
uniform float uSPad[4];

// Per view: slot k's colour at depth k (RGBA), slot pairs' (near, far, near, far) at depth k/2,
// and (count, first near, last far, transmittance after the last segment) per pixel.
uniform sampler3D uColor0;
uniform sampler3D uColor1;
uniform sampler3D uColor2;
uniform sampler3D uColor3;
uniform sampler3D uDepths0;
uniform sampler3D uDepths1;
uniform sampler3D uDepths2;
uniform sampler3D uDepths3;
uniform sampler2D uInfo0;
uniform sampler2D uInfo1;
uniform sampler2D uInfo2;
uniform sampler2D uInfo3;
// Empty-space skipping: 1 in the cells of the bounds where some chosen view's segment may lie.
uniform sampler3D uOccupancy;

struct ViewSample
{
  float Sigma;  // extinction per unit length
  vec3 Emit;    // emission colour
  float Weight; // w_v (0: the view did not have x in its frame)
  float Angle;  // radians
  float Vis;    // T_v(x): the view's transmittance from its eye to x
  float Square; // 1 - D_v(x): 1 where the view's four pixels agree about matter at x
};

// The medium of source pixel ip of view v at ray distance d: extinction, emission colour, and
// the view's transmittance from its eye to d (what it saw of that point).
void lookupPixel(sampler3D colors, sampler3D depths, sampler2D info, int v, ivec2 ip, float d,
  out float sigma, out vec3 emit, out float vis)
{
  sigma = 0.0;
  emit = vec3(0.0);
  vis = 1.0;
  vec4 pix = texelFetch(info, ip, 0);
  float pad = uSPad[v];
  if (pix.x < 0.5 || d < pix.y - pad)
  {
    return; // in front of the first segment (or none): seen, empty
  }
  if (d > pix.z + pad)
  {
    vis = pix.w; // behind the last segment: empty, seen through all of them
    return;
  }
  int count = int(pix.x + 0.5);
  for (int k = 0; k < 64; ++k)
  {
    if (k >= count)
    {
      break;
    }
    vec4 nf = texelFetch(depths, ivec3(ip, k / 2), 0);
    vec2 e = (k & 1) == 0 ? nf.xy : nf.zw;
    float lo = e.x - pad, hi = e.y + pad;
    if (d < lo)
    {
      break; // in the gap before slot k
    }
    vec4 c = texelFetch(colors, ivec3(ip, k), 0);
    float a = clamp(c.a, 0.0, 1.0 - 1e-6);
    if (d <= hi)
    {
      float len = max(hi - lo, 1e-6 * max(1.0, abs(hi)));
      sigma = -log(1.0 - a) / len;
      emit = a > 1e-8 ? c.rgb / a : vec3(0.0);
      vis *= exp(-sigma * (d - lo));
      return;
    }
    vis *= 1.0 - a;
  }
}

// View v's medium at x, for the view ray direction `dir`: bilinear over the four source pixels
// about x's projection (each looked up at x's distance along its ray). Where those pixels
// disagree (some in matter, some empty: x is within a pixel of a silhouette of this view, whose
// rays may graze the surface there for a long way), the view's weight falls to a twentieth, so
// a view that sees the point squarely decides.
ViewSample sampleView(sampler3D colors, sampler3D depths, sampler2D info, int v, vec3 x, vec3 dir)
{
  ViewSample s = ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
  vec3 rel = x - uSPos[v];
  float z = dot(rel, uSFwd[v]);
  vec2 lateral = vec2(dot(rel, uSRight[v]), dot(rel, uSUp[v]));
  vec2 px;
  float d;
  vec3 sdir;
  if (uSModel[v] == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    px = lateral * uSScale[v] + uSPole[v];
    d = z;
    sdir = uSFwd[v];
  }
  else
  {
    if (z <= 0.0)
    {
      return s;
    }
    px = lateral / z * uSScale[v] + uSPole[v];
    d = length(rel);
    sdir = rel / max(d, 1e-30);
  }
  if (px.x < 0.0 || px.y < 0.0 || px.x >= uSSize[v].x || px.y >= uSSize[v].y)
  {
    return s;
  }
  // The four pixel centres about px (clamped to the image) and the bilinear weights.
  vec2 g = px - 0.5;
  vec2 f = fract(g);
  ivec2 base = ivec2(floor(g));
  ivec2 hiPix = ivec2(uSSize[v]) - 1;
  float sig[4];
  vec3 em[4];
  float vi[4];
  float lo = 1e30, hi = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 ip = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), hiPix);
    lookupPixel(colors, depths, info, v, ip, d, sig[k], em[k], vi[k]);
    lo = min(lo, sig[k]);
    hi = max(hi, sig[k]);
  }
  float w[4] = float[4]((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  float vis = 0.0;
  vec3 we = vec3(0.0);
  for (int k = 0; k < 4; ++k)
  {
    s.Sigma += w[k] * sig[k];
    we += w[k] * sig[k] * em[k];
    vis += w[k] * vi[k];
  }
  s.Emit = s.Sigma > 0.0 ? we / s.Sigma : vec3(0.0);
  s.Vis = vis;
  float disagreement = hi > 0.0 ? (hi - lo) / hi : 0.0;
  s.Square = 1.0 - disagreement;
  float cosang = clamp(dot(sdir, dir), -1.0, 1.0);
  s.Angle = acos(cosang);
  s.Weight = (vis + 1e-4) * (1.0 - 0.95 * disagreement) /
    (s.Angle * s.Angle + uFloorAngle * uFloorAngle);
  return s;
}

// The view ray's [t0, t1] inside the bounds (and the clipping range); false when it misses.
bool clipRay(vec3 o, vec3 dir, out float t0, out float t1)
{
  vec3 inv = 1.0 / dir;
  vec3 ta = (uBoundsMin - o) * inv, tb = (uBoundsMax - o) * inv;
  vec3 lo = min(ta, tb), hi = max(ta, tb);
  t0 = max(max(lo.x, lo.y), max(lo.z, 0.0));
  t1 = min(min(hi.x, hi.y), hi.z);
  if (uVModel != PROXY_CAMERA_ORTHOGRAPHIC)
  {
    // The clipping range is along the view direction.
    float c = max(dot(dir, uVFwd), 1e-6);
    t0 = max(t0, uNear / c);
    t1 = min(t1, uFar / c);
  }
  return t1 > t0;
}

void main()
{
  vec2 px = texCoord * uViewSize;
  vec3 o, dir;
  viewRay(px, o, dir);
  float t0, t1;
  if (!clipRay(o, dir, t0, t1))
  {
    gl_FragData[0] = PROXY_CONFIDENCE == 1 ? vec4(0.0, 0.0, 0.0, -1.0) : vec4(0.0);
    return;
  }
  float h = length(uBoundsMax - uBoundsMin) / float(uSteps);
  int n = int(ceil((t1 - t0) / h));
  float transmit = 1.0;
  vec3 rgb = vec3(0.0);
  // Confidence moments (opacity-weighted).
  float wSum = 0.0, wViews = 0.0, wAngle = 0.0, wT = 0.0, wT2 = 0.0;
  // ... and over the seen samples (rays through empty space have no opacity to weigh by).
  float sViews = 0.0, sAngle = 0.0;
  // What the view sees (its own transmittance) of points no stored view saw well: 1 - the best
  // view's transmittance to the point (0 outside every frame).
  float unseenSum = 0.0, visibleSum = 0.0;
  int unseen = 0;
  for (int i = 0; i < n; ++i)
  {
    float ta = t0 + float(i) * h;
    float len = min(h, t1 - ta);
    float t = ta + 0.5 * len;
    vec3 x = o + t * dir;
#if PROXY_CONFIDENCE == 0
    // No view has matter in this cell: nothing to sample (the confidence map samples it all).
    if (texture(uOccupancy, (x - uBoundsMin) / (uBoundsMax - uBoundsMin)).r < 0.5)
    {
      continue;
    }
#endif
    ViewSample s[4];
    s[0] = sampleView(uColor0, uDepths0, uInfo0, 0, x, dir);
    s[1] = uNumViews > 1 ? sampleView(uColor1, uDepths1, uInfo1, 1, x, dir) : ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    s[2] = uNumViews > 2 ? sampleView(uColor2, uDepths2, uInfo2, 2, x, dir) : ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    s[3] = uNumViews > 3 ? sampleView(uColor3, uDepths3, uInfo3, 3, x, dir) : ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    float w = 0.0, ws = 0.0, seen = 0.0, nearest = 10.0, best = 0.0;
    vec3 we = vec3(0.0);
    for (int v = 0; v < 4; ++v)
    {
      w += s[v].Weight;
      ws += s[v].Weight * s[v].Sigma;
      we += s[v].Weight * s[v].Sigma * s[v].Emit;
      if (s[v].Weight > 0.0)
      {
        seen += s[v].Vis > 0.1 ? s[v].Square : 0.0;
        nearest = min(nearest, s[v].Angle);
        best = max(best, s[v].Vis);
      }
    }
    unseenSum += transmit * (1.0 - best);
    visibleSum += transmit;
    if (w <= 0.0)
    {
      ++unseen;
      continue;
    }
    sViews += seen;
    sAngle += nearest;
    float sigma = ws / w;
    float alpha = 1.0 - exp(-sigma * len);
    vec3 emit = ws > 0.0 ? we / ws : vec3(0.0);
    float contrib = transmit * alpha;
    rgb += contrib * emit;
    wSum += contrib;
    wViews += contrib * seen;
    wAngle += contrib * nearest;
    wT += contrib * t;
    wT2 += contrib * t * t;
    transmit *= 1.0 - alpha;
    if (transmit < 1e-5 && PROXY_CONFIDENCE == 0)
    {
      break;
    }
  }
#if PROXY_CONFIDENCE == 1
  int seenSamples = n - unseen;
  bool matter = wSum > 1e-4;
  float views = matter ? wViews / wSum : (seenSamples > 0 ? sViews / float(seenSamples) : 0.0);
  float angle = degrees(matter ? wAngle / wSum : (seenSamples > 0 ? sAngle / float(seenSamples) : 0.0));
  float meanT = wSum > 0.0 ? wT / wSum : 0.0;
  float spread = wSum > 0.0 ? sqrt(max(wT2 / wSum - meanT * meanT, 0.0)) : 0.0;
  gl_FragData[0] = vec4(views, angle, spread, visibleSum > 0.0 ? unseenSum / visibleSum : 0.0);
#else
  gl_FragData[0] = vec4(rgb, 1.0 - transmit);
#endif
}
