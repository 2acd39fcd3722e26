#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs everything a build and the tests need on Debian bookworm (as root),
# and unpacks the test data and the plain-VTK 9.1 host into build/.
#   Tools/setup.sh            ParaView host only (enough for the main job)
#   Tools/setup.sh --all      also the ground-truth meshes and the VTK 9.1 host
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
want_all=0
[ "${1:-}" = "--all" ] && want_all=1

# paraview-dev under-declares its dependencies: this is the set its CMake
# package needs for a plugin build, plus CGAL, Eigen and the test tools.
packages=(
  cmake ninja-build g++ clang-format paraview paraview-dev python3-paraview python3-numpy
  qtbase5-dev qttools5-dev qtxmlpatterns5-dev-tools libqt5svg5-dev libqt5x11extras5-dev
  libutfcpp-dev mpi-default-dev libhdf5-mpi-dev libavcodec-dev libavformat-dev libavutil-dev
  libswscale-dev libdouble-conversion-dev libexpat1-dev libfreetype6-dev libgl1-mesa-dev
  libgl2ps-dev libglew-dev libjpeg-dev libjsoncpp-dev liblz4-dev liblzma-dev libnetcdf-dev
  libpng-dev libtheora-dev libtiff-dev libxml2-dev zlib1g-dev libogg-dev libxt-dev libx11-dev
  libcgal-dev libeigen3-dev libtbb-dev libgmp-dev libmpfr-dev libboost-dev xvfb xauth
)
bash Tools/apt-install.sh "${packages[@]}"

if [ $want_all = 1 ]; then
  downloads="$root/build/downloads"
  mkdir -p "$downloads"
  # Ground-truth closed meshes from Debian's CGAL demo data.
  if [ ! -f "$root/build/testdata/meshes/bunny00.off" ]; then
    (cd "$downloads" && apt-get download -q libcgal-demo)
    rm -rf "$downloads/cgal-demo" && mkdir -p "$downloads/cgal-demo" "$root/build/testdata"
    dpkg-deb -x "$downloads"/libcgal-demo_*.deb "$downloads/cgal-demo"
    tar -xzf "$downloads/cgal-demo/usr/share/doc/libcgal-dev/data.tar.gz" -C "$downloads/cgal-demo"
    rm -rf "$root/build/testdata/meshes"
    cp -r "$downloads/cgal-demo/data/meshes" "$root/build/testdata/meshes"
  fi
  # Debian's VTK 9.1 conflicts with python3-paraview: unpack it into a private prefix.
  if [ ! -d "$root/build/vtk91/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1" ]; then
    (cd "$downloads" && apt-get download -q libvtk9-dev libvtk9.1 vtk9 python3-vtk9)
    rm -rf "$root/build/vtk91"
    for deb in "$downloads"/libvtk9-dev_*.deb "$downloads"/libvtk9.1_*.deb \
               "$downloads"/vtk9_*.deb "$downloads"/python3-vtk9_*.deb; do
      dpkg-deb -x "$deb" "$root/build/vtk91"
    done
  fi
fi
