# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the delaunaymls program. Each runs the program through RunCli.cmake,
# which checks the exit status, the messages and the files left behind;
# delaunaymls_cli_check asserts what the written files hold.

add_executable(delaunaymls_cli_check CliCheck.cxx)
target_link_libraries(delaunaymls_cli_check PRIVATE delaunaymls_cli VTK::IOPLY VTK::IOXML)

set(_cli_run "${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake")
set(_cli_data "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(_cli_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_cli_bunny "${DELAUNAYMLS_SHARED_DATA}/bun000.ply")
set(_cli_program "$<TARGET_FILE:delaunaymls>")
set(_cli_check "$<TARGET_FILE:delaunaymls_cli_check>")

# delaunaymls_cli_test(NAME [ARGS ...] [EXPECT success|failure|usage] ...)
# runs delaunaymls ARGS in work/NAME (emptied first unless DIR names the
# folder of a fixture). THEN/THEN2 are checker command lines run afterwards.
function(delaunaymls_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "ONE_LINE_ERROR;STDOUT_EMPTY;PREFIXED;SKIP_IF_ROOT"
    "EXPECT;DIR;SETUP;UNREADABLE"
    "ARGS;STDOUT_HAS;STDERR_HAS;STDERR_LACKS;EXISTS;ABSENT;THEN;THEN2;COPY;REQUIRES")
  if (NOT arg_EXPECT)
    set(arg_EXPECT success)
  endif ()
  set(clean 1)
  set(dir "${_cli_work}/${name}")
  if (arg_DIR)
    set(dir "${_cli_work}/${arg_DIR}")
    set(clean 0)
  endif ()
  set(defines)
  foreach (key IN ITEMS ARGS STDOUT_HAS STDERR_HAS STDERR_LACKS EXISTS ABSENT COPY)
    list(JOIN arg_${key} "|" joined)
    list(APPEND defines "-D${key}=${joined}")
  endforeach ()
  foreach (key IN ITEMS THEN THEN2)
    if (arg_${key})
      list(JOIN arg_${key} "|" joined)
      list(APPEND defines "-D${key}=${_cli_check}|${joined}")
    endif ()
  endforeach ()
  foreach (flag IN ITEMS ONE_LINE_ERROR STDOUT_EMPTY PREFIXED SKIP_IF_ROOT)
    if (arg_${flag})
      list(APPEND defines "-D${flag}=1")
    endif ()
  endforeach ()
  if (arg_UNREADABLE)
    list(APPEND defines "-DUNREADABLE=${arg_UNREADABLE}")
  endif ()
  list(JOIN arg_ARGS "|" joined)
  add_test(NAME cli.${name}
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${_cli_program}|${joined}" "-DWORKDIR=${dir}"
      "-DCLEAN=${clean}" "-DEXPECT=${arg_EXPECT}" ${defines} -P "${_cli_run}")
  if (arg_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP "${arg_SETUP}")
  endif ()
  if (arg_REQUIRES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "${arg_REQUIRES}")
  endif ()
  if (arg_SKIP_IF_ROOT)
    set_tests_properties(cli.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "file permissions do not apply, skipped")
  endif ()
endfunction()

# delaunaymls_cli_assert(NAME DIR FIXTURES ARGS...) runs the checker alone.
function(delaunaymls_cli_assert name dir fixtures)
  add_test(NAME cli.${name} COMMAND delaunaymls_cli_check ${ARGN}
    WORKING_DIRECTORY "${_cli_work}/${dir}")
  if (fixtures)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "${fixtures}")
  else ()
    file(MAKE_DIRECTORY "${_cli_work}/${dir}")
  endif ()
endfunction()

# ---------------------------------------------------------------------------
# Command line

delaunaymls_cli_test(help ARGS --help
  STDOUT_HAS "usage: delaunaymls INPUT -o OUTPUT" --output --outliers --surface
    --preliminary-surface --final-surface --balls --force --quiet --rho --k-neighbors
    --big-ball-rule --theta-ff --theta-if --no-traverse-sparse-cells --outlier-spacing-factor
    --triangulate-sparse-points --keep-outliers --sample-side --cocone-angle --maximum-edge-factor --spread --spread-center
    --kernel --keep-rule --degree --passes --min-points-quadratic --min-points-plane
    --radius-clamp --residual-threshold --maximum-spread-size --threads --help --version
    "(default 1.5)" "(default inner)" "(default any)" "Exit status")
