<!-- SPDX-FileCopyrightText: 2026 DelaunayMLS contributors -->
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <!-- ================================================================ -->
    <SourceProxy name="DelaunayMLSSmoothing" class="vtkDelaunayMLSSmoothing" label="Delaunay MLS Smoothing">
      <Documentation short_help="Remove outliers and smooth a noisy point cloud with no radius to guess."
                     long_help="Remove outliers and smooth a noisy point cloud with Delaunay preprocessing and a Delaunay-kernel MLS.">
Runs the whole DelaunayMLS method (Dey, Goswami and Sun) on a point cloud. The Delaunay
triangulation of the points gives Delaunay balls; big balls that cannot be reached from the
outside through deep intersections are inner. A preliminary surface is reconstructed with
Cocone from the points on inner big balls, so outliers never reach it. Its edges give every
point a spread radius adapted to the local sampling; points farther than that from the
surface are outliers, the others are projected onto a plane + quadratic fitted to their
spread (a point its fit moves farther than 4 noise widths is an outlier too). Outputs: Smoothed Points (coloured by SpreadRadius, with outward Normals), Smoothed
Surface, Outliers, Preliminary Surface, Balls (optional) and Final Surface (optional). The
defaults need no tuning; advanced properties expose the paper's literal reading.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>Any point set: a point cloud read from PLY/XYZ/VTP, or the points of a mesh.</Documentation>
      </InputProperty>
      <OutputPort name="Smoothed Points" index="0"/>
      <OutputPort name="Smoothed Surface" index="1"/>
      <OutputPort name="Outliers" index="2"/>
      <OutputPort name="Preliminary Surface" index="3"/>
      <OutputPort name="Balls" index="4"/>
      <OutputPort name="Final Surface" index="5"/>

      <DoubleVectorProperty name="Rho" command="SetRho" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0.1" max="10"/>
        <Documentation>Big-ball ratio (default 1.5, the paper's value). A Delaunay ball is big when its radius exceeds Rho times the mean neighbour distance of its vertices. Larger values keep fewer, larger balls: raise it when thin parts are lost, lower it when noise is strong.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KNeighbors" command="SetKNeighbors" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Neighbours averaged for the mean neighbour distance of a point (default 5, the paper's value).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BigBallRule" command="SetBigBallRule" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="All Vertices"/><Entry value="1" text="Any Vertex"/></EnumerationDomain>
        <Documentation>All Vertices (default, the paper's wording): a ball is big only if the test holds for each of its four vertices, so balls touching sparse outliers are small. Any Vertex: one vertex suffices (the authors' code).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThetaFF" command="SetThetaFF" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="179"/>
        <Documentation>Deep-intersection angle between two adjacent big balls, in degrees (default 10). The outer walk crosses from one ball to the next only when the angle between their boundaries is smaller.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ThetaIF" command="SetThetaIF" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="89"/>
        <Documentation>Deep-intersection angle between a big ball and the unbounded side beyond a convex-hull facet, in degrees (default 5). Such balls start the outer walk.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TraverseSparseCells" command="SetTraverseSparseCells" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Let the outer walk cross tetrahedra that touch a sparse point (an outlier). Without it scattered outliers cut the outside into pieces, and outliers end up on inner balls. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OutlierSpacingFactor" command="SetOutlierSpacingFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation>A point is sparse when its mean neighbour distance exceeds this multiple of the median (default 3).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LeaveOutSparsePoints" command="SetLeaveOutSparsePoints" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Leave the sparse points (scattered outliers) out of the Delaunay triangulation. They lie on no ball; near the surface the smoothing keeps and projects them, elsewhere they are outliers. Without them the big balls span the space on both sides of the surface as in a clean cloud. Skipped when more than a tenth of the points are sparse (a sparser part of the scan). Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Labeling" command="SetLabeling" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Walk"/><Entry value="1" text="Confidence"/></EnumerationDomain>
        <Documentation>How big balls are split into inner and outer. Walk (default, the paper): outer balls are those reached from outside through deep intersections. Confidence: in/out confidences propagated across deep and shallow intersections and the two polar balls of each point; it removes most clustered outliers but loses thin parts whose inner balls are small.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleSide" command="SetSampleSide" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Inner Balls"/><Entry value="1" text="Outer Balls"/></EnumerationDomain>
        <Documentation>Points the preliminary surface is built from: those on inner big balls (default, the paper) or on outer ones (the authors' code). Open scans have no inner balls; the outer sample is then used with a warning.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CoconeAngle" command="SetCoconeAngle" number_of_elements="1" default_values="22.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="89"/>
        <Documentation>Cocone half-angle in degrees (default 22.5 = pi/8). A triangle is kept when its dual Voronoi edge meets the cocone of its three vertices.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumEdgeFactor" command="SetMaximumEdgeFactor" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop preliminary-surface triangles whose longest edge exceeds this multiple of the median (0 keeps all, the default).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SparseSampleFactor" command="SetSparseSampleFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Leave out of the preliminary surface the sample points whose mean neighbour distance within the sample exceeds this multiple of the spacing around it (the 10th percentile over its 32 nearest sample points; default 3; 0 = off). Removes stray points that reached the sample; a sparsely sampled region next to a denser one keeps its points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SparseLayerFactor" command="SetSparseLayerFactor" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Leave out of the preliminary surface the sample points of a sparse layer: those whose spacing (the mean distance to their 5 nearest among all points, as a median over their 8 nearest sample points) exceeds this multiple of the 10th percentile of those spacings within reach (the smaller of 6 spacings and 10 estimated noise widths) but not within 4 noise widths, where the tails of a noisy band lie (default 1.5; 0 = off, else at least 1). A group of outliers hovering a few noise widths over the surface is such a layer, and its own Delaunay balls are too small for the walk to label it outer. Trees over the ground of an aerial scan mostly stand farther off than the reach; sparse vegetation close to denser ground may want 0. Skipped with a warning when more than 30 % of the sample would go (no denser sheet to compare with).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EdgeSpacingFactor" command="SetEdgeSpacingFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop preliminary-surface triangles with an edge longer than this multiple of the smaller mean neighbour distance of its two ends (default 3; 0 = off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumComponentFraction" command="SetMinimumComponentFraction" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Drop connected pieces of the preliminary surface with fewer vertices than this share of the largest piece whose median edge is more than twice the largest piece's (default 0.05; 0 = off): pieces made of outliers are sparse, while separate objects sampled like the rest (trees, small objects beside a large one) are kept.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ManifoldSurface" command="SetManifoldSurface" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep at most two triangles per edge, those best aligned with the pole vectors first, so the surface is edge-manifold (default off: the preliminary surface's edges only feed the kernel). The Final Surface is always made this way.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumHoleEdges" command="SetMaximumHoleEdges" number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>With a manifold surface (Manifold Surface, and always for the Final Surface): close the holes bounded by at most this many edges, each by its shortest diagonals, never reusing an edge of the surface (default 8; 0 = none). The greedy selection leaves small holes where no candidate triangle fits both neighbours.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SpreadMode" command="SetSpreadMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum"><Entry value="0" text="One Ring"/><Entry value="1" text="Ball"/></EnumerationDomain>
        <Documentation>Spread of a surface vertex: Ball (default) uses every kept point within its spread radius; One Ring uses its neighbours on the preliminary surface (the paper's literal reading, which smooths little: about 7 points for a 6-coefficient quadratic).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpreadScale" command="SetSpreadScale" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.25" max="10"/>
        <Documentation>Multiply the spread radius by this factor when collecting ball spreads (default 1: the Delaunay radius itself; larger values smooth more and blur curved parts).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpreadCenter" command="SetSpreadCenter" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="At Point"/><Entry value="1" text="At Surface Vertex"/></EnumerationDomain>
        <Documentation>Centre of the spread ball of a point that is not a surface vertex: the point itself (default) or its nearest surface vertex.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Kernel" command="SetKernel" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Box"/><Entry value="1" text="Gaussian"/></EnumerationDomain>
        <Documentation>MLS kernel on the spread: Box (weight 1, the Delaunay kernel of the paper, default) or Gaussian exp(-d^2/r^2) with r the spread radius.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepRule" command="SetKeepRule" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Near Any Surface Vertex"/><Entry value="1" text="Near Nearest Surface Vertex"/></EnumerationDomain>
        <Documentation>Which points are kept: those within the spread radius of any surface vertex (default, the paper) or of their nearest one (removes a few more outliers, but loses true points where the preliminary surface has gaps).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PolynomialDegree" command="SetPolynomialDegree" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2"/>
        <Documentation>Degree of the height polynomial over the MLS plane: 2 (default) fits curvature, 0 or 1 projects onto the plane.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfPasses" command="SetNumberOfPasses" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="10"/>
        <Documentation>MLS passes; each refits on the positions of the previous pass (default 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumPointsQuadratic" command="SetMinimumPointsQuadratic" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="6" max="100"/>
        <Documentation>Smallest spread fitted with a quadratic (default 6); smaller spreads are projected onto their plane.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumPointsPlane" command="SetMinimumPointsPlane" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="3" max="100"/>
        <Documentation>Smallest spread fitted at all (default 3); smaller spreads leave the point unchanged (FitDegree 0).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusClamp" command="SetRadiusClamp" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Clamp every spread radius to this multiple of the median radius (0 = off, default). Guards against one long preliminary-surface edge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ResidualThreshold" command="SetResidualThreshold" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Also remove kept points that moved more than this many robust deviations of their spread's displacements (0 = off, default).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SameSideTolerance" command="SetSameSideTolerance" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>From the second pass on, fit each point only to the spread points whose last tangent plane passes within this many robust noise widths of it, so that the far side of a thin part or the other face of a sharp edge does not pull it (default 3; 0 = off, the paper's kernel).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SheetGapRatio" command="SetSheetGapRatio" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Two sheets in one spread (the faces of a thin part): when the spread's heights over the point's plane, in increasing order, jump by more than this factor past the nearest quarter, only the points below the jump are fitted (default 2; 0 = off, the paper's kernel; otherwise above 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SheetGapNoiseWidths" command="SetSheetGapNoiseWidths" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>The two-sheet test also splits at a smaller jump, above 1.5 times the height below it, when the jump is wider than this many estimated noise widths (default 0.75; 0 = the ratio alone; needs Sheet Gap Ratio). At low noise the far face of a thin part lies only a factor 1.5 to 2 above the near face's points; one noisy sheet never parts by that much. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSpreadSize" command="SetMaximumSpreadSize" number_of_elements="1" default_values="96" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Keep only this many points of a ball spread, the nearest to its centre (default 96; 0 = all; otherwise at least 6). Dense scans whose noise is much thicker than the spacing have spreads of hundreds of points: the nearest ones fit thin parts better and cost less.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpreadSizeNoiseFactor" command="SetSpreadSizeNoiseFactor" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Lower the spread cap to this factor times (noise / spacing) squared, never below Minimum Spread Size (default 20; 0 = the fixed Maximum Spread Size). Noise and spacing are estimated from the cloud (quadratic fits to the 128 nearest points of a sample), so a spread covers a disc of about 2.5 noise widths: few points where the noise is thin, which keeps thin parts and curvature, many where it is thick. The estimate and the cap used are in the field data of Smoothed Points (NoiseToSpacing, SpreadSizeCap).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KeepNoiseWidths" command="SetKeepNoiseWidths" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Keep, besides the points within the spread radius of a surface vertex, those within this many estimated noise widths of one (default 4; 0 = the spread radius alone, the paper). Where the noise is thick against the spacing, the tails of the noise band reach past the radius; points that close to the surface cannot be told from samples anyway. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumMoveNoiseWidths" command="SetMaximumMoveNoiseWidths" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop a kept point, to Outliers, when its fit moves it farther than this many estimated noise widths, or when it is not a surface vertex and lies that high over the fitted tangent planes of each of its three nearest surface vertices (default 4; 0 = off, the paper). A sample lies within a few noise widths of the surface it was taken from; an outlier that Keep Noise Widths or a long spread radius let in does not, even inside a group of outliers whose own fits hardly move them. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IsolatedMoveNoiseWidths" command="SetIsolatedMoveNoiseWidths" number_of_elements="1" default_values="3.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop, too, a kept point, to Outliers, when its fit moves it farther than this many local noise widths (read over fewer neighbours than the noise of Maximum Move Noise Widths, so curvature inflates them less) and it is isolated: its mean distance to its 5 nearest points exceeds 1.25 times that of every other point of its spread (default 3.5; 0 = off, the paper). A scattered outlier a few noise widths off the surface can stay under the limit of Maximum Move Noise Widths, and its fit lands it on the surface; a sample from the noise band's tail has spread mates nearly as sparse.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OverSurfaceVotes" command="SetOverSurfaceVotes" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="16"/>
        <Documentation>Drop a kept point, to Outliers, when its input position lies between Maximum Move Noise Widths and three times as many local noise widths (read over fewer neighbours than the noise of the move test, so curvature inflates them less) outside the oriented tangent planes of at least this many of its 16 nearest surface vertices, no farther sideways from each than above it, and its smoothed position still lies half that limit outside them (default 4; 0 = off, the paper). Such a point floats over the surface on its outer side, like a clustered group of outliers whose own surface vertices shelter it from the test of Maximum Move Noise Widths; the fit pulls it toward the surface, so its input height tells. Points higher up stand on the surface (the vegetation over an aerial scan's ground) and are not asked. Needs the inside directions of the ball classification.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LayerProbeVotes" command="SetLayerProbeVotes" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Drop a kept point, to Outliers, when its normal line passes, 3 to 12 local noise widths away on either side, within 2 widths of at least this many surface vertices of a denser sheet: each sees the point as far off its tangent plane as Over Surface Votes asks (on either side), and the point's spacing is 1.3 times theirs, 1.5 where the vertex faces away from it (default 3; 0 = off, the paper). In a dense cloud a clustered group of outliers becomes a sheet of the preliminary surface that shelters its own points from the over-surface test; the surface beneath lies along their normals. The two faces of a thin part lie so too, but are equally dense. The same number of surface vertices also looks along their own normals, 4 to 12 widths out, within 3 widths of the line: a point so seen by vertices of one side goes when it is 1.4 times sparser than their median (1.5 facing away) and a gap parts it from them, since a thick group's own normals tilt while the sheet's beneath do not. And it looks behind the point, 4 to 12 widths against its outward normal, within 2 widths or twice its spacing of the line and no farther from it than behind: a point goes when that many vertices there turn its way (normals within 53 degrees of its own, or of the mean of those turned its way by less when that many are and its own fit tilts), none turned away lies nearer, it is 1.15 times sparser than their median and a gap parts it from them. Behind a surface point lies the solid, whose far face turns the other way; behind a floating group lies the surface it floats over. Needs the inside directions of the ball classification.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumResidualNoiseWidths" command="SetMaximumResidualNoiseWidths" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop a kept point, to Outliers, when its last fit leaves an RMS residual above this many estimated noise widths (default 0 = off, the paper; 1.1 measured best on closed scans; needs Number Of Passes of 2 or more). The last pass fits the positions the pass before smoothed: a sheet of samples leaves a fraction of the noise (a median of 0.2 to 0.3 noise widths), a thick, sparse layer of outliers off the surface (a clustered group, a ghost layer) several times that; so do tree canopies in aerial scans, which is why it is off by default. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DetailVarianceRatio" command="SetDetailVarianceRatio" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Keep detail the fits flatten (default 1.5; 0 = off, the paper). Where the offsets of a point's 64 nearest neighbours on the smoothed surface from their fits, along the normals, vary by more than this times the median over the cloud, the point keeps the excess share of its own offset instead of landing on its fit (a Wiener shrink). Noise varies alike everywhere; fine detail that a fit flattens varies more. Applies only where the estimated noise is below 1.3 spacings: there each fit spans many noise widths, so its bias can exceed the noise, while where the noise is wider the fits follow the detail and the excess comes from parts thinner than the noise.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WideFitNoiseWidths" command="SetWideFitNoiseWidths" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Fit wider spreads where the noise is thin (default 1; 0 = off, the paper). Where 1.6 times Minimum Spread Size is at least 1.2 times the spread floor (the local noise under about 0.75 spacings), every kept point is fitted again, every pass, to its 1.6 x Minimum Spread Size nearest kept points. After the outlier tests, which measure the narrow fits, it moves toward that wide fit by 1 - d / (this many local noise widths) of the way, d being how far apart the two land. On flat and gently curved parts the two agree and more points average more noise away; at detail the wide fit flattens it, they part and the narrow fit stays.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumSpreadSize" command="SetMinimumSpreadSize" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Extend a ball spread holding fewer points to this many nearest ones (default 20; 0 = off; otherwise at least 6 and at most Maximum Spread Size), or to more where the noise is thick (Spread Floor Noise Factor). At low noise the preliminary surface has short edges, and a ball of the spread radius holds too few points to smooth.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpreadFloorNoiseFactor" command="SetSpreadFloorNoiseFactor" number_of_elements="1" default_values="34" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Raise Minimum Spread Size to this factor times the local noise over the spacing, by at most 60 % (default 34; 0 = the fixed floor). The local noise is read over fewer neighbours than the noise the spread cap follows, so curvature inflates it less: a detailed surface under thin noise keeps the floor its fine parts want, while a noise band about a spacing thick is averaged over more points. Above the limit the spread radius decides, since larger floors shrink parts as thin as a spread. The floor used is the field data SpreadSizeFloor of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RemoveFloatingPoints" command="SetRemoveFloatingPoints" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also remove smoothed points that float a few noise widths off a denser sheet of the surface facing the same way (default off): most of a clustered group of outliers pushed off the surface, or a ghost layer, goes; so do about 1 % of the true points where noise and features are of one size. Slow where the noise is thick against the spacing (the MLS stage about 9x longer on 400K points).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DropOutliers" command="SetDropOutliers" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Remove outliers from Smoothed Points (default). When off they stay, unmoved, flagged by an Outlier array; the Outliers port lists them either way.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateBalls" command="SetGenerateBalls" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Fill the Balls port with every Delaunay ball (centre, Radius, BallLabel). Off by default: there are about 6.5 balls per point.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateFinalSurface" command="SetGenerateFinalSurface" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Fill the Final Surface port with a Cocone surface of the smoothed points (the paper's Fig. 9). Off by default: it costs one more Delaunay triangulation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WatertightFinalSurface" command="SetWatertightFinalSurface" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GenerateFinalSurface" value="1"/></Hints>
        <Documentation>Make the Final Surface closed (off by default: an edge-manifold Cocone surface with its small holes closed). The surface is then the boundary of the smoothed points' Delaunay cells that lie inside, chosen by a minimum cut that weighs each cell's side, as the oriented MLS normals of its vertices see it, against the area of the triangles between the two sides: no edge borders a hole and every triangle faces out (a few edges may be shared by four triangles where two parts touch). Open scans are closed along their convex hull. Costs about 1.2 KB per kept point more.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for the per-point stages and, from 80,000 points, the Delaunay insertion (0 = every core, default). Below 80,000 points the insertion runs on one thread while the noise estimate runs on a second (the neighbour spacing goes before, on every thread). The result does not depend on it.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Big Delaunay Balls">
        <Property name="Rho"/><Property name="KNeighbors"/><Property name="BigBallRule"/>
        <Property name="ThetaFF"/><Property name="ThetaIF"/><Property name="TraverseSparseCells"/>
        <Property name="OutlierSpacingFactor"/><Property name="LeaveOutSparsePoints"/><Property name="Labeling"/>
      </PropertyGroup>
      <PropertyGroup label="Preliminary Surface">
        <Property name="SampleSide"/><Property name="CoconeAngle"/><Property name="MaximumEdgeFactor"/>
        <Property name="SparseSampleFactor"/><Property name="SparseLayerFactor"/><Property name="EdgeSpacingFactor"/><Property name="MinimumComponentFraction"/><Property name="ManifoldSurface"/><Property name="MaximumHoleEdges"/>
      </PropertyGroup>
      <PropertyGroup label="Delaunay-Kernel MLS">
        <Property name="SpreadMode"/><Property name="SpreadScale"/><Property name="SpreadCenter"/><Property name="Kernel"/>
        <Property name="KeepRule"/><Property name="PolynomialDegree"/><Property name="NumberOfPasses"/>
        <Property name="MinimumPointsQuadratic"/><Property name="MinimumPointsPlane"/>
        <Property name="RadiusClamp"/><Property name="ResidualThreshold"/><Property name="SameSideTolerance"/><Property name="SheetGapRatio"/><Property name="SheetGapNoiseWidths"/><Property name="MaximumSpreadSize"/><Property name="SpreadSizeNoiseFactor"/><Property name="KeepNoiseWidths"/><Property name="MaximumMoveNoiseWidths"/><Property name="IsolatedMoveNoiseWidths"/><Property name="OverSurfaceVotes"/><Property name="LayerProbeVotes"/><Property name="MaximumResidualNoiseWidths"/><Property name="DetailVarianceRatio"/><Property name="WideFitNoiseWidths"/><Property name="MinimumSpreadSize"/><Property name="SpreadFloorNoiseFactor"/>
        <Property name="RemoveFloatingPoints"/>
      </PropertyGroup>
      <PropertyGroup label="Outputs">
        <Property name="DropOutliers"/><Property name="GenerateBalls"/><Property name="GenerateFinalSurface"/><Property name="WatertightFinalSurface"/>
        <Property name="NumberOfThreads"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Point Cloud Cleaning"/>
        <RepresentationType view="RenderView" type="Points" port="0"/>
        <RepresentationType view="RenderView" type="Points" port="2"/>
        <RepresentationType view="RenderView" type="Points" port="4"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="DelaunayMLSBigBallClassifier" class="vtkDelaunayBigBallClassifier" label="Delaunay Big-Ball Classifier">
      <Documentation short_help="Label the Delaunay balls of a point cloud small, outer or inner."
                     long_help="Label the Delaunay balls of a point cloud small, outer or inner (stage 1 of Delaunay MLS).">
Builds the Delaunay triangulation of the points and labels each Delaunay ball: small (radius
below Rho times the mean neighbour distance of its vertices), outer (reached from outside
through deep intersections) or inner. Classified Points carries MeanNeighborDistance,
PointLabel (0 small balls only, 1 outer, 2 inner) and InsideDirection; Balls holds one point
per ball centre with Radius and BallLabel: show it with Point Gaussian scaled by Radius, or
threshold BallLabel = 2 to see the inner balls (the paper's Fig. 1).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The point cloud.</Documentation>
      </InputProperty>
      <OutputPort name="Classified Points" index="0"/>
      <OutputPort name="Balls" index="1"/>
      <DoubleVectorProperty name="Rho" command="SetRho" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0.1" max="10"/>
        <Documentation>Big-ball ratio (default 1.5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KNeighbors" command="SetKNeighbors" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Neighbours of the mean neighbour distance (default 5).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BigBallRule" command="SetBigBallRule" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="All Vertices"/><Entry value="1" text="Any Vertex"/></EnumerationDomain>
        <Documentation>Whether the big-ball test must hold for all four vertices (default) or for one.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThetaFF" command="SetThetaFF" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="179"/>
        <Documentation>Deep-intersection angle between adjacent big balls, degrees (default 10).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ThetaIF" command="SetThetaIF" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="89"/>
        <Documentation>Deep-intersection angle against the unbounded side, degrees (default 5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TraverseSparseCells" command="SetTraverseSparseCells" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Let the outer walk cross tetrahedra touching sparse points (default on).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OutlierSpacingFactor" command="SetOutlierSpacingFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation>Sparse point: mean neighbour distance above this multiple of the median (default 3).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LeaveOutSparsePoints" command="SetLeaveOutSparsePoints" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Leave the sparse points (scattered outliers) out of the Delaunay triangulation. They lie on no ball; near the surface the smoothing keeps and projects them, elsewhere they are outliers. Without them the big balls span the space on both sides of the surface as in a clean cloud. Skipped when more than a tenth of the points are sparse (a sparser part of the scan). Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Labeling" command="SetLabeling" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Walk"/><Entry value="1" text="Confidence"/></EnumerationDomain>
        <Documentation>How big balls are split into inner and outer. Walk (default, the paper): outer balls are those reached from outside through deep intersections. Confidence: in/out confidences propagated across deep and shallow intersections and the two polar balls of each point; it removes most clustered outliers but loses thin parts whose inner balls are small.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads (0 = every core).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Point Cloud Cleaning"/>
        <RepresentationType view="RenderView" type="Points" port="0"/>
        <RepresentationType view="RenderView" type="Points" port="1"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="DelaunayMLSPreliminarySurface" class="vtkDelaunayPreliminarySurface" label="Delaunay Preliminary Surface">
      <Documentation short_help="Cocone surface of the points on inner big Delaunay balls."
                     long_help="Cocone surface of the points on inner big Delaunay balls (stage 2 of Delaunay MLS).">
Reconstructs a triangle surface with Cocone from the points labelled by the Delaunay Big-Ball
Classifier (PointLabel; without it the input is classified first). Set Sample Selection to
All Points to reconstruct a surface from already smoothed points (the paper's Fig. 9).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>Classified points (or any point cloud).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SampleSelection" command="SetSampleSelection" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Ball Labels"/><Entry value="1" text="All Points"/></EnumerationDomain>
        <Documentation>Ball Labels (default): the points on inner (or outer) big balls; All Points: every input point.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleSide" command="SetSampleSide" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Inner Balls"/><Entry value="1" text="Outer Balls"/></EnumerationDomain>
        <Documentation>With Ball Labels: points on inner (default) or outer big balls.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CoconeAngle" command="SetCoconeAngle" number_of_elements="1" default_values="22.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="89"/>
        <Documentation>Cocone half-angle in degrees (default 22.5).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumEdgeFactor" command="SetMaximumEdgeFactor" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop triangles whose longest edge exceeds this multiple of the median (0 = off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SparseSampleFactor" command="SetSparseSampleFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Leave out of the preliminary surface the sample points whose mean neighbour distance within the sample exceeds this multiple of the spacing around it (the 10th percentile over its 32 nearest sample points; default 3; 0 = off). Removes stray points that reached the sample; a sparsely sampled region next to a denser one keeps its points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SparseLayerFactor" command="SetSparseLayerFactor" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Leave out of the preliminary surface the sample points of a sparse layer: those whose spacing (the mean distance to their 5 nearest among all points, as a median over their 8 nearest sample points) exceeds this multiple of the 10th percentile of those spacings within reach (the smaller of 6 spacings and 10 estimated noise widths) but not within 4 noise widths, where the tails of a noisy band lie (default 1.5; 0 = off, else at least 1). A group of outliers hovering a few noise widths over the surface is such a layer, and its own Delaunay balls are too small for the walk to label it outer. Trees over the ground of an aerial scan mostly stand farther off than the reach; sparse vegetation close to denser ground may want 0. Skipped with a warning when more than 30 % of the sample would go (no denser sheet to compare with).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EdgeSpacingFactor" command="SetEdgeSpacingFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop preliminary-surface triangles with an edge longer than this multiple of the smaller mean neighbour distance of its two ends (default 3; 0 = off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumComponentFraction" command="SetMinimumComponentFraction" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Drop connected pieces of the preliminary surface with fewer vertices than this share of the largest piece whose median edge is more than twice the largest piece's (default 0.05; 0 = off): pieces made of outliers are sparse, while separate objects sampled like the rest (trees, small objects beside a large one) are kept.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ManifoldSurface" command="SetManifoldSurface" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep at most two triangles per edge, those best aligned with the pole vectors first, so the surface is edge-manifold (default off: the preliminary surface's edges only feed the kernel). Turn it on for a final reconstruction of smoothed points.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumHoleEdges" command="SetMaximumHoleEdges" number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>With a manifold surface (Manifold Surface, and always for the Final Surface): close the holes bounded by at most this many edges, each by its shortest diagonals, never reusing an edge of the surface (default 8; 0 = none). The greedy selection leaves small holes where no candidate triangle fits both neighbours.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Watertight" command="SetWatertight" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Output a closed surface instead of the Cocone candidates (default off): the boundary of the sample's Delaunay cells that lie inside, chosen by a minimum cut that weighs each cell's side, as the outward directions of its vertices see it, against the area of the triangles between the two sides. No edge borders a hole and every triangle faces out. The outward directions are the input's point normals named Normals (as the Kernel MLS output has them), else minus its InsideDirection, else the classifier's; without any, the Cocone candidates come out with a warning. Open scans are closed along their convex hull. Replaces Manifold Surface and the long-edge pruning; costs about 1.2 KB per sample point more.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads (0 = every core).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Point Cloud Cleaning"/></Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="DelaunayMLSKernelSmoothing" class="vtkDelaunayKernelMLS" label="Delaunay Kernel MLS">
      <Documentation short_help="MLS projection of a point cloud with the Delaunay kernel of a preliminary surface."
                     long_help="MLS projection with the Delaunay kernel (stage 3 of Delaunay MLS).">
Projects every point near the preliminary surface onto a plane + quadratic fitted to its
spread, whose radius is the distance from its nearest surface vertex to that vertex's farthest
surface neighbour. Points beyond it are outliers. Input is the point cloud (ideally the
Classified Points, whose InsideDirection orients the normals); Surface is the Preliminary
Surface.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The point cloud to smooth.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The preliminary surface; its vtkOriginalPointIds name its vertices among the input points.</Documentation>
      </InputProperty>
      <OutputPort name="Smoothed Points" index="0"/>
      <OutputPort name="Smoothed Surface" index="1"/>
      <OutputPort name="Outliers" index="2"/>
      <IntVectorProperty name="SpreadMode" command="SetSpreadMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum"><Entry value="0" text="One Ring"/><Entry value="1" text="Ball"/></EnumerationDomain>
        <Documentation>Ball (default) or One Ring (the paper's literal spread).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpreadScale" command="SetSpreadScale" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.25" max="10"/>
        <Documentation>Multiply the spread radius by this factor when collecting ball spreads (default 1: the Delaunay radius itself; larger values smooth more and blur curved parts).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpreadCenter" command="SetSpreadCenter" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="At Point"/><Entry value="1" text="At Surface Vertex"/></EnumerationDomain>
        <Documentation>Centre of the spread ball of a non-surface point.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Kernel" command="SetKernel" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Box"/><Entry value="1" text="Gaussian"/></EnumerationDomain>
        <Documentation>Box (Delaunay kernel, default) or Gaussian.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepRule" command="SetKeepRule" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Near Any Surface Vertex"/><Entry value="1" text="Near Nearest Surface Vertex"/></EnumerationDomain>
        <Documentation>Which points are kept (default: near any surface vertex, the paper's rule).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PolynomialDegree" command="SetPolynomialDegree" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2"/>
        <Documentation>Degree of the height polynomial (default 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfPasses" command="SetNumberOfPasses" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="10"/>
        <Documentation>MLS passes (default 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumPointsQuadratic" command="SetMinimumPointsQuadratic" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="6" max="100"/>
        <Documentation>Smallest spread fitted with a quadratic (default 6).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumPointsPlane" command="SetMinimumPointsPlane" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="3" max="100"/>
        <Documentation>Smallest spread fitted at all (default 3).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusClamp" command="SetRadiusClamp" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Clamp spread radii to this multiple of the median (0 = off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ResidualThreshold" command="SetResidualThreshold" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Residual outlier test in robust deviations (0 = off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SameSideTolerance" command="SetSameSideTolerance" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>From the second pass on, fit each point only to the spread points whose last tangent plane passes within this many robust noise widths of it, so that the far side of a thin part or the other face of a sharp edge does not pull it (default 3; 0 = off, the paper's kernel).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SheetGapRatio" command="SetSheetGapRatio" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Two sheets in one spread (the faces of a thin part): when the spread's heights over the point's plane, in increasing order, jump by more than this factor past the nearest quarter, only the points below the jump are fitted (default 2; 0 = off, the paper's kernel; otherwise above 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SheetGapNoiseWidths" command="SetSheetGapNoiseWidths" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>The two-sheet test also splits at a smaller jump, above 1.5 times the height below it, when the jump is wider than this many estimated noise widths (default 0.75; 0 = the ratio alone; needs Sheet Gap Ratio). At low noise the far face of a thin part lies only a factor 1.5 to 2 above the near face's points; one noisy sheet never parts by that much. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSpreadSize" command="SetMaximumSpreadSize" number_of_elements="1" default_values="96" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Most points of a ball spread, the nearest to its centre (default 96; 0 = all).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpreadSizeNoiseFactor" command="SetSpreadSizeNoiseFactor" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Lower the spread cap to this factor times (noise / spacing) squared, never below Minimum Spread Size (default 20; 0 = the fixed Maximum Spread Size). Noise and spacing are estimated from the cloud (quadratic fits to the 128 nearest points of a sample), so a spread covers a disc of about 2.5 noise widths: few points where the noise is thin, which keeps thin parts and curvature, many where it is thick. The estimate and the cap used are in the field data of Smoothed Points (NoiseToSpacing, SpreadSizeCap).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KeepNoiseWidths" command="SetKeepNoiseWidths" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Keep, besides the points within the spread radius of a surface vertex, those within this many estimated noise widths of one (default 4; 0 = the spread radius alone, the paper). Where the noise is thick against the spacing, the tails of the noise band reach past the radius; points that close to the surface cannot be told from samples anyway. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumMoveNoiseWidths" command="SetMaximumMoveNoiseWidths" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop a kept point, to Outliers, when its fit moves it farther than this many estimated noise widths, or when it is not a surface vertex and lies that high over the fitted tangent planes of each of its three nearest surface vertices (default 4; 0 = off, the paper). A sample lies within a few noise widths of the surface it was taken from; an outlier that Keep Noise Widths or a long spread radius let in does not, even inside a group of outliers whose own fits hardly move them. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IsolatedMoveNoiseWidths" command="SetIsolatedMoveNoiseWidths" number_of_elements="1" default_values="3.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop, too, a kept point, to Outliers, when its fit moves it farther than this many local noise widths (read over fewer neighbours than the noise of Maximum Move Noise Widths, so curvature inflates them less) and it is isolated: its mean distance to its 5 nearest points exceeds 1.25 times that of every other point of its spread (default 3.5; 0 = off, the paper). A scattered outlier a few noise widths off the surface can stay under the limit of Maximum Move Noise Widths, and its fit lands it on the surface; a sample from the noise band's tail has spread mates nearly as sparse.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OverSurfaceVotes" command="SetOverSurfaceVotes" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="16"/>
        <Documentation>Drop a kept point, to Outliers, when its input position lies between Maximum Move Noise Widths and three times as many local noise widths (read over fewer neighbours than the noise of the move test, so curvature inflates them less) outside the oriented tangent planes of at least this many of its 16 nearest surface vertices, no farther sideways from each than above it, and its smoothed position still lies half that limit outside them (default 4; 0 = off, the paper). Such a point floats over the surface on its outer side, like a clustered group of outliers whose own surface vertices shelter it from the test of Maximum Move Noise Widths; the fit pulls it toward the surface, so its input height tells. Points higher up stand on the surface (the vegetation over an aerial scan's ground) and are not asked. Needs the inside directions of the ball classification.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LayerProbeVotes" command="SetLayerProbeVotes" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Drop a kept point, to Outliers, when its normal line passes, 3 to 12 local noise widths away on either side, within 2 widths of at least this many surface vertices of a denser sheet: each sees the point as far off its tangent plane as Over Surface Votes asks (on either side), and the point's spacing is 1.3 times theirs, 1.5 where the vertex faces away from it (default 3; 0 = off, the paper). In a dense cloud a clustered group of outliers becomes a sheet of the preliminary surface that shelters its own points from the over-surface test; the surface beneath lies along their normals. The two faces of a thin part lie so too, but are equally dense. The same number of surface vertices also looks along their own normals, 4 to 12 widths out, within 3 widths of the line: a point so seen by vertices of one side goes when it is 1.4 times sparser than their median (1.5 facing away) and a gap parts it from them, since a thick group's own normals tilt while the sheet's beneath do not. And it looks behind the point, 4 to 12 widths against its outward normal, within 2 widths or twice its spacing of the line and no farther from it than behind: a point goes when that many vertices there turn its way (normals within 53 degrees of its own, or of the mean of those turned its way by less when that many are and its own fit tilts), none turned away lies nearer, it is 1.15 times sparser than their median and a gap parts it from them. Behind a surface point lies the solid, whose far face turns the other way; behind a floating group lies the surface it floats over. Needs the inside directions of the ball classification.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumResidualNoiseWidths" command="SetMaximumResidualNoiseWidths" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Drop a kept point, to Outliers, when its last fit leaves an RMS residual above this many estimated noise widths (default 0 = off, the paper; 1.1 measured best on closed scans; needs Number Of Passes of 2 or more). The last pass fits the positions the pass before smoothed: a sheet of samples leaves a fraction of the noise (a median of 0.2 to 0.3 noise widths), a thick, sparse layer of outliers off the surface (a clustered group, a ghost layer) several times that; so do tree canopies in aerial scans, which is why it is off by default. The estimate is the field data EstimatedNoise of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DetailVarianceRatio" command="SetDetailVarianceRatio" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Keep detail the fits flatten (default 1.5; 0 = off, the paper). Where the offsets of a point's 64 nearest neighbours on the smoothed surface from their fits, along the normals, vary by more than this times the median over the cloud, the point keeps the excess share of its own offset instead of landing on its fit (a Wiener shrink). Noise varies alike everywhere; fine detail that a fit flattens varies more. Applies only where the estimated noise is below 1.3 spacings: there each fit spans many noise widths, so its bias can exceed the noise, while where the noise is wider the fits follow the detail and the excess comes from parts thinner than the noise.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WideFitNoiseWidths" command="SetWideFitNoiseWidths" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Fit wider spreads where the noise is thin (default 1; 0 = off, the paper). Where 1.6 times Minimum Spread Size is at least 1.2 times the spread floor (the local noise under about 0.75 spacings), every kept point is fitted again, every pass, to its 1.6 x Minimum Spread Size nearest kept points. After the outlier tests, which measure the narrow fits, it moves toward that wide fit by 1 - d / (this many local noise widths) of the way, d being how far apart the two land. On flat and gently curved parts the two agree and more points average more noise away; at detail the wide fit flattens it, they part and the narrow fit stays.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumSpreadSize" command="SetMinimumSpreadSize" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Fewest points of a ball spread, the nearest to its centre (default 20; 0 = off), raised where the noise is thick (Spread Floor Noise Factor).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpreadFloorNoiseFactor" command="SetSpreadFloorNoiseFactor" number_of_elements="1" default_values="34" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Raise Minimum Spread Size to this factor times the local noise over the spacing, by at most 60 % (default 34; 0 = the fixed floor). The local noise is read over fewer neighbours than the noise the spread cap follows, so curvature inflates it less: a detailed surface under thin noise keeps the floor its fine parts want, while a noise band about a spacing thick is averaged over more points. Above the limit the spread radius decides, since larger floors shrink parts as thin as a spread. The floor used is the field data SpreadSizeFloor of Smoothed Points.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RemoveFloatingPoints" command="SetRemoveFloatingPoints" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also remove smoothed points floating a few noise widths off a denser sheet facing the same way (default off; needs the InsideDirection array of the ball classifier).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DropOutliers" command="SetDropOutliers" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Remove outliers from Smoothed Points (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads (0 = every core).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Point Cloud Cleaning"/>
        <RepresentationType view="RenderView" type="Points" port="0"/>
        <RepresentationType view="RenderView" type="Points" port="2"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
