#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs those of the Debian packages named on the command line that are
# missing (as root). Stops, naming them, when the install would remove packages:
# ParaView's packages and Debian's VTK 9.1 conflict, for one.
#   Tools/apt-install.sh PACKAGE...
set -euo pipefail
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
export DEBIAN_FRONTEND=noninteractive
echo "apt-install: installing ${missing[*]}"
apt-get update -q
removed=$(apt-get install -s -q --no-install-recommends "${missing[@]}" | grep '^Remv' || true)
if [ -n "$removed" ]; then
  echo "apt-install: installing ${missing[*]} would remove packages; stopping" >&2
  echo "$removed" >&2
  exit 1
fi
apt-get install -y -q --no-install-recommends "${missing[@]}"
