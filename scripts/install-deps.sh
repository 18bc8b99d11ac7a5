#!/usr/bin/env bash
# Installs every Debian package loopscope needs to build, test and render.
# Idempotent: installs only what is missing, so `make paper` / `make test`
# stay fast on a machine that already has everything.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  nlohmann-json3-dev libcli11-dev libpugixml-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libosmesa6-dev libcairo2-dev libfreetype-dev libpng-dev fonts-dejavu-core
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev libx264-dev
  ffmpeg poppler-utils chromium
  clang libclang-rt-14-dev llvm
  slurm-wlm munge parallel
  libproj-dev libosmium2-dev libexpat1-dev libbz2-dev zlib1g-dev python3-osmnx
  help2man dpkg-dev file
)
# ffmpeg/ffprobe and pdftoppm are used only by tests, as independent checks; so is chromium,
# the real browser the report page and the loop videos' subtitles are opened in (headless,
# driven by tests/cli/browser_check.py over its DevTools pipe: nothing is downloaded). clang with
# its sanitizer and libFuzzer runtimes (libclang-rt-14-dev) builds the ASan/UBSan suite
# and the fuzzers that CI runs (make test-sanitize, make fuzz-smoke); llvm brings
# llvm-symbolizer so their reports name files and lines. slurm-wlm (slurmctld, slurmd and the
# client commands), munge and parallel run the cluster recipes in make test-slurm, which
# starts its own daemons: the services the packages install are not used.
# libproj-dev projects longitude/latitude networks to metres (sim/io/projection.h);
# libosmium2-dev (with expat, bzip2, zlib) reads OpenStreetMap files for `network import`;
# python3-osmnx is only the independent check its numbers were compared with
# (tests/sim/io/osm_import_test.cpp). help2man writes the man page from --help at build time; dpkg-dev's dpkg-shlibdeps (which needs file) computes
# the .deb's Depends (cmake/packaging.cmake).

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
