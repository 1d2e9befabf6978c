//VTK::System::Dec
//=========================================================================
// Normals from depth (paper section 5), one draw per layer, in the view camera frame
// (x right, y up, z forward). The tangents come from differences of the reconstructed points
// with the neighbours; at each axis the side with the smaller depth change is taken (one-sided
// differences), so normals do not explode across silhouettes (as pycinema's ShaderPhong does).
// Output: normal (facing the viewer) in xyz, 1 in w where the layer has a hit, else 0.
//=========================================================================
//PROXY::Common::Dec
//VTK::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth; // RGBA32F: ray distance of layers 0..3 at each view pixel, -1 no hit
uniform int uLayer;

float depthAt(ivec2 p)
{
  ivec2 size = textureSize(uDepth, 0);
  if (p.x < 0 || p.y < 0 || p.x >= size.x || p.y >= size.y)
  {
    return -1.0;
  }
  return texelFetch(uDepth, p, 0)[uLayer];
}

// One-sided tangent along `axis`: the neighbour with the smaller |depth change| that has a hit.
bool tangent(ivec2 p, ivec2 axis, float t, vec3 x, out vec3 tan)
{
  float tp = depthAt(p + axis);
  float tm = depthAt(p - axis);
  bool hp = tp >= 0.0;
  bool hm = tm >= 0.0;
  if (!hp && !hm)
  {
    return false;
  }
  vec2 c = vec2(p) + vec2(0.5);
  if (hp && (!hm || abs(tp - t) <= abs(tm - t)))
  {
    tan = viewCameraPoint(c + vec2(axis), tp) - x;
  }
  else
  {
    tan = x - viewCameraPoint(c - vec2(axis), tm);
  }
  return true;
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  float t = depthAt(p);
  if (t < 0.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec3 x = viewCameraPoint(vec2(p) + vec2(0.5), t);
  vec3 tx, ty;
  bool okx = tangent(p, ivec2(1, 0), t, x, tx);
  bool oky = tangent(p, ivec2(0, 1), t, x, ty);
  vec3 n;
  if (okx && oky)
  {
    n = cross(ty, tx);
  }
  else
  {
    n = -x; // an isolated pixel: face the viewer
  }
  float len = length(n);
  n = len > 0.0 ? n / len : vec3(0.0, 0.0, -1.0);
  vec3 toEye = uVModel == 1 ? vec3(0.0, 0.0, -1.0) : -normalize(x);
  if (dot(n, toEye) < 0.0)
  {
    n = -n;
  }
  gl_FragData[0] = vec4(n, 1.0);
}
