<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="ProxyImageRepresentation" class="vtkProxyImageRepresentation"
      processes="client|dataserver|renderserver" si_class="vtkSIProxy">
      <Documentation short_help="Shows a proxy image data set and synthesizes new views from it.">
        The Proxy Image representation shows a proxy image data set (the output of the Proxy
        Images filter) in a render view. At the generating camera it shows the proxies as they
        are; when the view is rotated, zoomed or panned it synthesizes the new view from the depth
        layers alone (undistortion, eq. 3, and reprojection, eq. 4, in a vertex shader), with the
        volume nowhere in memory. Relighting, ambient occlusion and depth-aware enhancement are
        GLSL passes that run only when they are on and only when their inputs change.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkMultiBlockDataSet" />
        </DataTypeDomain>
        <Documentation>The proxy image data set, or a camera set of them (a multiblock whose blocks "View i" are proxy image data sets of one volume, the Proxy Images filter's output with CameraSet Ring or Sphere). For a set, the views nearest the camera are drawn: with depth segments (DepthSegments) and Reference colouring, their segments are merged (segment synthesis); otherwise the nearest view draws as a single proxy image.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Visibility of the representation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProxyColoring" command="SetColoring" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Layers" value="0" />
          <Entry text="Reference" value="1" />
        </EnumerationDomain>
        <Documentation>What colours the proxies. Layers: the depth layers (one per isovalue), each with its LayerColors and LayerOpacities, composited front to back. Reference: the stored volume rendering (Reference array), carried to new views by the front-most depth layer.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LayerColors" command="SetLayerColor" repeat_command="1" use_index="1"
        number_of_elements_per_command="3" set_number_command="SetNumberOfLayerColors"
        number_of_elements="0">
        <Documentation>RGB colour of each depth layer (three values per layer, in isovalue order). Layers without an entry take the display's colour map at their isovalue when the display is coloured by the proxies' array in volume scalar units (the default: it is named after the volume's array, so the map is the volume display's, the one the colour map editor edits); otherwise the generating colour map at their isovalue (field data GenerationColorTable).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LayerOpacities" command="SetLayerOpacity" repeat_command="1" use_index="1"
        number_of_elements_per_command="1" set_number_command="SetNumberOfLayerOpacities"
        number_of_elements="0">
        <Documentation>Opacity of each depth layer. Layers without an entry take the display's opacity map at their isovalue when the display is coloured by the proxies' array in volume scalar units and the colour map's opacity mapping (Enable Opacity Mapping For Surfaces) is on; otherwise they are opaque when there is a single layer and 0.5 when there are several.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Relighting" command="SetRelighting" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Relight the proxies from depth: normals from the depth gradient of the stored depth layers (computed once per proxy set, in proxy space, and carried to new views by view synthesis), Blinn-Phong with the view's lights: ParaView's light kit (key, fill, back and head lights; the view's KeyLightElevation etc.) or, with the light kit off, a headlight. Uses the display's Ambient, Diffuse, Specular and SpecularPower.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RelightReference" command="SetRelightReference" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>With Reference colouring, relighting (and ambient occlusion) also modulate the stored volume rendering. Off by default: the Reference shows as it was rendered, and relighting (on by default) lights the depth layers of the Layers colouring.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Ambient coefficient of the relighting (shared with the surface display properties).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Diffuse coefficient of the relighting (shared with the surface display properties).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular" command="SetSpecular" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Specular coefficient of the relighting (shared with the surface display properties).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower" command="SetSpecularPower" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>SpecularPower coefficient of the relighting (shared with the surface display properties).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AmbientOcclusion" command="SetAmbientOcclusion" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Proxy ambient occlusion from the depth layers.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOMethod" command="SetAOMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Anisotropic" value="0" />
          <Entry text="Unsharp Mask" value="1" />
        </EnumerationDomain>
        <Documentation>Anisotropic: the paper's eq. 5, a kernel that is the tangent disk of the surface seen in the image (shaped by the normal). Unsharp Mask: Luft et al.'s isotropic depth unsharp mask, for comparison.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AORadius" command="SetAORadius" number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the ambient occlusion kernel in world units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AOStrength" command="SetAOStrength" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Strength of the ambient occlusion (0: none, 1: full).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Enhancement" command="SetEnhancement" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Depth-aware enhancement (paper eq. 11): brighten surfaces in front of their surroundings and darken those behind, from the unsharp-masked depth.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EnhancementStrength" command="SetEnhancementStrength" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Lambda of eq. 11: how much the depth difference changes the colour.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EnhancementContrast" command="SetEnhancementContrast" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" />
        <Documentation>Gamma of eq. 11: the exponent applied to the normalised depth difference.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EnhancementRadius" command="SetEnhancementRadius" number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius in world units of the depth blur used by the enhancement.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SilhouetteThreshold" command="SetSilhouetteThreshold" number_of_elements="1" default_values="8">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Largest depth step between neighbouring proxy pixels, in pixel footprints, that view synthesis bridges; steeper steps are silhouettes and stay open.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MeshMergeTolerance" command="SetMeshMergeTolerance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>An approximation, off (0) by default. View synthesis draws each depth layer as a mesh of two triangles per 2x2 proxy pixels, and on a CPU renderer its cost is the number of triangles. Above 0, cells of up to 2^MeshMergeLevels x 2^MeshMergeLevels proxy pixels whose points all lie within this many pixel footprints of the cell's two corner triangles are drawn as those two triangles (no crack where finer cells meet them; silhouettes stay as they are). The picture is no longer the exact mesh's: Documentation/performance.md measures the error and the time (tolerance 1 with 3 levels: about a quarter of the triangles).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MeshMergeLevels" command="SetMeshMergeLevels" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="12" />
        <Documentation>The largest cell that MeshMergeTolerance merges: 2^MeshMergeLevels x 2^MeshMergeLevels proxy pixels (1: 2x2, 3: 8x8). No effect while MeshMergeTolerance is 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProxyOutput" command="SetOutput" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Color" value="0" />
          <Entry text="Encoded Depth" value="1" />
        </EnumerationDomain>
        <Documentation>Color: the normal display. Encoded Depth: the front-most synthesized depth, 24-bit encoded in RGB over DepthEncodingRange (0 = no hit), for tests and measurements.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DepthEncodingRange" command="SetDepthEncodingRange" number_of_elements="2" default_values="0 1">
        
        <Documentation>Depth range mapped by the Encoded Depth output.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VolumeSynthesis" command="SetVolumeSynthesis" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Volumetric view synthesis of the Reference colouring (paper section 4.3.1): each ray of a rotated view takes the Reference colour of the first point where it lies behind the proxies' front surface (undistorted by the stored Distortion) by at most a thickness, as a ray march against that surface would, so disocclusions take the colour of the side of the foreground or of the surface behind instead of leaving holes. Found exactly by rasterizing that thickened surface (no march). Off: the Reference colour rides on the front depth layer mesh alone.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeSteps" command="SetVolumeSteps" number_of_elements="1" default_values="96">
        <IntRangeDomain name="range" min="8" max="1024" />
        <Documentation>Sets the thickness of the front surface for volume synthesis: three steps of a march of this many steps across the volume bounds' diagonal (3 diagonal / VolumeSteps). A ray that passes deeper behind the stored surface is behind a silhouette and goes on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShowConfidence" command="SetShowConfidence" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Draws the confidence map over the view, half opaque: green where the matter along the pixel's ray was seen by a stored view along a nearby ray, through yellow to red where the nearest stored ray is 45 degrees or more away or no stored view had the matter in its frame. Per pixel it holds the number of views that saw the matter, the angle to the nearest stored ray, the spread of the matter's depth and the unseen fraction of the ray. Proxies with depth segments only (a single proxy image or a camera set); computed only while shown (its own pass).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SegmentSteps" command="SetSegmentSteps" number_of_elements="1" default_values="64">
        <IntRangeDomain name="range" min="8" max="4096" />
        <Documentation>Segment synthesis (depth segments, Reference colouring): steps of the view ray's march across the volume bounds' diagonal. Each step integrates exactly what the stored views' rays hold between its ends (their optical depths averaged across the views that saw it), so at a stored camera any number of steps gives the stored image, and turned views lose little with few steps. The accuracy/time knob of the merged synthesis together with SegmentReduction (measured on MNI152 with a 12-view ring: Documentation/performance.md).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SegmentReduction" command="SetSegmentReduction" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>Segment synthesis: march one ray per f x f block of pixels (1: one per pixel), and upsample that image bilinearly to the view. The march's time falls with the square of f; edges blur over f pixels (measured on MNI152 with a 12-view ring: Documentation/performance.md).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InteractiveSegmentSteps" command="SetInteractiveSegmentSteps" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="8" max="4096" />
        <Documentation>SegmentSteps while the camera moves (ParaView's interactive renders); the still render after the move uses SegmentSteps. On MNI152 with a 12-view ring 16 steps keep 38-42 dB at 7.5-15 degrees from a view.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InteractiveSegmentReduction" command="SetInteractiveSegmentReduction" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>SegmentReduction while the camera moves; the still render after the move uses SegmentReduction. With 16 steps, 4 gave 37-48 dB at 8x the speed of ParaView's volume rendering on a CPU renderer, 8 gave 34-39 dB at 13-14x (Documentation/performance.md).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastSegmentSteps" command="GetLastSegmentSteps" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>The march steps of the last frame (SegmentSteps, or InteractiveSegmentSteps in an interactive render).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastSegmentReduction" command="GetLastSegmentReduction" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>The march's reduction of the last frame (SegmentReduction, or InteractiveSegmentReduction in an interactive render).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxMergedViews" command="SetMaxMergedViews" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="4" />
        <Documentation>Camera sets with depth segments: at most this many views nearest the camera are merged. Fewer are merged where the nearest views cover the view: a further view joins only while its angular weight 1 / (angle^2 + 0.5^2) is at least a tenth of the weights taken (one view at a stored camera, two halfway between two ring views).</Documentation>
      </IntVectorProperty>
      <ProxyProperty name="ScalarOpacityFunction" command="SetScalarOpacityFunction">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>The display's opacity map (shared with the volume representation, the one ParaView's colour/opacity editor edits). When the proxies carry a colour model (Color Model filter) and this map differs from the generating one, the Reference colouring shows the volume rendering predicted under it (paper section 6.3).</Documentation>
      </ProxyProperty>
      <ProxyProperty name="LookupTable" command="SetLookupTable" skip_dependency="1">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables" />
        </ProxyGroupDomain>
        <Documentation>The display's colour map (shared with the surface display; ParaView sets it when the display is coloured by an array). When the display is coloured by the proxies' array in the volume's scalar units (named after the volume's array, field data ScalarArrayName), this is the volume display's colour map, and it gives the default colour of each depth layer at its isovalue.</Documentation>
      </ProxyProperty>
      <StringVectorProperty name="ColorArrayName" command="SetInputArrayToProcess"
        element_types="0 0 0 0 2" number_of_elements="5">
        <RepresentedArrayListDomain name="array_list" input_domain_name="input_array_any">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </RepresentedArrayListDomain>
        <Documentation>The array the display is coloured by (shared with the surface display). The proxies' array named after the volume's scalars is their active scalars, so a new display is coloured by it and shares the volume's colour and opacity maps.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ColorPrediction" command="SetColorPrediction" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Predict the Reference colouring under the display's opacity map from the colour model (when the proxies carry one and the map differs from the generating one). Off: the stored Reference.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PredictionPassRuns" command="GetPredictionPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the colour prediction pass ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PredictionActive" command="GetPredictionActive" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>1 when the last frame showed a predicted colouring.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PredictionMaxDifference" command="GetPredictionMaxDifference" information_only="1" default_values="-1">
        <SimpleDoubleInformationHelper />
        <Documentation>Tests: largest difference between the GLSL prediction target and the C++ prediction on the same inputs, from the last CheckRenderTargets frame (-1: none).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PredictionMismatches" command="GetPredictionMismatches" information_only="1" default_values="-1">
        <SimpleIntInformationHelper />
        <Documentation>Tests: values of the GLSL prediction more than 1e-3 from the C++ prediction, last CheckRenderTargets frame (-1: none).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeSynthesisPassRuns" command="GetVolumeSynthesisPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the volume synthesis pass ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SegmentSynthesisPassRuns" command="GetSegmentSynthesisPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the segment synthesis pass ran (depth segments merged for a turned view).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConfidencePassRuns" command="GetConfidencePassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the confidence map was computed (only while ShowConfidence is on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SetLayersPassRuns" command="GetSetLayersPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the set-layers pass ran (a camera set in Layers colouring: the other chosen views fill the layers the nearest view did not see).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastNumberOfChosenViews" command="GetLastNumberOfChosenViews" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>How many views the last frame drew from (1 for a single proxy image).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastNearestView" command="GetLastNearestView" information_only="1" default_values="-1">
        <SimpleIntInformationHelper />
        <Documentation>The block index of the view nearest the last frame's camera (0 for a single proxy image).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SynthesisPassRuns" command="GetSynthesisPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the view synthesis pass ran since the counters were reset.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalsPassRuns" command="GetNormalsPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the normals-from-depth pass ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AmbientOcclusionPassRuns" command="GetAmbientOcclusionPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the ambient occlusion pass ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LightingPassRuns" command="GetLightingPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the lighting pass ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EnhancementPassRuns" command="GetEnhancementPassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the enhancement pass ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CompositePassRuns" command="GetCompositePassRuns" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Times the final composite ran.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PassesRun" command="GetPassesRun" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Passes run in all since the counters were reset.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadersCompiled" command="GetShadersCompiled" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Shader programs compiled since the counters were reset.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastFramePasses" command="GetLastFramePasses" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>Passes run in the last frame, bit i for pass i (0 synthesis, 1 normals, 2 ambient occlusion, 3 lighting, 4 enhancement, 5 composite, 6 volume synthesis, 7 colour prediction).</Documentation>
      </IntVectorProperty>
      <Property name="ResetPassCounters" command="ResetPassCounters" panel_widget="command_button">
        <Documentation>Reset the pass counters.</Documentation>
      </Property>
      <DoubleVectorProperty name="RotationErrorThreshold" command="SetRotationErrorThreshold" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Radiality histogram (paper Fig. 6 b-d): the predicted error (fraction of pixels whose surface turns past grazing) above which a rotated view shows a warning. WarningAngle is the smallest rotation that predicts more.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadialityHistogram" command="GetRadialityHistogram" information_only="1" number_of_elements="18" default_values="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>Fractions of the front-layer pixels by the angle between surface normal and proxy ray, 18 bins of 5 degrees (90 = grazing or silhouette).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WarningAngle" command="GetWarningAngle" information_only="1" default_values="180">
        <SimpleDoubleInformationHelper />
        <Documentation>The rotation (degrees) past which these proxies predict a large error (180: never).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewRotation" command="GetViewRotation" information_only="1" default_values="0">
        <SimpleDoubleInformationHelper />
        <Documentation>Angle (degrees) between the view direction and the generating camera's, last frame.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RotationWarningShown" command="GetRotationWarningShown" information_only="1" default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>1 when the last frame showed the rotation warning.</Documentation>
      </IntVectorProperty>
      <Property name="CheckRenderTargets" command="CheckRenderTargets" panel_visibility="never">
        <Documentation>Tests (a command, InvokeCommand): the next frame reads back its float render targets and counts NaN/Inf values (NonFiniteTargetValues); each check done bumps TargetChecks.</Documentation>
      </Property>
      <IntVectorProperty name="TargetChecks" command="GetTargetChecks" information_only="1" default_values="0" panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>Tests: render-target checks done so far (a fresh NonFiniteTargetValues comes with a new count).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NonFiniteTargetValues" command="GetNonFiniteTargetValues" information_only="1" default_values="-1">
        <SimpleIntInformationHelper />
        <Documentation>NaN or infinite values found in the float render targets by the last check (-1: none done).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TimePasses" command="SetTimePasses" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Profiling: time each pass between two glFinish calls (serialises the frame; leave off except to profile). The times are in PassTimes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PassTimes" command="GetPassTimes" information_only="1" number_of_elements="11" default_values="0 0 0 0 0 0 0 0 0 0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>Milliseconds of each pass in the last frame with TimePasses on (synthesis, normals, ambient occlusion, lighting, enhancement, composite, volume synthesis, colour prediction, segment synthesis, confidence, set layers: the stable pass indices; 0 where a pass did not run).</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="ProxyImageRepresentation" text="Proxy Image" />
      <SubProxy>
        <Proxy name="ProxyImageRepresentation" proxygroup="representations"
          proxyname="ProxyImageRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <!-- The opacity map only: the volume display's ScalarOpacityFunction, the one the
             colour/opacity editor edits (colour prediction). -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Ambient" />
          <Exception name="Diffuse" />
          <Exception name="Specular" />
          <Exception name="SpecularPower" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Proxy Image">
            <Property name="ProxyColoring" />
            <Property name="LayerColors" />
            <Property name="LayerOpacities" />
            <Property name="Relighting" />
            <Property name="RelightReference" />
            <Property name="AmbientOcclusion" />
            <Property name="AOMethod" />
            <Property name="AORadius" />
            <Property name="AOStrength" />
            <Property name="Enhancement" />
            <Property name="EnhancementStrength" />
            <Property name="EnhancementContrast" />
            <Property name="EnhancementRadius" />
            <Property name="SilhouetteThreshold" />
            <Property name="MeshMergeTolerance" />
            <Property name="MeshMergeLevels" />
            <Property name="VolumeSynthesis" />
            <Property name="VolumeSteps" />
            <Property name="ColorPrediction" />
            <Property name="RotationErrorThreshold" />
            <Property name="ShowConfidence" />
            <Property name="SegmentSteps" />
            <Property name="SegmentReduction" />
            <Property name="InteractiveSegmentSteps" />
            <Property name="InteractiveSegmentReduction" />
            <Property name="MaxMergedViews" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Proxy Image" />
            </Hints>
          </PropertyGroup>
          <!-- Test hooks, pass counters and profiling: scripts and tests read them; the panel
               never shows them. -->
          <PropertyGroup label="Proxy Image Diagnostics">
            <Property name="ProxyOutput" panel_visibility="never" />
            <Property name="DepthEncodingRange" panel_visibility="never" />
            <Property name="SynthesisPassRuns" panel_visibility="never" />
            <Property name="NormalsPassRuns" panel_visibility="never" />
            <Property name="AmbientOcclusionPassRuns" panel_visibility="never" />
            <Property name="LightingPassRuns" panel_visibility="never" />
            <Property name="EnhancementPassRuns" panel_visibility="never" />
            <Property name="CompositePassRuns" panel_visibility="never" />
            <Property name="VolumeSynthesisPassRuns" panel_visibility="never" />
            <Property name="PredictionPassRuns" panel_visibility="never" />
            <Property name="SegmentSynthesisPassRuns" panel_visibility="never" />
            <Property name="ConfidencePassRuns" panel_visibility="never" />
            <Property name="SetLayersPassRuns" panel_visibility="never" />
            <Property name="LastNumberOfChosenViews" panel_visibility="never" />
            <Property name="LastSegmentSteps" panel_visibility="never" />
            <Property name="LastSegmentReduction" panel_visibility="never" />
            <Property name="LastNearestView" panel_visibility="never" />
            <Property name="PassesRun" panel_visibility="never" />
            <Property name="ShadersCompiled" panel_visibility="never" />
            <Property name="LastFramePasses" panel_visibility="never" />
            <Property name="ResetPassCounters" panel_visibility="never" />
            <Property name="PredictionActive" panel_visibility="never" />
            <Property name="PredictionMaxDifference" panel_visibility="never" />
            <Property name="PredictionMismatches" panel_visibility="never" />
            <Property name="CheckRenderTargets" panel_visibility="never" />
            <Property name="NonFiniteTargetValues" panel_visibility="never" />
            <Property name="TargetChecks" panel_visibility="never" />
            <Property name="TimePasses" panel_visibility="never" />
            <Property name="PassTimes" panel_visibility="never" />
            <Property name="RadialityHistogram" panel_visibility="never" />
            <Property name="WarningAngle" panel_visibility="never" />
            <Property name="ViewRotation" panel_visibility="never" />
            <Property name="RotationWarningShown" panel_visibility="never" />
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
