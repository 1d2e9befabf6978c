//VTK::System::Dec
//=========================================================================
// Layer-based view synthesis, fragment stage. Writes the view-camera ray distance of the layer
// (output 0, one channel per layer through the colour mask) and, for the front mesh, the proxy
// pixel it came from (output 1) so that the Reference image can be carried along.
//=========================================================================
//PROXY::Common::Dec
//VTK::Output::Dec

in vec3 vWorld;
in vec2 vSource;

void main()
{
  vec3 v = vWorld - uVPos;
  float t = uVModel == 1 ? dot(v, uVFwd) : length(v);
  gl_FragData[0] = vec4(t);
  gl_FragData[1] = vec4(vSource, t, 1.0);
}
