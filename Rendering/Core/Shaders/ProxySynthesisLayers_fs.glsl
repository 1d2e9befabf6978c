//PROXY::System::Dec
//=========================================================================
// Layer-based view synthesis, fragment stage. The silhouette triangles (a missing hit, or a
// depth range wider than the silhouette threshold) are not in the mesh (the mapper leaves them
// out of the index buffer), so every fragment is kept (no discard: early depth test). Writes
// the view-camera ray distance of the layer (output 0, one channel per layer through the colour
// mask; layer 0 alone writes -1, no hit, into the other channels) and the proxy pixel it came
// from (output 1) so that the Reference image can be carried along (output 1, front-most
// surface), and per layer the index j * width + i of the nearest proxy pixel (output 2, one
// channel per layer like output 0): the proxy-space normals, AO and enhancement are looked up
// there.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

uniform int uLayer;
uniform vec2 uProxySize;

in vec3 vWorld;
in vec2 vSource;

void main()
{
  vec3 v = vWorld - uVPos;
  float tv = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? dot(v, uVFwd) : length(v);
  gl_FragData[0] = uLayer == 0 ? vec4(tv, -1.0, -1.0, -1.0) : vec4(tv);
  gl_FragData[1] = vec4(vSource, tv, 1.0);
  vec2 src = clamp(floor(vSource), vec2(0.0), uProxySize - vec2(1.0));
  float index = src.y * uProxySize.x + src.x;
  gl_FragData[2] = uLayer == 0 ? vec4(index, -1.0, -1.0, -1.0) : vec4(index);
}
