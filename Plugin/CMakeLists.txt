# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
paraview_add_plugin(DelaunayMLSPlugin
  VERSION "${PROJECT_VERSION}"
  MODULES DelaunayMLS::DelaunayMLS
  SERVER_MANAGER_XML DelaunayMLS.xml)
