#!/usr/bin/env bash
# Installs and prepares what building against Debian's OpenFOAM v1912 needs:
#   1. Debian packages (OpenFOAM binaries, compiler, MPI) through apt;
#   2. the matching OpenFOAM source tree (headers) from Debian's source package,
#      fetched with a repo-local apt source list (a deb-src line for the mirror
#      /etc/apt already uses, debian_source_line.py) so that /etc/apt is not edited;
#   3. wmake's tools built from that tree, and the lnInclude folders we compile against.
# Idempotent: every step checks first and returns in about a second when done.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/env.sh"
deps="$PIPECFDDEM_ROOT/.deps"
mkdir -p "$deps"

# slurm-wlm and munge: the real Slurm that tests/test_slurm.py starts (docs/clusters.md)
packages=(openfoam build-essential flex dpkg-dev libopenmpi-dev openmpi-bin python3-venv ccache slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "deps: installing Debian packages: ${missing[*]}"
    sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

installed_version="$(dpkg-query -W -f='${Version}' openfoam)"   # e.g. 1912.200626-1+b1
upstream_version="${installed_version%%-*}"
case "$upstream_version" in
    1912.*) ;;
    *) echo "deps: Debian's openfoam is $installed_version; this project needs v1912 (1912.*)" >&2; exit 1;;
esac

if [ ! -f "$FOAM_SOURCE_TREE/.unpacked" ]; then
    echo "deps: fetching the OpenFOAM $upstream_version source package (headers, wmake)"
    . /etc/os-release
    apt_dir="$deps/apt"
    mkdir -p "$apt_dir/lists/partial" "$apt_dir/parts"
    # The machine's own Debian mirror and keyring (its apt configuration), not a fixed one
    python3 "$here/debian_source_line.py" "$VERSION_CODENAME" > "$apt_dir/sources.list"
    apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o "Dir::Etc::SourceParts=$apt_dir/parts"
              -o "Dir::State::Lists=$apt_dir/lists")
    apt-get "${apt_opts[@]}" update -qq
    (cd "$deps" && apt-get "${apt_opts[@]}" source --download-only -qq "openfoam=${installed_version%+b*}")
    rm -rf "$FOAM_SOURCE_TREE"
    (cd "$deps" && dpkg-source -x openfoam_*.dsc "$FOAM_SOURCE_TREE" > /dev/null)
    touch "$FOAM_SOURCE_TREE/.unpacked"
fi

if [ ! -x "$WM_PROJECT_DIR/platforms/tools/${WM_ARCH}${WM_COMPILER}/wmkdepend" ]; then
    echo "deps: building wmake"
    make -s -C "$WM_DIR/src" > /dev/null
fi

# The source folders our code includes; wmakeLnInclude is quick when links exist.
include_dirs=(
    OpenFOAM OSspecific/POSIX finiteVolume meshTools sampling fileFormats surfMesh
    lagrangian/basic lagrangian/intermediate lagrangian/distributionModels lagrangian/turbulence
    transportModels/compressible transportModels/incompressible
    thermophysicalModels/specie thermophysicalModels/basic thermophysicalModels/reactionThermo
    thermophysicalModels/radiation thermophysicalModels/thermophysicalProperties
    TurbulenceModels/turbulenceModels TurbulenceModels/incompressible
    TurbulenceModels/phaseIncompressible
    regionModels/regionModel regionModels/surfaceFilmModels
)
stamp="$deps/lnInclude.stamp"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "${include_dirs[*]}" ]; then
    echo "deps: linking include folders"
    for d in "${include_dirs[@]}"; do
        wmakeLnInclude -u "$LIB_SRC/$d" > /dev/null
    done
    echo "${include_dirs[*]}" > "$stamp"
fi
