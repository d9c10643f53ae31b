#!/usr/bin/env bash
# Installs the Debian packages this package needs (idempotent; apt-get runs only when one is
# missing). With PMM_WITH_RENDERER=1 (scripts/demo.sh sets it) also f3d and xvfb, which the demo
# uses to render its pictures (it prints a notice and goes on without them).
set -euo pipefail
packages=(build-essential cmake libcgal-dev libeigen3-dev libboost-graph-dev libboost-test-dev
          libgmp-dev libmpfr-dev libcgal-demo libsuitesparse-dev libopenblas0-pthread
          doxygen)
optional=()
[ "${PMM_WITH_RENDERER:-0}" = 1 ] && optional=(f3d xvfb xauth)
missing=()
for p in "${packages[@]}" "${optional[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${packages[@]}"
  if [ ${#optional[@]} -gt 0 ]; then
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${optional[@]}" \
      || echo "setup: optional renderer (f3d, xvfb) not installed; pictures will be skipped" >&2
  fi
fi