delaunaymls_cli_test(version ARGS --version STDOUT_HAS "delaunaymls ${PROJECT_VERSION} (VTK ")
# The program restarts itself with glibc's huge pages for malloc unless the
# environment already sets GLIBC_TUNABLES (even empty), which it keeps.
delaunaymls_cli_test(huge_pages ARGS --version
  STDOUT_HAS "malloc: transparent huge pages, GLIBC_TUNABLES=glibc.malloc.hugetlb=1")
set_tests_properties(cli.huge_pages PROPERTIES ENVIRONMENT_MODIFICATION "GLIBC_TUNABLES=unset:")
delaunaymls_cli_test(own_tunables ARGS --version STDOUT_HAS "malloc: the C library's defaults")
set_tests_properties(cli.own_tunables PROPERTIES ENVIRONMENT "GLIBC_TUNABLES=")
delaunaymls_cli_test(no-arguments EXPECT usage ONE_LINE_ERROR STDERR_HAS "no input file")
delaunaymls_cli_test(no-output ARGS "${_cli_data}/cloud_le.ply" EXPECT usage ONE_LINE_ERROR
  STDERR_HAS "no output file")
delaunaymls_cli_test(unknown-option ARGS "${_cli_data}/cloud_le.ply" -o out.ply --frobnicate
  EXPECT usage ONE_LINE_ERROR STDERR_HAS "unknown option '--frobnicate'" ABSENT out.ply)
delaunaymls_cli_test(missing-value ARGS "${_cli_data}/cloud_le.ply" -o out.ply --rho
  EXPECT usage ONE_LINE_ERROR STDERR_HAS "--rho: needs a value" ABSENT out.ply)
delaunaymls_cli_test(two-inputs ARGS "${_cli_data}/cloud_le.ply" "${_cli_data}/cloud_be.ply"
  -o out.ply EXPECT usage ONE_LINE_ERROR STDERR_HAS "more than one input" ABSENT out.ply)
delaunaymls_cli_test(flag-with-value ARGS "${_cli_data}/cloud_le.ply" -o out.ply --keep-outliers=1
  EXPECT usage ONE_LINE_ERROR STDERR_HAS "--keep-outliers: takes no value" ABSENT out.ply)

