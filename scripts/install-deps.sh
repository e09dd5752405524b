#!/usr/bin/env bash
# Installs every build and test dependency of areal on Debian 12, from Debian's own archive.
#
# Idempotent: it asks dpkg which packages are already installed and calls apt-get only for
# the missing ones, so on a machine that has them all it is a quick no-op (no network, no
# root needed). `apt-get update` runs only when the package lists are empty or an install
# from the present lists fails (a fresh machine, or stale lists).
#
# Usage: scripts/install-deps.sh [--check]
#   --check   only report what is missing; exit 1 if anything is.
set -euo pipefail

PACKAGES=(
    # toolchain
    build-essential cmake ninja-build pkg-config git binutils clang-format
    # packer: image I/O, EXR, exact geometry, XML/JSON/CLI parsing, threads
    libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev
    libcgal-dev libpugixml-dev nlohmann-json3-dev libcli11-dev libtbb-dev libssl-dev
    # viewer: meshes, window, ray tracing
    libdraco-dev draco libglfw3-dev libembree-dev
    # tests and benchmarks
    libgtest-dev libgmock-dev libbenchmark-dev librsvg2-bin xvfb xdotool
    python3-numpy python3-matplotlib python3-openimageio
)

check_only=0
case "${1:-}" in
    --check) check_only=1 ;;
    "") ;;
    -h | --help)
        sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
        exit 0
        ;;
    *)
        echo "install-deps.sh: unknown argument '$1' (try --help)" >&2
        exit 2
        ;;
esac

missing_packages() {
    local pkg status
    for pkg in "${PACKAGES[@]}"; do
        # "install ok installed" is the only state in which a package is usable; anything
        # else (absent, half-installed, config-files only) needs apt-get.
        status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
        if [ "$status" != "install ok installed" ]; then
            printf '%s\n' "$pkg"
        fi
    done
}

if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "install-deps.sh: dpkg-query not found: this script needs Debian 12 (or a derivative)." >&2
    echo "install-deps.sh: install the equivalent of: ${PACKAGES[*]}" >&2
    exit 1
fi

mapfile -t missing < <(missing_packages)
if [ "${#missing[@]}" -eq 0 ]; then
    echo "install-deps.sh: all ${#PACKAGES[@]} packages present."
    exit 0
fi

echo "install-deps.sh: missing: ${missing[*]}"
if [ "$check_only" -eq 1 ]; then
    exit 1
fi

if [ -r /etc/os-release ]; then
    # shellcheck disable=SC1091
    . /etc/os-release
    if [ "${ID:-}" != "debian" ] || [ "${VERSION_ID:-}" != "12" ]; then
        echo "install-deps.sh: note: written for Debian 12, this is ${PRETTY_NAME:-unknown};" \
            "trying anyway." >&2
    fi
fi

SUDO=()
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
        SUDO=(sudo)
    else
        echo "install-deps.sh: installing packages needs root (run as root, or install sudo)." >&2
        exit 1
    fi
fi

export DEBIAN_FRONTEND=noninteractive
apt_install() {
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y --no-install-recommends "${missing[@]}"
}
apt_update() {
    echo "install-deps.sh: apt-get update"
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
}

# A fresh image (Debian's docker images among them) ships with empty package lists.
if ! compgen -G "/var/lib/apt/lists/*_Packages*" >/dev/null; then
    apt_update
    apt_install
elif ! apt_install; then
    # The lists may be stale (a package version gone from the mirror): refresh once, retry.
    apt_update
    apt_install
fi

mapfile -t still_missing < <(missing_packages)
if [ "${#still_missing[@]}" -ne 0 ]; then
    echo "install-deps.sh: still missing after apt-get: ${still_missing[*]}" >&2
    exit 1
fi
echo "install-deps.sh: installed ${#missing[@]} package(s); all ${#PACKAGES[@]} present."
