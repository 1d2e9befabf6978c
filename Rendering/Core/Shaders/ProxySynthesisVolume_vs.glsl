//PROXY::System::Dec
//=========================================================================
// Volumetric view synthesis of the Reference colouring (paper section 4.3.1), vertex stage.
// A view ray's hit is the first point, inside the volume bounds, of the proxies' front-most
// surface thickened along the proxy rays: a point hits where it lies behind the stored surface
// of its pinhole texel by at most uThickness, as in relief mapping (deeper it is behind a
// silhouette and the ray goes on, so nothing is extruded further than that behind objects).
// This is what a ray march against the pinhole map of the stored front surface finds, without
// the march: that region is a closed shell, and its first point is found by rasterizing it.
// - Its front face, where the front-most layer mesh covers a texel's square, is that mesh,
//   which the layer synthesis pass has already rasterized (SynthSource). The composite takes it
//   where nothing of the rest is nearer.
// - Everywhere else (silhouettes, steep, isolated and border pixels) the shell is a set of
//   columns, one per pinhole texel: the texel's square in the proxy's pinhole image, from the
//   stored distance S back to S + uThickness. This pass draws them: one rectangle per column
//   (four vertices), and its fragment stage intersects each pixel's view ray with the column.
// - Its back face, the mesh pushed back by uThickness (ProxySynthesisVolumeBack_*.glsl), can be
//   met first only by a ray moving towards the proxy camera and is drawn only then.
// The depth test keeps the nearest. Disocclusions take the colour of the side of the
// foreground or of the surface behind, instead of leaving holes.
// Vertex stage: projects the column's eight corners into the view and covers them with a
// rectangle aligned with the column's projected depth direction (a point's square would be
// mostly empty once the column is seen at an angle).
// aColumn (the same for the four vertices of a column, which gl_VertexID mod 4 tells apart): xy
// the texel centre in the proxy's pinhole image (pixels; for volume distortion proxies the
// undistorted position of the proxy pixel), z the surface's pinhole distance S (from the eye;
// from the camera plane for orthographic proxies), w the proxy pixel index j * w + i, or
// -1 - that index for a column that reaches outside the volume bounds.
//=========================================================================
//PROXY::Common::Dec

in vec4 aColumn;
uniform float uThickness;
uniform vec2 uViewSize;

flat out vec4 vColumn;
flat out float vNearest; // the smallest view ray distance of the column's corners
flat out vec4 vSides;    // the column's square on the proxy plane: x0, y0, x1, y1

// The proxy pinhole camera's point at pinhole pixel q and pinhole distance d.
vec3 pinholePoint(vec2 q, float d)
{
  vec2 p = (q - uPPole) / uPScale;
  if (uPModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    return uPPos + d * uPFwd + p.x * uPRight + p.y * uPUp;
  }
  return uPPos + d * normalize(uPFwd + p.x * uPRight + p.y * uPUp);
}

void main()
{
  vColumn = aColumn;
  vSides = (vec4(aColumn.xy - vec2(0.5), aColumn.xy + vec2(0.5)) - uPPole.xyxy) / uPScale;
  vec2 pix[8];
  float nearest = 1e30;
  float nearestZ = 1e30;
  for (int c = 0; c < 8; ++c)
  {
    float fc = float(c);
    vec2 corner = vec2(mod(fc, 2.0), mod(floor(fc * 0.5), 2.0)) - vec2(0.5);
    vec3 x = pinholePoint(aColumn.xy + corner, aColumn.z + (c >= 4 ? uThickness : 0.0));
    float vz;
    pix[c] = viewProject(x, vz);
    nearestZ = min(nearestZ, vz);
    nearest = min(nearest, uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? vz : length(x - uVPos));
  }
  vNearest = nearest;
  // The rectangle: along the projected depth direction of the column and across it.
  vec2 along = 0.25 * ((pix[4] + pix[5] + pix[6] + pix[7]) - (pix[0] + pix[1] + pix[2] + pix[3]));
  float len = length(along);
  vec2 u = len > 1e-4 ? along / len : vec2(1.0, 0.0);
  vec2 v = vec2(-u.y, u.x);
  vec2 lo = vec2(1e30);
  vec2 hi = vec2(-1e30);
  for (int c = 0; c < 8; ++c)
  {
    vec2 e = vec2(dot(pix[c], u), dot(pix[c], v));
    lo = min(lo, e);
    hi = max(hi, e);
  }
  // The corners' rectangle holds the column's outline (its arcs bulge by far less than this).
  lo -= vec2(0.01);
  hi += vec2(0.01);
  float id = float(gl_VertexID);
  float k = id - 4.0 * floor((id + 0.5) * 0.25); // 0..3, counter-clockwise
  vec2 e = vec2(k == 1.0 || k == 2.0 ? hi.x : lo.x, k >= 2.0 ? hi.y : lo.y);
  vec2 p = e.x * u + e.y * v;
  if (uVModel != PROXY_CAMERA_ORTHOGRAPHIC && !(nearestZ > 0.0))
  {
    // A corner behind the eye: not drawn (a limit, see the user guide).
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  gl_Position = vec4(2.0 * p / uViewSize - 1.0, 0.0, 1.0);
}
