# The plugin in the ParaView GUI itself: PV_PLUGIN_PATH auto-loads it; scripts check the filter and
# that the colour/opacity editor's maps reach the Proxy Image display (and its pixels). The GUI is
# part of the project's set-up (scripts/install-deps.sh installs paraview): a missing binary fails
# the configuration instead of dropping the tests. A test passes only when the GUI exits 0 AND
# prints its OK marker (RunGUI.cmake): a script that never ran, or one that failed, fails it.
find_program(PARAVIEW_GUI paraview)
if (NOT PARAVIEW_GUI)
  message(FATAL_ERROR "the ParaView GUI (paraview) was not found: scripts/install-deps.sh installs it")
endif ()
foreach (check IN ITEMS "TestPluginLoadsInGUI|check_plugin_in_gui.py|GUI-PLUGIN-OK|GUI-PLUGIN-MISSING|GUI-PLUGIN-BAD"
                        "TestEditorMapsInGUI|check_editor_maps_in_gui.py|GUI-MAPS-OK|GUI-MAPS-BAD")
  string(REPLACE "|" ";" parts "${check}")
  list(GET parts 0 name)
  list(GET parts 1 script)
  list(GET parts 2 ok)
  list(SUBLIST parts 3 -1 bad)
  string(REPLACE ";" "|" bad "${bad}")
  add_test(NAME gui.${name}
    COMMAND "${CMAKE_COMMAND}" "-DXVFB=${PROJECT_SOURCE_DIR}/scripts/xvfb-exec.sh"
      "-DGUI=${PARAVIEW_GUI}" "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/${script}" "-DOK=${ok}"
      "-DBAD=${bad}" -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGUI.cmake")
  set_tests_properties(gui.${name} PROPERTIES
    ENVIRONMENT "PV_PLUGIN_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/ProxyImages"
    TIMEOUT 300)
endforeach ()
