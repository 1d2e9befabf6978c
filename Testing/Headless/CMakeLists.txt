# Tests of the headless renderer proxyimages-render, run without Xvfb and with DISPLAY unset
# (RunHeadless.cmake): the command line, errors, an orbit, EXR output, colour prediction and
# the benchmark table. Until the pass library lands (the STUB renderer), pixels are not checked.
if (NOT TARGET proxyimages-render)
  return()
endif ()

# The pass library on its own EGL context (no ParaView, no X server): pass counts, a shader that
# does not compile, the caller's GL state, released and abandoned resources.
add_executable(TestRenderingEGL TestRenderingEGL.cxx)
target_link_libraries(TestRenderingEGL PRIVATE ProxyImagesEglContext ProxyImagesRendering)
add_test(NAME headless.TestRenderingEGL
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY $<TARGET_FILE:TestRenderingEGL>)
set_tests_properties(headless.TestRenderingEGL PROPERTIES TIMEOUT 300)

add_executable(MakeHeadlessBundles MakeHeadlessBundles.cxx)
target_link_libraries(MakeHeadlessBundles PRIVATE ProxyImages::Filters ProxyImages::IO
  ProxyImages::Model VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::RenderingCore)

set(dir "${PROXYIMAGES_TEST_OUTPUT}/headless")
file(MAKE_DIRECTORY "${dir}")
add_test(NAME headless.MakeBundles COMMAND MakeHeadlessBundles "${dir}")
set_tests_properties(headless.MakeBundles PROPERTIES FIXTURES_SETUP HeadlessBundles TIMEOUT 300)

