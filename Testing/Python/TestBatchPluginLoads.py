"""The ProxyImages plugin loads in pvbatch, with the same checks as TestPluginLoads.py."""
from paraview.modules.vtkRemotingCore import vtkProcessModule

import plugin_load_checks
import proxyimages_testing as pit

pit.check(vtkProcessModule.GetProcessType() == vtkProcessModule.PROCESS_BATCH,
          "this runs under pvbatch (process type %d)" % vtkProcessModule.GetProcessType())
plugin_load_checks.run(globals())
