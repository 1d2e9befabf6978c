//VTK::System::Dec
//=========================================================================
// Layer-based view synthesis, fragment stage. Drops the fragments of silhouette triangles (a
// missing hit, or a depth range wider than uSilhouette pixel footprints; the three vertex depths
// come exactly from vDepths / vWeights, see the vertex stage). Writes the view-camera ray
// distance of the layer (output 0, one channel per layer through the colour mask; layer 0 alone
// writes -1, no hit, into the other channels) and the proxy pixel it came from (output 1) so
// that the Reference image can be carried along (output 1, front-most surface), and per layer
// the index j * width + i of the nearest proxy pixel (output 2, one channel per layer like
// output 0): the proxy-space normals, AO and enhancement are looked up there.
//=========================================================================
//PROXY::Common::Dec
//VTK::Output::Dec

uniform float uSilhouette; // largest depth slope (depth change per pixel footprint) kept
uniform int uLayer;
uniform vec2 uProxySize;

in vec3 vWorld;
in vec2 vSource;
noperspective in vec3 vDepths;
noperspective in vec3 vWeights;

void main()
{
  // A component whose barycentric weight is tiny (a fragment on the edge opposite that
  // vertex) is not recoverable in floating point; it is left out (that edge is shared with the
  // neighbouring triangle, which decides there).
  float tmin = 1e30;
  float tmax = -1e30;
  for (int k = 0; k < 3; ++k)
  {
    if (vWeights[k] > 1e-3)
    {
      float tk = vDepths[k] / vWeights[k];
      tmin = min(tmin, tk);
      tmax = max(tmax, tk);
    }
  }
  // Footprint of one pixel at depth tmin (world units).
  float footprint = uPModel == 1 ? 1.0 / uPScale : max(tmin, 1e-6) / uPScale;
  if (tmin < 0.0 || tmax - tmin > uSilhouette * footprint)
  {
    discard;
  }
  vec3 v = vWorld - uVPos;
  float tv = uVModel == 1 ? dot(v, uVFwd) : length(v);
  gl_FragData[0] = uLayer == 0 ? vec4(tv, -1.0, -1.0, -1.0) : vec4(tv);
  gl_FragData[1] = vec4(vSource, tv, 1.0);
  vec2 src = clamp(floor(vSource), vec2(0.0), uProxySize - vec2(1.0));
  float index = src.y * uProxySize.x + src.x;
  gl_FragData[2] = uLayer == 0 ? vec4(index, -1.0, -1.0, -1.0) : vec4(index);
}