# proxyimages_headless_test(NAME RC <0|nonzero> ARGS a b ... [STDOUT re] [STDERR re]
#                           [FILES path=WxH ...] [ABSENT path ...] [ENV NAME=VALUE ...] [NO_BUNDLES])
function (proxyimages_headless_test name)
  cmake_parse_arguments(T "NO_BUNDLES" "RC;STDOUT;STDERR" "ARGS;FILES;ABSENT;ENV" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  string(REPLACE ";" "|" files "${T_FILES}")
  string(REPLACE ";" "|" absent "${T_ABSENT}")
  string(REPLACE ";" "|" env "${T_ENV}")
  set(defs -DEXE=$<TARGET_FILE:proxyimages-render> "-DARGS=${args}" -DEXPECT_RC=${T_RC}
    "-DFILES=${files}" "-DABSENT=${absent}" "-DENV=${env}")
  if (DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT_RE=${T_STDOUT}")
  endif ()
  if (DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR_RE=${T_STDERR}")
  endif ()
  add_test(NAME headless.${name}
    COMMAND "${CMAKE_COMMAND}" ${defs} -P "${CMAKE_CURRENT_SOURCE_DIR}/RunHeadless.cmake")
  set_tests_properties(headless.${name} PROPERTIES TIMEOUT 300)
  if (NOT T_NO_BUNDLES)
    set_tests_properties(headless.${name} PROPERTIES FIXTURES_REQUIRED HeadlessBundles)
  endif ()
endfunction ()

# The command line.
proxyimages_headless_test(Help NO_BUNDLES RC 0 ARGS --help
  STDOUT "Usage: proxyimages-render BUNDLE.pxi.exr -o OUT.png.*--orbit N.*--bench")
proxyimages_headless_test(Version NO_BUNDLES RC 0 ARGS --version
  STDOUT "proxyimages-render [0-9.]+ \\(ProxyImages, ParaView 5\\.11")
proxyimages_headless_test(UnknownOption NO_BUNDLES RC nonzero ARGS x.pxi.exr -o x.png --frobnicate
  STDERR "error: unknown option '--frobnicate'")
proxyimages_headless_test(MalformedSize NO_BUNDLES RC nonzero ARGS x.pxi.exr -o x.png --size 12by3
  STDERR "error: malformed value '12by3' for --size")
proxyimages_headless_test(MalformedVector NO_BUNDLES RC nonzero
  ARGS x.pxi.exr -o x.png --position 1,2
  STDERR "error: malformed value '1,2' for --position")
proxyimages_headless_test(MalformedMergeLevels NO_BUNDLES RC nonzero
  ARGS x.pxi.exr -o x.png --mesh-merge-levels 13
  STDERR "error: malformed value '13' for --mesh-merge-levels")
proxyimages_headless_test(NegativeMergeTolerance NO_BUNDLES RC nonzero
  ARGS x.pxi.exr -o x.png --mesh-merge-tolerance -1
  STDERR "error: malformed value '-1' for --mesh-merge-tolerance")
proxyimages_headless_test(MissingValue NO_BUNDLES RC nonzero ARGS x.pxi.exr -o x.png --azimuth
  STDERR "error: option --azimuth needs a value")
proxyimages_headless_test(NoBundle NO_BUNDLES RC nonzero ARGS -o x.png
  STDERR "error: no bundle given")
proxyimages_headless_test(NoOutput RC nonzero ARGS "${dir}/perspective.pxi.exr"
  STDERR "error: no output given")
proxyimages_headless_test(BadOutputFormat RC nonzero
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/x.jpg"
  STDERR "error: the output must end in .png or .exr")

# Bad bundles: the reader's message.
proxyimages_headless_test(MissingFile NO_BUNDLES RC nonzero
  ARGS "${dir}/no-such-bundle.pxi.exr" -o "${dir}/x.png"
  STDERR "error: no such file: .*no-such-bundle.pxi.exr" ABSENT "${dir}/x.png")
proxyimages_headless_test(NotABundle RC nonzero
  ARGS "${dir}/notabundle.pxi.exr" -o "${dir}/notabundle.png"
  STDERR "error: cannot read the bundle .*notabundle.pxi.exr: [^\n]+" ABSENT "${dir}/notabundle.png")
proxyimages_headless_test(TruncatedBundle RC nonzero
  ARGS "${dir}/truncated.pxi.exr" -o "${dir}/truncated.png"
  STDERR "error: cannot read the bundle .*truncated.pxi.exr: [^\n]+" ABSENT "${dir}/truncated.png")
proxyimages_headless_test(UnwritableOutput RC nonzero
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/no-such-dir/out.png"
  STDERR "error: cannot write .*out.png: no directory")
proxyimages_headless_test(NoSuchDevice RC nonzero
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/nodevice.png" --device 99
  STDERR "error: no EGL device 99")
proxyimages_headless_test(UnwritableFile RC nonzero
  ARGS "${dir}/perspective.pxi.exr" -o /proc/proxyimages-headless-test.png
  STDERR "error: cannot write /proc/proxyimages-headless-test.png")
# No 3.3 core context: Mesa told to offer OpenGL 3.1 at most (other drivers ignore the variable,
# so the test only runs where Mesa is the EGL vendor).
if (EXISTS "/usr/share/glvnd/egl_vendor.d/50_mesa.json")
  proxyimages_headless_test(NoCoreContext RC nonzero
    ARGS "${dir}/perspective.pxi.exr" -o "${dir}/nocore.png" ENV MESA_GL_VERSION_OVERRIDE=3.1
    STDERR "error: no EGL display gives an OpenGL 3.3 core context \\(device 0: "
    ABSENT "${dir}/nocore.png")
  proxyimages_headless_test(SurfacelessMesa RC 0
    ARGS "${dir}/perspective.pxi.exr" -o "${dir}/surfaceless.png" --egl-platform surfaceless
    STDERR "\\(surfaceless Mesa\\)" FILES "${dir}/surfaceless.png=48x40")
endif ()

# Rendering (no X server).
proxyimages_headless_test(SingleFrame RC 0
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/single.png" --azimuth 10 --elevation 5 --zoom 1.2
  STDERR "wrote .*single.png \\(48x40" FILES "${dir}/single.png=48x40")
proxyimages_headless_test(Orbit4 RC 0
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/orbit.png" --orbit 4
  STDERR "frame 1/4.*frame 2/4.*frame 3/4.*frame 4/4"
  FILES "${dir}/orbit_000.png=48x40" "${dir}/orbit_001.png=48x40" "${dir}/orbit_002.png=48x40"
    "${dir}/orbit_003.png=48x40"
  ABSENT "${dir}/orbit.png" "${dir}/orbit_004.png")
proxyimages_headless_test(OrbitSizedOrthographic RC 0
  ARGS "${dir}/orthographic.pxi.exr" -o "${dir}/ortho.png" --orbit 4 --size 64x32
    --coloring reference --volume-synthesis off
  FILES "${dir}/ortho_000.png=64x32" "${dir}/ortho_001.png=64x32" "${dir}/ortho_002.png=64x32"
    "${dir}/ortho_003.png=64x32")
proxyimages_headless_test(ExplicitCameraAllEffects RC 0
  ARGS "${dir}/distortion.pxi.exr" -o "${dir}/effects.png" --position 40,-60,40
    --focal-point 15.5,15.5,15.5 --view-up 0,0,1 --view-angle 25 --lighting --ao --enhance
    --ao-method unsharp --lights headlight --background 1,1,1 --layer-colors 1,0,0,0,1,0
    --layer-opacities 0.7,0.3
  FILES "${dir}/effects.png=48x40")
proxyimages_headless_test(ExrOutput RC 0
  ARGS "${dir}/distortion.pxi.exr" -o "${dir}/float.exr" --coloring reference
  FILES "${dir}/float.exr=any")

# Colour prediction under a new opacity map.
proxyimages_headless_test(PredictionPreset RC 0
  ARGS "${dir}/model.pxi.exr" -o "${dir}/predicted.png" --opacity-map "${dir}/maps.json"
    --preset-name "outer shell" --azimuth 15
  STDERR "preset 'outer shell'" FILES "${dir}/predicted.png=48x40")
proxyimages_headless_test(PredictionPoints RC 0
  ARGS "${dir}/model.pxi.exr" -o "${dir}/predicted-points.png"
    --opacity-points 0,0.004,0.7,0.004,0.75,0.3,0.8,0.004,1,0.004
  FILES "${dir}/predicted-points.png=48x40")
proxyimages_headless_test(PredictionNoModel RC nonzero
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/nomodel.png" --opacity-map "${dir}/maps.json"
  STDERR "error: .*has no usable colour model" ABSENT "${dir}/nomodel.png")
proxyimages_headless_test(PredictionLayers RC nonzero
  ARGS "${dir}/model.pxi.exr" -o "${dir}/x.png" --opacity-map "${dir}/maps.json"
    --coloring layers
  STDERR "error: colour prediction under a new opacity map needs --coloring reference")
proxyimages_headless_test(PredictionBadJson RC nonzero
  ARGS "${dir}/model.pxi.exr" -o "${dir}/x.png" --opacity-map "${dir}/bad.json"
  STDERR "error: .*bad.json is not valid JSON \\(line 1 column")
proxyimages_headless_test(PredictionNoPreset RC nonzero
  ARGS "${dir}/model.pxi.exr" -o "${dir}/x.png" --opacity-map "${dir}/maps.json"
    --preset-name nope
  STDERR "error: .*has no preset named 'nope' \\(it has 'inner shell', 'outer shell'\\)")

# Camera sets (set.pxi.exr: a Ring of 4 with depth segments, format 2): the set's options, the
# views chosen (--print-view), the passes a set runs, and bad values (exit 2, one line).
proxyimages_headless_test(SetReferenceHalfway RC 0
  ARGS "${dir}/set.pxi.exr" -o "${dir}/set-ref.png" --coloring reference --azimuth 45
    --segment-steps 64 --max-merged-views 2 --print-view
  STDOUT "views: chosen 1 0 of 4" STDERR "passes: composite, segment synthesis[)]"
  FILES "${dir}/set-ref.png=52x44")
proxyimages_headless_test(SetStoredCamera RC 0
  ARGS "${dir}/set.pxi.exr" -o "${dir}/set-stored.png" --coloring reference --azimuth 90
    --print-view
  STDOUT "views: chosen 1 of 4" FILES "${dir}/set-stored.png=52x44")
proxyimages_headless_test(SetOneMergedView RC 0
  ARGS "${dir}/set.pxi.exr" -o "${dir}/set-one.png" --coloring reference --azimuth 45
    --max-merged-views 1 --print-view
  STDOUT "views: chosen [01] of 4" FILES "${dir}/set-one.png=52x44")
proxyimages_headless_test(SetConfidence RC 0
  ARGS "${dir}/set.pxi.exr" -o "${dir}/set-conf.png" --coloring reference --azimuth 30
    --show-confidence --segment-steps 32
  STDERR "passes: composite, segment synthesis, confidence[)]" FILES "${dir}/set-conf.png=52x44")
proxyimages_headless_test(SetLayers RC 0
  ARGS "${dir}/set.pxi.exr" -o "${dir}/set-layers.png" --azimuth 45 --check-targets
  STDERR "non-finite target values: 0,.*passes: layer synthesis, composite, set layers[)]"
  FILES "${dir}/set-layers.png=52x44")
# A set option given a value outside its range: exit 2, one line naming the value and the
# option, and no picture written.
function (proxyimages_headless_bad_set_value name option value)
  proxyimages_headless_test(${name} RC 2
    ARGS "${dir}/set.pxi.exr" -o "${dir}/x-${name}.png" ${option} ${value}
    STDERR "error: malformed value '${value}' for ${option}" ABSENT "${dir}/x-${name}.png")
endfunction ()
proxyimages_headless_bad_set_value(SetSegmentStepsLow --segment-steps 7)
proxyimages_headless_bad_set_value(SetSegmentStepsHigh --segment-steps 4097)
proxyimages_headless_bad_set_value(SetSegmentStepsText --segment-steps many)
proxyimages_headless_bad_set_value(SetSegmentReductionZero --segment-reduction 0)
proxyimages_headless_bad_set_value(SetSegmentReductionNine --segment-reduction 9)
proxyimages_headless_bad_set_value(SetMaxMergedViewsZero --max-merged-views 0)
proxyimages_headless_bad_set_value(SetMaxMergedViewsFive --max-merged-views 5)
proxyimages_headless_test(SetConfidenceValue RC 2
  ARGS "${dir}/set.pxi.exr" -o "${dir}/x.png" --show-confidence=1
  STDERR "error: option --show-confidence takes no value")

# The benchmark table.
proxyimages_headless_test(Bench RC 0
  ARGS "${dir}/perspective.pxi.exr" -o "${dir}/bench.png" --bench --bench-frames 3 --lighting
  STDOUT "pass +runs +median ms +first frame ms.*synthesis.*composite +[0-9]+ +[0-9.]+.*frame +3 +[0-9.]+.*frames per second: [0-9.]+"
  FILES "${dir}/bench.png=48x40")

# The view (camera, clipping range, lights) equals a ParaView 5.11 render view's. pvpython needs
# Xvfb (ParaView is built for X); the CLI it runs does not (DISPLAY is removed for it).
find_program(PVPYTHON pvpython)
if (PVPYTHON)
  # The same pixels in both clients (issue 13): a ParaView view and the CLI, >= 50 dB.
  add_test(NAME headless.SamePixelsAsParaView
    COMMAND "${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh" ${PVPYTHON} --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestHeadlessSamePixels.py"
      $<TARGET_FILE:proxyimages-render> "${dir}")
  set_tests_properties(headless.SamePixelsAsParaView PROPERTIES
    FIXTURES_REQUIRED HeadlessBundles TIMEOUT 900
    ENVIRONMENT "PROXYIMAGES_PLUGIN=${PROXYIMAGES_PLUGIN_FILE};PROXYIMAGES_SOURCE=${PROJECT_SOURCE_DIR};PYTHONPATH=${PROJECT_SOURCE_DIR}/Testing/Python")
  # A camera set in both clients: the same pixels (Layers and segment synthesis).
  add_test(NAME headless.SetSamePixelsAsParaView
    COMMAND "${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh" ${PVPYTHON} --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestHeadlessSetSamePixels.py"
      $<TARGET_FILE:proxyimages-render> "${dir}")
  set_tests_properties(headless.SetSamePixelsAsParaView PROPERTIES
    FIXTURES_REQUIRED HeadlessBundles TIMEOUT 900
    ENVIRONMENT "PROXYIMAGES_PLUGIN=${PROXYIMAGES_PLUGIN_FILE};PROXYIMAGES_SOURCE=${PROJECT_SOURCE_DIR};PYTHONPATH=${PROJECT_SOURCE_DIR}/Testing/Python")
  add_test(NAME headless.ViewMatchesParaView
    COMMAND "${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh" ${PVPYTHON} --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestHeadlessViewMatchesParaView.py"
      $<TARGET_FILE:proxyimages-render> "${dir}")
  set_tests_properties(headless.ViewMatchesParaView PROPERTIES
    FIXTURES_REQUIRED HeadlessBundles TIMEOUT 600
    ENVIRONMENT "PROXYIMAGES_PLUGIN=${PROXYIMAGES_PLUGIN_FILE}")
endif ()