# Invalid parameters: NAME OPTION VALUE MESSAGE. They are refused before the
# input is read.
foreach (_case IN ITEMS
    "rho-zero|--rho|0|--rho: must be > 0"
    "rho-negative|--rho|-1|--rho: must be > 0"
    "rho-nan|--rho|nan|--rho: expects a finite number"
    "rho-inf|--rho|inf|--rho: expects a finite number"
    "rho-suffix|--rho|1.5x|--rho: '1.5x' is not a number"
    "rho-empty|--rho=||--rho: '' is not a number"
    "rho-huge|--rho|1e999|--rho: '1e999' is out of the range"
    "k-neighbors-zero|--k-neighbors|0|--k-neighbors: must be >= 1"
    "k-neighbors-fraction|--k-neighbors|2.5|--k-neighbors: '2.5' is not an integer"
    "k-neighbors-overflow|--k-neighbors|99999999999999999999|--k-neighbors: '99999999999999999999' is out of range"
    "k-neighbors-int-range|--k-neighbors|3000000000|--k-neighbors: must be >= 1"
    "theta-ff-180|--theta-ff|180|--theta-ff: must be in (0, 180)"
    "theta-if-zero|--theta-if|0|--theta-if: must be in (0, 90)"
    "cocone-angle-90|--cocone-angle|90|--cocone-angle: must be in (0, 90)"
    "spacing-below-one|--outlier-spacing-factor|0.5|--outlier-spacing-factor: must be >= 1"
    "edge-factor-negative|--maximum-edge-factor|-1|--maximum-edge-factor: must be >= 0"
    "degree-three|--degree|3|--degree: must be in [0, 2]"
    "passes-zero|--passes|0|--passes: must be in [1, 100]"
    "min-quadratic-five|--min-points-quadratic|5|--min-points-quadratic: must be >= 6"
    "min-plane-two|--min-points-plane|2|--min-points-plane: must be >= 3"
    "radius-clamp-half|--radius-clamp|0.5|--radius-clamp: must be 0 or >= 1"
    "residual-negative|--residual-threshold|-0.1|--residual-threshold: must be >= 0"
    "spread-size-five|--maximum-spread-size|5|--maximum-spread-size: must be 0 or in [6, 1000000]"
    "threads-negative|--threads|-1|--threads: must be in [0, 4096]"
    "big-ball-rule-word|--big-ball-rule|some|--big-ball-rule: expects all or any"
    "sample-side-number|--sample-side|0|--sample-side: expects inner or outer"
    "spread-word|--spread|disc|--spread: expects one-ring or ball"
    "kernel-word|--kernel|cubic|--kernel: expects box or gaussian"
    "labeling-word|--labeling|power|--labeling: expects walk or confidence"
    "sparse-sample-half|--sparse-sample-factor|0.5|--sparse-sample-factor: must be 0 or >= 1"
    "edge-spacing-negative|--edge-spacing-factor|-2|--edge-spacing-factor: must be >= 0"
    "component-above-one|--minimum-component-fraction|1.5|--minimum-component-fraction: must be in [0, 1]"
    "spread-scale-tiny|--spread-scale|0.1|--spread-scale: must be in [0.25, 10]")
  string(REPLACE "|" ";" _fields "${_case}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _option)
  list(GET _fields 2 _value)
  list(GET _fields 3 _message)
  if (_option MATCHES "=$")
    set(_option_args "${_option}${_value}")
  else ()
    set(_option_args "${_option}" "${_value}")
  endif ()
  delaunaymls_cli_test(invalid.${_name} ARGS "${_cli_data}/cloud_le.ply" -o out.ply ${_option_args}
    EXPECT usage ONE_LINE_ERROR STDERR_HAS "${_message}" ABSENT out.ply)
endforeach ()

# ---------------------------------------------------------------------------
# Reading

# The same cloud as ASCII, little- and big-endian PLY, with an element before
# the vertices and faces after them, reads identically.
delaunaymls_cli_assert(read.ascii-equals-binary read "" same
  "${_cli_data}/cloud_ascii.ply" "${_cli_data}/cloud_le.ply")
delaunaymls_cli_assert(read.big-equals-little-endian read "" same
  "${_cli_data}/cloud_be.ply" "${_cli_data}/cloud_le.ply")
delaunaymls_cli_assert(read.ply-properties read "" array "${_cli_data}/cloud_be.ply"
  Normals:3 Colors:3 intensity:1 confidence:1 label:1)
delaunaymls_cli_assert(read.csv read "" same-points "${_cli_data}/cloud.csv" "${_cli_data}/cloud_le.ply")
delaunaymls_cli_assert(read.csv-columns read "" array "${_cli_data}/cloud.csv" intensity:1)
delaunaymls_cli_assert(read.csv-byte-order-mark read "" points "${_cli_data}/bom.csv" 4)
delaunaymls_cli_assert(read.legacy-vtk read "" same-points "${_cli_data}/cloud.vtk"
  "${_cli_data}/cloud_le.ply")
delaunaymls_cli_assert(read.roundtrip-ply read "" roundtrip "${_cli_data}/cloud_be.ply" .ply)
delaunaymls_cli_assert(read.roundtrip-xyz read "" roundtrip "${_cli_data}/cloud_be.ply" .xyz)
if (EXISTS "${_cli_bunny}")
  # bun000.ply has a range_grid element of lists after its vertices.
  delaunaymls_cli_assert(read.bunny-count read "" points "${_cli_bunny}" 40256)
  delaunaymls_cli_assert(read.bunny-agrees-with-vtkPLYReader read "" vtkply "${_cli_bunny}")
endif ()

# Hostile files: NAME FILE MESSAGE. Each is refused with one line, no crash,
# no output and no allocation beyond the size of the file.
foreach (_case IN ITEMS
    "truncated|hostile_truncated.ply|declares 100 'vertex' elements, more than the 600 bytes"
    "huge-count|hostile_huge_count.ply|declares 1000000000000 'vertex' elements"
    "huge-count-ascii|hostile_huge_count_ascii.ply|declares 1000000000000 'vertex' elements"
    "count-overflow|hostile_count_overflow.ply|not a non-negative integer below 2^64"
    "unknown-type|hostile_bad_type.ply|unknown property type 'float16'"
    "ascii-too-few-values|hostile_ascii_short.ply|line 10 ('vertex' element 2): expected 3 values, found 2"
    "ascii-too-many-values|hostile_ascii_long.ply|line 9 ('vertex' element 1): more values than the 3 properties"
    "empty-ply|hostile_empty.ply|the file is empty"
    "ascii-header-binary-body|hostile_ascii_binary_body.ply|binary bytes where the header"
    "binary-header-ascii-body|hostile_binary_text_body.ply|the data is ASCII text"
    "no-end-header|hostile_no_end_header.ply|no end_header"
    "list-longer-than-file|hostile_list_lie.ply|the file ends inside 'face' element 0 of 1"
    "negative-list-length|hostile_negative_list.ply|negative length -1"
    "not-ply|hostile_not_ply.ply|not a PLY file"
    "no-z|hostile_no_z.ply|no scalar property 'z'"
    "unknown-keyword|hostile_unknown_keyword.ply|unknown header keyword 'colour'"
    "xyz-ragged|hostile_ragged.xyz|line 3: expected 3 values like line 1, found 4"
    "xyz-two-columns|hostile_two_columns.xyz|expected at least 3 values"
    "xyz-garbage|hostile_garbage.xyz|line 2: '1.5x' is not a number"
    "xyz-empty|hostile_empty.xyz|the file is empty"
    "vtp-broken|hostile_broken.vtp|hostile_broken.vtp"
    "image-not-point-set|image.vtk|which is not a point set")
  string(REPLACE "|" ";" _fields "${_case}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _file)
  list(GET _fields 2 _message)
  delaunaymls_cli_test(hostile.${_name} ARGS "${_cli_data}/${_file}" -o out.ply --outliers out.vtp
    EXPECT failure ONE_LINE_ERROR STDERR_HAS "${_message}" ABSENT out.ply out.vtp)
endforeach ()

delaunaymls_cli_test(input.directory ARGS "${_cli_data}" -o out.ply
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "is a directory" ABSENT out.ply)
delaunaymls_cli_test(input.missing ARGS "${_cli_data}/no_such_cloud.ply" -o out.ply
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "cannot read" "no such file" ABSENT out.ply)
delaunaymls_cli_test(input.unreadable ARGS locked.ply -o out.ply
  COPY "${_cli_data}/cloud_le.ply>locked.ply" UNREADABLE locked.ply SKIP_IF_ROOT
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "cannot read" "permission denied" ABSENT out.ply)
delaunaymls_cli_test(input.unknown-extension ARGS "${_cli_data}/generate.py" -o out.ply
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "cannot tell the format" ABSENT out.ply)

# ---------------------------------------------------------------------------
# Writing

delaunaymls_cli_test(output.refuse-input ARGS in.ply -o ./in.ply COPY "${_cli_data}/cloud_le.ply>in.ply"
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "is the input file" "--force"
  THEN same in.ply "${_cli_data}/cloud_le.ply")
delaunaymls_cli_test(output.force-input ARGS in.ply -o ./in.ply --force
  COPY "${_cli_data}/cloud_le.ply>in.ply"
  THEN array in.ply vtkOriginalPointIds SpreadRadius THEN2 points-between in.ply 300 408)
delaunaymls_cli_test(output.same-file-twice ARGS "${_cli_data}/cloud_le.ply" -o a.ply --outliers ./a.ply
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "is also the file of -o" ABSENT a.ply)
delaunaymls_cli_test(output.missing-folder ARGS "${_cli_data}/cloud_le.ply" -o nowhere/out.ply
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "does not exist")
delaunaymls_cli_test(output.unknown-extension ARGS "${_cli_data}/cloud_le.ply" -o out.las
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "cannot tell the format" ABSENT out.las)
delaunaymls_cli_test(output.surface-as-text ARGS "${_cli_data}/cloud_le.ply" -o out.ply --surface s.xyz
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "cannot hold a surface" ABSENT out.ply s.xyz)
delaunaymls_cli_test(output.is-directory ARGS "${_cli_data}/cloud_le.ply" -o "${_cli_data}"
  EXPECT failure ONE_LINE_ERROR STDERR_HAS "cannot tell the format")
# An existing output is replaced on success and left alone on failure.
delaunaymls_cli_test(output.replaces-existing ARGS "${_cli_data}/cloud_le.ply" -o out.ply
  COPY "${_cli_data}/cloud_ascii.ply>out.ply" THEN array out.ply vtkOriginalPointIds)
delaunaymls_cli_test(output.kept-on-failure ARGS "${_cli_data}/hostile_truncated.ply" -o out.ply
  COPY "${_cli_data}/cloud_ascii.ply>out.ply" EXPECT failure ONE_LINE_ERROR
  THEN same out.ply "${_cli_data}/cloud_ascii.ply")

# ---------------------------------------------------------------------------
# Runs on the small sphere

delaunaymls_cli_test(cloud.ply-to-vtp ARGS "${_cli_data}/cloud_be.ply" -o out.vtp --outliers outliers.vtp
  STDOUT_HAS "points read:" "outliers removed:" "classification:" "surface:" "smoothing:"
    "reading:" "writing:" "output:" "out.vtp"
  EXISTS out.vtp outliers.vtp
  THEN covers "${_cli_data}/cloud_be.ply" out.vtp outliers.vtp
  THEN2 array out.vtp Colors:3 intensity confidence label vtkOriginalPointIds SpreadRadius Normals:3)
delaunaymls_cli_test(cloud.non-finite ARGS "${_cli_data}/cloud_nan.xyz" -o out.ply --outliers outliers.ply
  STDOUT_HAS "non-finite dropped:   3"
  THEN covers "${_cli_data}/cloud_nan.xyz" out.ply outliers.ply)
delaunaymls_cli_test(cloud.legacy-to-csv ARGS "${_cli_data}/cloud.vtk" -o out.CSV
  THEN points-between out.CSV 300 408)
delaunaymls_cli_test(cloud.quiet ARGS "${_cli_data}/cloud_le.ply" -q -o out.vtk STDOUT_EMPTY
  THEN points-between out.vtk 300 408)
delaunaymls_cli_test(cloud.parameters ARGS "${_cli_data}/cloud_le.ply" -o out.ply --rho 2
  --k-neighbors 8 --big-ball-rule any --theta-ff 12 --theta-if 6 --no-traverse-sparse-cells
  --outlier-spacing-factor 4 --triangulate-sparse-points --sample-side inner --cocone-angle 30 --maximum-edge-factor 5
  --spread one-ring --spread-center surface-vertex --kernel gaussian --keep-rule any --degree 1
  --passes 3 --min-points-quadratic 8 --min-points-plane 4 --radius-clamp 3
  --residual-threshold 4 --maximum-spread-size 60 --threads 2 --balls balls.vtp --labeling confidence
  --sparse-sample-factor 4 --edge-spacing-factor 5 --minimum-component-fraction 0.1 --spread-scale 1.2 --manifold-surface
  EXISTS out.ply balls.vtp THEN array balls.vtp Radius BallLabel)
# Warnings of the filter reach the user as single lines: coplanar points
# cannot be smoothed and are passed through.
delaunaymls_cli_test(cloud.warning-one-line ARGS "${_cli_data}/plane.xyz" -o out.ply
  PREFIXED STDERR_HAS "delaunaymls: warning: "
  STDERR_LACKS "Warning: In" "vtkDelaunayMLSSmoothing (0x" "ERROR"
  THEN points out.ply 225)

# ---------------------------------------------------------------------------
# An aerial LiDAR scene (Debian's libcgal-demo b9.ply, 22,300 points: ground,
# buildings, trees): an open surface of several pieces. The trees and the roofs
# cut by the scene's border are pieces of their own, far smaller than the
# ground; they are sampled like it and must be kept (measured: 96 removed;
# dropping every small piece removed 1,822, 8 %). The sparse-layer test takes
# 76 more, vegetation and walls 1.5 times sparser than the ground or roof
# within 10 noise widths of them: 245 removed, 98.9 % kept. With the
# defaults of ed59f5b 259 go (98.8 % kept): 178 without the sparse-layer test,
# 257 without the over-surface test (the vegetation stands higher over the
# ground than the 12 local noise widths that test asks), 259 without the
# layer probe.

set(_cli_aerial "${DELAUNAYMLS_TEST_DATA}/meshes/b9.ply")
if (EXISTS "${_cli_aerial}")
  delaunaymls_cli_test(aerial.ply ARGS "${_cli_aerial}" -o out.ply --outliers outliers.ply
    DIR aerial SETUP cli_aerial STDOUT_HAS "points read:          22300")
  delaunaymls_cli_assert(aerial.keeps-98.5-percent aerial cli_aerial points-between out.ply 21966
    22300)
  delaunaymls_cli_assert(aerial.every-point-once aerial cli_aerial covers "${_cli_aerial}" out.ply
    outliers.ply)
else ()
  message(STATUS "DelaunayMLS: ${_cli_aerial} not found, the cli.aerial tests are left out")
endif ()

# ---------------------------------------------------------------------------
# Runs on the raw bunny scan

if (EXISTS "${_cli_bunny}")
  delaunaymls_cli_test(bunny.ply ARGS "${_cli_bunny}" -o out.ply --outliers outliers.ply
    --surface surface.ply --preliminary-surface preliminary.vtp --final-surface final.ply
    DIR bunny SETUP cli_bunny PREFIXED
    STDOUT_HAS "points read:          40256" "out.ply"
    EXISTS out.ply outliers.ply surface.ply preliminary.vtp final.ply)
  delaunaymls_cli_assert(bunny.ply.arrays bunny cli_bunny array out.ply vtkOriginalPointIds
    SpreadRadius SpreadSize FitDegree OnPreliminarySurface Normals:3)
  delaunaymls_cli_assert(bunny.ply.every-point-once bunny cli_bunny covers "${_cli_bunny}"
    out.ply outliers.ply)
  delaunaymls_cli_assert(bunny.ply.outliers-at-input bunny cli_bunny at-input "${_cli_bunny}"
    outliers.ply)
  delaunaymls_cli_assert(bunny.ply.vtkPLYReader bunny cli_bunny vtkply out.ply)
  delaunaymls_cli_assert(bunny.ply.roundtrip bunny cli_bunny roundtrip out.ply .ply)
  delaunaymls_cli_assert(bunny.surface bunny cli_bunny cells surface.ply 1000)
  delaunaymls_cli_assert(bunny.preliminary-surface bunny cli_bunny cells preliminary.vtp 1000)
  delaunaymls_cli_assert(bunny.final-surface bunny cli_bunny cells final.ply 1000)

  delaunaymls_cli_test(bunny.vtp ARGS "${_cli_bunny}" -o out.vtp DIR bunny-vtp SETUP cli_bunny_vtp
    EXISTS out.vtp THEN xml-binary out.vtp)
  delaunaymls_cli_test(bunny.xyz ARGS "${_cli_bunny}" -o out.XYZ DIR bunny-xyz SETUP cli_bunny_xyz
    EXISTS out.XYZ THEN array out.XYZ Column4 Column5 Column6)
  # The three formats hold the same result.
  delaunaymls_cli_assert(bunny.vtp-equals-ply bunny "cli_bunny;cli_bunny_vtp" same out.ply
    ../bunny-vtp/out.vtp)
  delaunaymls_cli_assert(bunny.xyz-equals-ply bunny "cli_bunny;cli_bunny_xyz" same-points out.ply
    ../bunny-xyz/out.XYZ)

  delaunaymls_cli_test(bunny.keep-outliers ARGS "${_cli_bunny}" -o all.ply --keep-outliers -q
    STDOUT_EMPTY THEN covers "${_cli_bunny}" all.ply THEN2 array all.ply Outlier)
  # A real scan's quantized coordinates tie many of Cocone's candidates: the
  # manifold surface's greedy choice must not depend on the thread count.
  foreach (_threads IN ITEMS 1 2)
    delaunaymls_cli_test(bunny.manifold-threads-${_threads} ARGS "${_cli_bunny}" -o out.ply
      --preliminary-surface manifold.vtp --manifold-surface --final-surface final.vtp
      --threads ${_threads} -q
      DIR bunny-manifold-${_threads} SETUP cli_bunny_manifold_${_threads}
      EXISTS manifold.vtp final.vtp)
  endforeach ()
  delaunaymls_cli_assert(bunny.manifold-same-for-threads bunny-manifold-1
    "cli_bunny_manifold_1;cli_bunny_manifold_2" same-cells manifold.vtp
    ../bunny-manifold-2/manifold.vtp)
  delaunaymls_cli_assert(bunny.final-surface-same-for-threads bunny-manifold-1
    "cli_bunny_manifold_1;cli_bunny_manifold_2" same-cells final.vtp
    ../bunny-manifold-2/final.vtp)
else ()
  message(STATUS "DelaunayMLS: ${_cli_bunny} not found, the cli.bunny tests are left out")
endif ()
