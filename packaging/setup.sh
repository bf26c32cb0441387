#!/usr/bin/env bash
# Gait Studio's one-command setup for a fresh Debian 12 machine.
#   packaging/setup.sh run    install what is missing, build, start the studio
#   packaging/setup.sh test   install what is missing, build, run all tests (as CI does)
#   packaging/setup.sh deps   only install the Debian packages
# Environment: BUILD_DIR (default build/release), JOBS (default 2), TEST_EXCLUDE (labels the
# test mode leaves out, default long; CI's .ci/run adds fuzz, which it runs in its clang tree).
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-test}
BUILD_DIR=${BUILD_DIR:-build/release}
JOBS=${JOBS:-2}
TEST_EXCLUDE=${TEST_EXCLUDE:-long}

PACKAGES=(
    build-essential cmake ninja-build pkg-config git
    qt6-base-dev libqt6opengl6-dev qt6-serialport-dev libgl-dev
    libqcustomplot-dev libode-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
    libosmesa6-dev libegl-dev libpng-dev
    libpagmo-dev libceres-dev
    libopenmpi-dev openmpi-bin
    clang libclang-rt-14-dev xvfb xauth
    help2man appstream desktop-file-utils shared-mime-info python3
    qt6-svg-dev
    libmujoco-dev
)

install_packages() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -eq 0 ]; then
        echo "setup: all Debian packages present"
        return
    fi
    echo "setup: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# A new build folder is generated for Ninja, which schedules the whole build as one graph
# (Make works target by target); an existing folder keeps the generator it was made with.
generator() {
    [ -f "$1/CMakeCache.txt" ] || echo "-GNinja"
}

build() {
    cmake -S . -B "$BUILD_DIR" $(generator "$BUILD_DIR") -DCMAKE_BUILD_TYPE=Release -DGS_WERROR=ON
    cmake --build "$BUILD_DIR" -j"$JOBS"
}

case "$mode" in
deps)
    install_packages
    ;;
run)
    install_packages
    build
    exec "$BUILD_DIR/app/studio/gaitstudio"
    ;;
test)
    install_packages
    build
    cd "$BUILD_DIR"
    ctest --output-on-failure -j"$JOBS" -LE "$TEST_EXCLUDE" --timeout 1200
    ;;
*)
    echo "usage: $0 run|test|deps" >&2
    exit 2
    ;;
esac
