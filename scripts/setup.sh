#!/usr/bin/env bash
# Installs the Debian packages hoikit needs (only those missing), then configures and
# builds hoikit with CMake and Ninja into build/. Idempotent: a second run installs
# nothing and only rebuilds what changed. Nothing is downloaded from outside the
# distribution's package registry, except the hand models' npm package (pinned and
# hash-checked by tools/models/fetch_and_convert.sh, which converts them once).
#
# SETUP_FOR=demo (what `make demo` uses) installs only what building and running the
# hoikit program needs, builds only its target, and makes no models (the demo uses
# none): on a bare machine that is the difference between a few minutes and a quarter
# of an hour (docs/build.md). The default, SETUP_FOR=all, is what `make test` and CI
# need: every package, every target, the models.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libopencv-dev libceres-dev libtbb-dev libnanoflann-dev
  libserialport-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libjpeg-dev libpng-dev  # io/base/image_file decodes JPEG and PNG itself
  libssl-dev  # io/dataset/file_sha256: the dataset manifest's SHA-256 digests
  libsimdjson-dev  # io/base/json_stream: FreiHAND-sized evaluation files at memory speed
  zlib1g-dev  # io/calibration/board_print: the CRC of the PNG pHYs chunk
)
# Only for the tests, the Python module, the models and the fuzzers.
TEST_PACKAGES=(
  pybind11-dev python3-pybind11 python3-dev  # python/: `import hoikit` (docs/python.md)
  python3-opencv  # python/tests: projection against cv2.projectPoints (skipped without it)
  python3-flatbuffers python3-onnx python3-numpy  # tools/models: TFLite -> ONNX
  opencv-doc  # OpenCV's real stereo chessboard images, for pipeline_real_images_test
  clang-14 libclang-rt-14-dev  # only for `make fuzz` (libFuzzer; docs/fuzzing.md)
  chromium  # only for cli.report: the HTML report rendered in a headless browser
  slurm-client slurmctld slurmd munge  # hoikit batch --slurm and its one-node test cluster
)

SETUP_FOR=${SETUP_FOR:-all}
case "$SETUP_FOR" in
  demo) ;;
  all) PACKAGES+=("${TEST_PACKAGES[@]}") ;;
  *) echo "setup: SETUP_FOR must be demo or all, not '$SETUP_FOR'" >&2; exit 2 ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}
WERROR=OFF
[ -n "${CI:-}" ] && WERROR=ON
# ccache, when installed, makes a second clone's build nearly free (docs/build.md).
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# The Python module needs pybind11 and python3-dev, which the demo does not install; a
# build tree configured for the demo is switched back on by the full setup.
PYTHON=ON
[ "$SETUP_FOR" = demo ] && PYTHON=OFF
# Unity builds (16 sources to a translation unit, docs/build.md) cut a cold build's CPU
# but recompile a file's 15 neighbours with it, and ccache cannot share their objects
# between clones (the unity files name the sources by absolute path). So they are for a
# build tree that is built once, from nothing: the demo's. UNITY=ON or OFF chooses for
# a new build tree.
UNITY=${UNITY:-}
if [ -z "$UNITY" ]; then
  UNITY=OFF
  [ "$SETUP_FOR" = demo ] && UNITY=ON
fi
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DHOIKIT_WERROR="$WERROR" \
    -DHOIKIT_PYTHON="$PYTHON" -DCMAKE_UNITY_BUILD="$UNITY" "${LAUNCHER[@]}"
elif [ "$PYTHON" = ON ] && grep -q '^HOIKIT_PYTHON:BOOL=OFF' "$BUILD_DIR/CMakeCache.txt"; then
  cmake "$BUILD_DIR" -DHOIKIT_PYTHON=ON
fi
if [ "$SETUP_FOR" = demo ]; then
  cmake --build "$BUILD_DIR" --target hoikit
  exit 0
fi
cmake --build "$BUILD_DIR"

# The hand detector's models (hoikit hands detect): MediaPipe's, fetched with npm and
# converted to ONNX once, cached in the build tree (tools/models/README.md).
if ! tools/models/fetch_and_convert.sh "$BUILD_DIR/models"; then
  echo "setup: the hand models could not be made; \`make models\` retries" >&2
  [ -z "${CI:-}" ] || exit 1
fi
