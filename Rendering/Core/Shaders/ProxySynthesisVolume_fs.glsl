//PROXY::System::Dec
//=========================================================================
// Volumetric view synthesis (paper 4.3.1), fragment stage of the columns (see
// ProxySynthesisVolume_vs.glsl): the first point of this pixel's view ray inside the column and
// the volume bounds, exactly: the column's four side planes (through the proxy eye, or parallel
// for an orthographic proxy) bound the ray to an interval, the two distance surfaces S and
// S + uThickness (spheres about the eye, or planes) to one or two more. It is the hit where it
// is nearer than the front face the layer synthesis left there (SynthSource.z); the depth test
// keeps the nearest of the columns and the back face. It takes the Reference colour of the
// column's proxy pixel, as the ray march's hit did. Output: premultiplied RGBA.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

uniform sampler2D uSource;    // layer synthesis: xy proxy pixel, z view ray distance, w > 0 hit
uniform sampler2D uReference; // proxy Reference (premultiplied RGBA)
uniform vec2 uProxySize;
uniform vec3 uBoundsMin;
uniform vec3 uBoundsMax;
uniform float uThickness;
uniform float uNear;
uniform float uFar;
// A perspective view's eye relative to the proxy eye, in world axes and in the proxy's axes.
uniform vec3 uEyeFromProxy;
uniform vec3 uEyeInProxy;

flat in vec4 vColumn;
flat in float vNearest;
flat in vec4 vSides;

// Narrows [lo, hi] to the t where a + b t >= 0 (no branch: llvmpipe would run both sides).
void keep(float a, float b, inout float lo, inout float hi)
{
  float r = -a / b;
  lo = b > 0.0 ? max(lo, r) : lo;
  hi = b < 0.0 ? min(hi, r) : hi;
  hi = (b == 0.0 && a < 0.0) ? -1.0 : hi;
}

void main()
{
  // Behind the front face everywhere: nothing to do.
  vec4 front = texelFetch(uSource, ivec2(gl_FragCoord.xy), 0);
  if (front.w > 0.0 && front.z <= vNearest)
  {
    discard;
  }
  vec3 o, dir;
  viewRay(gl_FragCoord.xy, o, dir);
  vec3 ro = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? o - uPPos : uEyeFromProxy;
  vec3 oc = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? vec3(dot(ro, uPRight), dot(ro, uPUp), dot(ro, uPFwd)) : uEyeInProxy;
  vec3 dc = vec3(dot(dir, uPRight), dot(dir, uPUp), dot(dir, uPFwd));
  vec2 a = vSides.xy;
  vec2 b = vSides.zw;
  float s0 = vColumn.z;
  float s1 = vColumn.z + uThickness;
  float lo = 0.0;
  float hi = 1e30;
  // The part of the ray inside the column's four side planes; in0..in1 the part inside the
  // far distance surface, out0..out1 the part inside the near one (to leave out).
  float in0, in1, out0, out1;
  if (uPModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    keep(oc.x - a.x, dc.x, lo, hi);
    keep(b.x - oc.x, -dc.x, lo, hi);
    keep(oc.y - a.y, dc.y, lo, hi);
    keep(b.y - oc.y, -dc.y, lo, hi);
    in0 = lo;
    in1 = hi;
    keep(oc.z - s0, dc.z, in0, in1);
    keep(s1 - oc.z, -dc.z, in0, in1);
    out0 = 1.0;
    out1 = -1.0;
  }
  else
  {
    // a.x z <= x <= b.x z (and so z > 0), the same in y.
    keep(oc.x - a.x * oc.z, dc.x - a.x * dc.z, lo, hi);
    keep(b.x * oc.z - oc.x, b.x * dc.z - dc.x, lo, hi);
    keep(oc.y - a.y * oc.z, dc.y - a.y * dc.z, lo, hi);
    keep(b.y * oc.z - oc.y, b.y * dc.z - dc.y, lo, hi);
    // s0 <= |ro + t dir| <= s1: inside the outer sphere, outside the inner one.
    float B = dot(ro, dir);
    float C = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? dot(ro, ro) : dot(uEyeFromProxy, uEyeFromProxy);
    float outer = B * B - C + s1 * s1;
    float inner = B * B - C + s0 * s0;
    float r1 = sqrt(max(outer, 0.0));
    float r0 = sqrt(max(inner, 0.0));
    in0 = outer > 0.0 ? -B - r1 : 1.0;
    in1 = outer > 0.0 ? -B + r1 : -1.0;
    out0 = inner > 0.0 ? -B - r0 : 1.0;
    out1 = inner > 0.0 ? -B + r0 : -1.0;
  }
  if (vColumn.w < 0.0)
  {
    // The column reaches outside the volume bounds: only its part inside them, as the march.
    vec3 inv = 1.0 / dir;
    vec3 t0 = (uBoundsMin - o) * inv;
    vec3 t1 = (uBoundsMax - o) * inv;
    vec3 tlo = min(t0, t1);
    vec3 thi = max(t0, t1);
    lo = max(lo, max(max(tlo.x, tlo.y), tlo.z));
    hi = min(hi, min(thi.x, min(thi.y, thi.z)));
  }
  lo = max(lo, in0);
  hi = min(hi, in1);
  // The first point of [lo, hi] outside out0..out1.
  float first = (lo >= out0 && lo <= out1) ? out1 : lo;
  if (!(first <= hi))
  {
    discard;
  }
  // Window depth of the hit (the projection of the other view passes).
  float vz = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? first : first * dot(dir, uVFwd);
  float ndc = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? 2.0 * (vz - uNear) / (uFar - uNear) - 1.0
                           : ((uFar + uNear) - 2.0 * uFar * uNear / vz) / (uFar - uNear);
  gl_FragDepth = clamp(0.5 * ndc + 0.5, 0.0, 1.0);
  if (front.w > 0.0 && front.z <= first)
  {
    discard;
  }
  float k = vColumn.w < 0.0 ? -1.0 - vColumn.w : vColumn.w;
  float j = floor((k + 0.5) / uProxySize.x);
  gl_FragData[0] = texelFetch(uReference, ivec2(int(k - j * uProxySize.x), int(j)), 0);
}
