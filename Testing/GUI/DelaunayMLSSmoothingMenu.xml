<?xml version="1.0" ?>
<!-- SPDX-FileCopyrightText: 2026 DelaunayMLS contributors -->
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  GUI playback: open the bun000 range scan, apply Delaunay MLS Smoothing from
  Filters > Point Cloud Cleaning and compare the view with a first baseline;
  then set Rho to 3 and Number Of Passes to 4 in the properties panel, apply
  again and compare with a second baseline (the two baselines differ, so the
  edited properties must reach the filter). ctest runs it as
  paraview.gui_smoothing_menu, with the plugin autoloaded through PV_PLUGIN_PATH
  and the options data-directory (folder of bun000.ply), baseline-directory
  (Baseline/), test-directory, test-script and exit.
-->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileOpen" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/bun000.ply" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <pqevent object="pqClientMainWindow/menubar/menuFilters/Point Cloud Cleaning" command="activate" arguments="DelaunayMLSSmoothing" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionResetCamera" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/DelaunayMLSSmoothingMenuDefaults.png" width="400" height="300" threshold="10" />

  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Rho/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="3" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/NumberOfPasses/IntRangeWidget/LineEdit" command="set_string" arguments="4" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/DelaunayMLSSmoothingMenuRho3.png" width="400" height="300" threshold="10" />
</pqevents>
