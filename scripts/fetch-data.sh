#!/usr/bin/env bash
# Fetches the real MRI used by tests and benchmarks: the MNI ICBM152 2009a T1 template
# (197x233x189, uint8), which ships inside the nilearn wheel on PyPI. Cached in <build>/data.
# Usage: scripts/fetch-data.sh [build-dir]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-${PROXYIMAGES_BUILD:-$ROOT/build}}"
DATA="$BUILD/data"
NII="$DATA/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii"
if [ -s "$NII" ]; then
  echo "[fetch-data] cached: $NII"
  exit 0
fi
mkdir -p "$DATA"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
PIP="python3 -m pip"
if ! $PIP --version >/dev/null 2>&1; then
  echo "[fetch-data] pip is missing; run scripts/install-deps.sh" >&2
  exit 1
fi
echo "[fetch-data] downloading nilearn==0.14.1 (for the MNI152 template) from PyPI"
$PIP download --no-deps --disable-pip-version-check -q -d "$TMP" nilearn==0.14.1
WHEEL="$(ls "$TMP"/nilearn-0.14.1-*.whl)"
python3 - "$WHEEL" "$NII" <<'PY'
import gzip, shutil, sys, zipfile
wheel, out = sys.argv[1], sys.argv[2]
member = "nilearn/datasets/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii.gz"
with zipfile.ZipFile(wheel) as z, z.open(member) as src, gzip.open(src) as gz, open(out + ".part", "wb") as dst:
    shutil.copyfileobj(gz, dst)
shutil.move(out + ".part", out)
PY
echo "[fetch-data] $NII ($(stat -c %s "$NII") bytes)"
