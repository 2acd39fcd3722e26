// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsMlsParameters.h"

#include <cmath>

namespace dmls
{
void MlsParameters::Validate() const
{
  if (this->PolynomialDegree < 0 || this->PolynomialDegree > 2)
  {
    throw InvalidParameterError("PolynomialDegree must be 0, 1 or 2");
  }
  if (this->Passes < 1 || this->Passes > 100)
  {
    throw InvalidParameterError("Passes must lie in [1, 100]");
  }
  if (this->MinimumPointsPlane < 3 || this->MinimumPointsQuadratic < 6)
  {
    throw InvalidParameterError("MinimumPointsPlane must be >= 3 and MinimumPointsQuadratic >= 6");
  }
  if (!(this->RadiusClamp >= 0.0) || !std::isfinite(this->RadiusClamp) ||
    (this->RadiusClamp > 0.0 && this->RadiusClamp < 1.0))
  {
    throw InvalidParameterError("RadiusClamp must be 0 (off) or a finite number >= 1");
  }
  if (!(this->SpreadScale >= 0.25 && this->SpreadScale <= 10.0))
  {
    throw InvalidParameterError("SpreadScale must lie in [0.25, 10]");
  }
  if (!(this->SheetGapRatio == 0.0 || this->SheetGapRatio > 1.0) ||
    !std::isfinite(this->SheetGapRatio))
  {
    throw InvalidParameterError("SheetGapRatio must be 0 (off) or a finite number > 1");
  }
  if (!(this->SheetGapNoiseWidths >= 0.0 && this->SheetGapNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("SheetGapNoiseWidths must lie in [0, 100]");
  }
  if (!(this->MaximumResidualNoiseWidths >= 0.0 && this->MaximumResidualNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("MaximumResidualNoiseWidths must lie in [0, 100]");
  }
  if (!(this->MaximumMoveNoiseWidths >= 0.0 && this->MaximumMoveNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("MaximumMoveNoiseWidths must lie in [0, 100]");
  }
  if (!(this->SpreadFloorNoiseFactor >= 0.0 && this->SpreadFloorNoiseFactor <= 1000.0))
  {
    throw InvalidParameterError("SpreadFloorNoiseFactor must lie in [0, 1000]");
  }
  if (!(this->DetailVarianceRatio >= 0.0 && this->DetailVarianceRatio <= 100.0))
  {
    throw InvalidParameterError("DetailVarianceRatio must lie in [0, 100]");
  }
  if (!(this->WideFitNoiseWidths >= 0.0 && this->WideFitNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("WideFitNoiseWidths must lie in [0, 100]");
  }
  if (!(this->IsolatedMoveNoiseWidths >= 0.0 && this->IsolatedMoveNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("IsolatedMoveNoiseWidths must lie in [0, 100]");
  }
  if (this->OverSurfaceVotes < 0 || this->OverSurfaceVotes > OverSurfaceNeighbors)
  {
    throw InvalidParameterError("OverSurfaceVotes must lie in [0, 16]");
  }
  if (this->LayerProbeVotes < 0 || this->LayerProbeVotes > 64)
  {
    throw InvalidParameterError("LayerProbeVotes must lie in [0, 64]");
  }
  if (!(this->KeepNoiseWidths >= 0.0 && this->KeepNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("KeepNoiseWidths must lie in [0, 100]");
  }
  if (!(this->SpreadSizeNoiseFactor >= 0.0 && this->SpreadSizeNoiseFactor <= 1.0e6))
  {
    throw InvalidParameterError("SpreadSizeNoiseFactor must lie in [0, 1000000]");
  }
  if (!(this->SameSideTolerance >= 0.0) || !std::isfinite(this->SameSideTolerance))
  {
    throw InvalidParameterError("SameSideTolerance must be a finite number >= 0");
  }
  if (!(this->ResidualThreshold >= 0.0) || !std::isfinite(this->ResidualThreshold))
  {
    throw InvalidParameterError("ResidualThreshold must be a finite number >= 0");
  }
  if (!(this->KnownNoise.Noise >= 0.0) || !std::isfinite(this->KnownNoise.Noise) ||
    !(this->KnownNoise.Spacing >= 0.0) || !std::isfinite(this->KnownNoise.Spacing) ||
    !(this->KnownNoise.LocalNoise >= 0.0) || !std::isfinite(this->KnownNoise.LocalNoise))
  {
    throw InvalidParameterError("KnownNoise must hold finite numbers >= 0");
  }
  if (this->MinimumSpreadSize != 0 &&
    (this->MinimumSpreadSize < 6 || this->MinimumSpreadSize > 1000000 ||
      (this->MaximumSpreadSize != 0 && this->MinimumSpreadSize > this->MaximumSpreadSize)))
  {
    throw InvalidParameterError(
      "MinimumSpreadSize must be 0 (off) or lie in [6, 1000000] and not exceed MaximumSpreadSize");
  }
  if (this->MaximumSpreadSize != 0 &&
    (this->MaximumSpreadSize < 6 || this->MaximumSpreadSize > 1000000))
  {
    throw InvalidParameterError("MaximumSpreadSize must be 0 (all) or lie in [6, 1000000]");
  }
}
} // namespace dmls
