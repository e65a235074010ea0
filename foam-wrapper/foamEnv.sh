#------------------------------------------------------------------------------
# foam-wrapper/foamEnv.sh  --  source it (bash):  . foam-wrapper/foamEnv.sh
#
#     Sets up an OpenFOAM environment for building and running foam-wrapper:
#       1. KTC_FOAM_BASHRC set: that installation's etc/bashrc is sourced
#          (an installed ESI release, v1912 or v2012 and later, with headers
#          and wmake); if it does not give such an environment: "none";
#       2. else an existing full environment of an ESI release v1912 or
#          v2012+ (WM_PROJECT_DIR with headers, wmake on PATH) is used as it is;
#       3. otherwise the overlay built by foam-wrapper/Allsetup
#          (<repo>/.foam/OpenFOAM-v1912, Debian's packaged OpenFOAM + source
#          headers) is sourced.
#     Built and tested: v1912. Other releases build with the same Make/options
#     (#if OPENFOAM >= 2012) but are only compile-checked
#     (scripts/foam-compile-check), not run.
#     Then adds the project's own locations:
#       KTC_TOP            the repository
#       KTC_FOAM_ENV       "bashrc" | "existing" | "overlay" | "none"
#       KTC_FOAM_LIBBIN    <repo>/build/foam/$WM_OPTIONS/lib  (libktcFoamModels.so)
#       KTC_FOAM_APPBIN    <repo>/build/foam/$WM_OPTIONS/bin  (test applications)
#                          (build/foam/<version>/$WM_OPTIONS/... for a release
#                          other than v1912)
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

# ESI releases the Make/options know: v1912, v2012 and later
_ktc_known_release()
{
    case "$1" in
        v1912) return 0 ;;
        v[0-9][0-9][0-9][0-9]) [ "${1#v}" -ge 2012 ] ;;
        *) return 1 ;;
    esac
}

if [ -n "$KTC_FOAM_BASHRC" ]
then
    if [ -f "$KTC_FOAM_BASHRC" ]
    then
        . "$KTC_FOAM_BASHRC" > /dev/null 2>&1
        if _ktc_has_headers "$WM_PROJECT_DIR" && command -v wmake > /dev/null 2>&1 \
        && _ktc_known_release "$WM_PROJECT_VERSION"
        then
            KTC_FOAM_ENV=bashrc
        else
            echo "foamEnv.sh: KTC_FOAM_BASHRC=$KTC_FOAM_BASHRC gave no usable environment" \
                 "(release '${WM_PROJECT_VERSION}', headers and wmake needed;" \
                 "ESI v1912 or v2012 and later)" 1>&2
        fi
    else
        echo "foamEnv.sh: KTC_FOAM_BASHRC=$KTC_FOAM_BASHRC: no such file" 1>&2
    fi
elif [ -n "$WM_PROJECT_DIR" ] && [ "$WM_PROJECT_DIR" != "$_ktc_overlay" ] \
&& _ktc_known_release "${WM_PROJECT_VERSION}" && _ktc_has_headers "$WM_PROJECT_DIR" \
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
    # v1912 (built and tested) keeps build/foam/$WM_OPTIONS; another release
    # gets its own folder (same WM_OPTIONS, different ABI)
    if [ "$WM_PROJECT_VERSION" = v1912 ]
    then
        _ktc_build="$KTC_TOP/build/foam/$WM_OPTIONS"
    else
        _ktc_build="$KTC_TOP/build/foam/$WM_PROJECT_VERSION/$WM_OPTIONS"
    fi
    export KTC_FOAM_LIBBIN="$_ktc_build/lib"
    export KTC_FOAM_APPBIN="$_ktc_build/bin"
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

unset _ktc_here _ktc_overlay _ktc_build
unset -f _ktc_has_headers _ktc_known_release
[ "$KTC_FOAM_ENV" != none ]
