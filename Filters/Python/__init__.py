# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""DelaunayMLS: smoothing of noisy point clouds with Delaunay preprocessing and MLS.

    from delaunaymls import vtkDelaunayMLSSmoothing
"""
from vtkmodules import vtkCommonExecutionModel  # noqa: F401  (base classes first)
from .DelaunayMLS import *  # noqa: F401,F403
