# Environment for building and running against Debian's OpenFOAM v1912.
# Sourced by openfoam/deps.sh, openfoam/Allwmake and the Makefile; pycase.runner
# sets the same variables itself (pycase/foamenv.py).  Only variables, no side effects.
_of_here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export PIPECFDDEM_ROOT="$(dirname "$_of_here")"
# Headers and wmake come from Debian's source package, unpacked by deps.sh.
export FOAM_SOURCE_TREE="$PIPECFDDEM_ROOT/.deps/openfoam-src"
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export WM_PROJECT_DIR="$FOAM_SOURCE_TREE"
export WM_DIR="$WM_PROJECT_DIR/wmake"
export WM_ARCH=linux64
export WM_COMPILER=Gcc
export WM_COMPILER_TYPE=system
export WM_COMPILER_LIB_ARCH=64
export WM_LABEL_SIZE=32
export WM_LABEL_OPTION=Int32
export WM_PRECISION_OPTION=DP
export WM_COMPILE_OPTION=Opt
export WM_OPTIONS=linux64GccDPInt32Opt
export WM_MPLIB=SYSTEMOPENMPI
export FOAM_MPI=openmpi-system
export MPI_ARCH_PATH=/usr/lib/x86_64-linux-gnu/openmpi
export LIB_SRC="$WM_PROJECT_DIR/src"
export FOAM_SRC="$LIB_SRC"
export FOAM_LIBBIN=/usr/lib
export FOAM_APPBIN=/usr/bin
# Our binaries and library stay inside the repo.
export FOAM_USER_APPBIN="$PIPECFDDEM_ROOT/openfoam/platforms/bin"
export FOAM_USER_LIBBIN="$PIPECFDDEM_ROOT/openfoam/platforms/lib"
export PATH="$FOAM_USER_APPBIN:$WM_DIR:$PATH"
# The compiler through ccache (deps.sh installs it): unchanged sources, in this
# checkout or in another clone on the machine (CI's clean clone), compile in
# seconds from the cache instead of minutes; the paths under the checkout are
# hashed relative to it (CCACHE_BASEDIR).  Without ccache, the plain compiler.
if [ -d /usr/lib/ccache ]; then
    export PATH="/usr/lib/ccache:$PATH"
    export CCACHE_BASEDIR="$PIPECFDDEM_ROOT"
fi
export LD_LIBRARY_PATH="$FOAM_USER_LIBBIN${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
unset _of_here
