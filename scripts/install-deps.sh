#!/usr/bin/env bash
# Installs every Debian bookworm package that ProxyImages needs to build, test and run.
# Safe to run repeatedly: it installs only what is missing.
set -euo pipefail

PACKAGES=(
  # ParaView 5.11 with its bundled VTK
  paraview paraview-dev python3-paraview
  # what find_package(ParaView) needs on a fresh bookworm
  cmake ninja-build g++ qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools
  libqt5x11extras5-dev libqt5opengl5-dev libxml2-dev libexpat1-dev libeigen3-dev libavcodec-dev
  libavformat-dev libavutil-dev libswscale-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev
  libhdf5-mpi-dev libjpeg-dev liblz4-dev liblzma-dev mpi-default-dev libnetcdf-dev libpng-dev
  libpython3-dev libtheora-dev libtiff-dev libx11-dev zlib1g-dev libdouble-conversion-dev
  libutfcpp-dev python3-mpi4py python3-numpy libboost-dev libxt-dev libgl-dev
  # maths, images, headless GL
  libglm-dev libopenexr-dev libopenimageio-dev libegl-dev libepoxy-dev
  # EXR bundle tools (exrheader, oiiotool) and OpenImageIO for pvpython (PNG views, metrics)
  openexr openimageio-tools python3-openimageio
  # running GL tests without a display
  xvfb xauth libgl1-mesa-dri
  # data download (pip) and unpacking
  python3-pip unzip ca-certificates pkg-config
  # the client-server test runs pvserver in a loopback-only network namespace (ip, unshare)
  iproute2 util-linux
  # plots and colour maps in benchmarks and documentation pictures
  python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "[install-deps] all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "[install-deps] installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
