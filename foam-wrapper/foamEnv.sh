#------------------------------------------------------------------------------
# foam-wrapper/foamEnv.sh  --  source it (bash):  . foam-wrapper/foamEnv.sh
#
#     Sets up an OpenFOAM v1912 environment for building and running
#     foam-wrapper:
#       1. an existing full v1912 environment (WM_PROJECT_DIR with headers,
#          wmake on PATH) is used as it is;
#       2. otherwise the overlay built by foam-wrapper/Allsetup
#          (<repo>/.foam/OpenFOAM-v1912, Debian's packaged OpenFOAM + source
#          headers) is sourced.
#     Then adds the project's own locations:
#       KTC_TOP            the repository
#       KTC_FOAM_ENV       "existing" | "overlay" | "none"
#       KTC_FOAM_LIBBIN    <repo>/build/foam/$WM_OPTIONS/lib  (libktcFoamModels.so)
#       KTC_FOAM_APPBIN    <repo>/build/foam/$WM_OPTIONS/bin  (test applications)
#       PKG_CONFIG_PATH    + <repo>/build/lib/pkgconfig   (ktc.pc from closures-c)
#     Returns 1 (without exiting the shell) if no OpenFOAM is found.
#
#     Do not source it under "set -e": OpenFOAM's bashrc has failing commands.
#------------------------------------------------------------------------------
_ktc_here="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd -P)"
export KTC_TOP="$(cd "$_ktc_here/.." && pwd -P)"
_ktc_overlay="${KTC_FOAM_DIR:-$KTC_TOP/.foam}/OpenFOAM-v1912"
KTC_FOAM_ENV=none

_ktc_has_headers()
{
    [ -n "$1" ] && { [ -d "$1/src/OpenFOAM/lnInclude" ] || [ -f "$1/src/OpenFOAM/include/fvCFD.H" ] \
                     || [ -f "$1/src/finiteVolume/cfdTools/general/include/fvCFD.H" ]; }
}

if [ -n "$WM_PROJECT_DIR" ] && [ "$WM_PROJECT_DIR" != "$_ktc_overlay" ] \
&& [ "${WM_PROJECT_VERSION}" = v1912 ] && _ktc_has_headers "$WM_PROJECT_DIR" \
&& command -v wmake > /dev/null 2>&1
then
    KTC_FOAM_ENV=existing
elif [ -f "$_ktc_overlay/etc/bashrc" ] && [ -d "$_ktc_overlay/src/OpenFOAM/lnInclude" ]
then
    . "$_ktc_overlay/etc/bashrc" > /dev/null 2>&1
    if [ "$WM_PROJECT_DIR" = "$_ktc_overlay" ] && command -v wmake > /dev/null 2>&1
    then
        KTC_FOAM_ENV=overlay
    fi
fi
export KTC_FOAM_ENV

if [ "$KTC_FOAM_ENV" != none ]
then
    export KTC_FOAM_LIBBIN="$KTC_TOP/build/foam/$WM_OPTIONS/lib"
    export KTC_FOAM_APPBIN="$KTC_TOP/build/foam/$WM_OPTIONS/bin"
    case ":$LD_LIBRARY_PATH:" in
        *":$KTC_FOAM_LIBBIN:"*) ;;
        *) export LD_LIBRARY_PATH="$KTC_FOAM_LIBBIN${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" ;;
    esac
    case ":$PATH:" in
        *":$KTC_FOAM_APPBIN:"*) ;;
        *) export PATH="$KTC_FOAM_APPBIN:$PATH" ;;
    esac
fi
case ":$PKG_CONFIG_PATH:" in
    *":$KTC_TOP/build/lib/pkgconfig:"*) ;;
    *) export PKG_CONFIG_PATH="$KTC_TOP/build/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}" ;;
esac

unset _ktc_here _ktc_overlay
unset -f _ktc_has_headers
[ "$KTC_FOAM_ENV" != none ]
