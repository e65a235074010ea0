#------------------------------------------------------------------------------
# tests/foam/lib/functions.sh: helpers for the foam tests (source it, bash)
#------------------------------------------------------------------------------
ktcTestLib="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"

# pass/fail bookkeeping: one line per check
ktcNFail=0
ktcPass() { echo "PASS $*"; }
ktcFail() { echo "FAIL $*"; ktcNFail=$((ktcNFail + 1)); }

# Location of OpenFOAM's RAS fluidisedBed tutorial
ktcFluidisedBedTutorial()
{
    local d
    for d in \
        "$FOAM_TUTORIALS/multiphase/twoPhaseEulerFoam/RAS/fluidisedBed" \
        "$WM_PROJECT_DIR/tutorials/multiphase/twoPhaseEulerFoam/RAS/fluidisedBed"
    do
        [ -d "$d/system" ] && { echo "$d"; return 0; }
    done
    return 1
}

# ktcRunApp case app [args...]: run in case, log to case/log.<app>[.<suffix>]
ktcRunApp()
{
    local case="$1" app="$2"; shift 2
    local logName="log.$app"
    [ -n "$KTC_LOG_SUFFIX" ] && logName="$logName.$KTC_LOG_SUFFIX"
    (cd "$case" && "$app" "$@" > "$logName" 2>&1)
}

# ktcSetEntry case file entry value
ktcSetEntry()
{
    foamDictionary -case "$1" "$1/$2" -entry "$3" -set "$4" > /dev/null
}

# ktcPrepareFluidisedBed dest nSteps: copy the tutorial, mesh, setFields,
# write only the last step, full precision, no function objects
ktcPrepareFluidisedBed()
{
    local dest="$1" nSteps="$2" tut
    tut="$(ktcFluidisedBedTutorial)" || return 1
    rm -rf "$dest"
    mkdir -p "$(dirname "$dest")"
    cp -r "$tut" "$dest"
    local endTime
    endTime="$(awk -v n="$nSteps" 'BEGIN { printf "%.6g", n*2e-4 }')"
    ktcSetEntry "$dest" system/controlDict endTime "$endTime"
    ktcSetEntry "$dest" system/controlDict writeControl timeStep
    ktcSetEntry "$dest" system/controlDict writeInterval "$nSteps"
    ktcSetEntry "$dest" system/controlDict writePrecision 17
    ktcSetEntry "$dest" system/controlDict timePrecision 8
    foamDictionary -case "$dest" "$dest/system/controlDict" -entry functions -remove > /dev/null
    cp "$dest/0/alpha.air.orig" "$dest/0/alpha.air"
    cp "$dest/0/alpha.particles.orig" "$dest/0/alpha.particles"
    ktcRunApp "$dest" blockMesh || return 1
    ktcRunApp "$dest" setFields || return 1
}

# ktcUseLib case: load libktcFoamModels.so
ktcUseLib()
{
    ktcSetEntry "$1" system/controlDict libs '("libktcFoamModels.so")'
}

# ktcSetSubModels case radial viscosity conductivity granularPressure
ktcSetSubModels()
{
    local f=constant/turbulenceProperties.particles
    local k=RAS/kineticTheoryCoeffs
    ktcSetEntry "$1" $f $k/radialModel "$2"
    ktcSetEntry "$1" $f $k/viscosityModel "$3"
    ktcSetEntry "$1" $f $k/conductivityModel "$4"
    ktcSetEntry "$1" $f $k/granularPressureModel "$5"
}

# ktcLatestTime case
ktcLatestTime()
{
    foamListTimes -case "$1" -latestTime -noZero 2>/dev/null | tail -1
}

# ktcCompareCases caseA caseB time fields... : prints "field rel" lines,
# sets ktcMaxRel (largest relative difference) and ktcCompareOK
ktcCompareCases()
{
    local a="$1" b="$2" t="$3"; shift 3
    ktcMaxRel=0
    ktcCompareOK=true
    local f out
    local n d m r
    for f in "$@"
    do
        if [ ! -f "$a/$t/$f" ] || [ ! -f "$b/$t/$f" ]
        then
            echo "    $f: missing in $a/$t or $b/$t"
            ktcCompareOK=false
            continue
        fi
        out="$(awk -f "$ktcTestLib/compareFields.awk" "$a/$t/$f" "$b/$t/$f")"
        case "$out" in
            ERROR*) echo "    $f: $out"; ktcCompareOK=false; continue ;;
        esac
        read -r n d m r <<< "$out"
        echo "    $f: n=$n maxAbsDiff=$d maxAbs=$m rel=$r"
        ktcMaxRel="$(awk -v a="$ktcMaxRel" -v b="$r" 'BEGIN { print (b + 0 > a + 0) ? b : a }')"
    done
}

# ktcLess a b : true if a < b (floating point)
ktcLess()
{
    awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 < b + 0) }'
}

# ktcInternalValues file: the internal-field values, one per line
# ("uniform" fields: the single value)
ktcInternalValues()
{
    awk '/^internalField/ { if ($2 == "uniform") { v = $3; sub(";", "", v); print v; exit }
                            s = 1; next }
         s == 1 && /^\(/ { s = 2; next }
         s == 2 && /^\)/ { exit }
         s == 2 { print $1 }' "$1"
}

# the reduced models of ktcPeiranoLecknerKineticTheory, as name:switch=value
# (the switch each sets)
ktcReducedModelSwitches="jenkinsRichman:relaxationTime=none kineticStresses:collisionalStresses=off \
algebraicT:conduction=off noGasSource:gasTurbulenceSource=off"
