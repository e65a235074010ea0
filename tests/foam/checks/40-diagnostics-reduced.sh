#------------------------------------------------------------------------------
# tests/foam/checks/40-diagnostics-reduced.sh: sourced by tests/foam/Alltest
#     ktcPeiranoLecknerKineticTheory on the riser smoke case:
#     - writeDiagnostics on: the regime and energy-balance fields exist, are
#       finite, have their dimensions and signs, St = t12x/tEddy cell by
#       cell, the log reports the energy shares, and the solution is the
#       same as without diagnostics;
#     - writeDiagnostics off: bit-identical to a run without the keyword;
#     - reducedModel: every name runs; each is bit-identical to the switch it
#       sets; kineticStresses changes nut; an unknown name and a
#       contradicting switch stop with a FatalIOError naming key and values.
#------------------------------------------------------------------------------
kt=RAS/ktcPeiranoLecknerKineticTheoryCoeffs
tp=constant/turbulenceProperties.particles
dSteps=20

# ktcSameTimeDir caseA caseB time: every field file of the time folder
# byte-identical (sets ktcDiffFiles)
ktcSameTimeDir()
{
    local a="$1/$3" b="$2/$3" f
    ktcDiffFiles=""
    for f in "$a"/*
    do
        [ -f "$f" ] || continue
        cmp -s "$f" "$b/$(basename "$f")" || ktcDiffFiles="$ktcDiffFiles $(basename "$f")"
    done
    [ -z "$ktcDiffFiles" ] && [ "$(ls "$a" | wc -l)" = "$(ls "$b" | wc -l)" ]
}

# ktcRiserVariant name entry=value...: prepare and run a riser case of
# dSteps steps with entries of the particles' coefficients set ("-key"
# removes key); prints the case folder
ktcRiserVariant()
{
    local c="$work/riser-diag-$1"; shift
    ktcPrepareRiser "$c" "$dSteps" > /dev/null 2>&1
    local kv
    for kv in "$@"
    do
        case "$kv" in
            -*) foamDictionary "$c/$tp" -entry "$kt/${kv#-}" -remove > /dev/null 2>&1 ;;
            *)  foamDictionary "$c/$tp" -entry "$kt/${kv%%=*}" -add "${kv#*=}" > /dev/null ;;
        esac
    done
    ktcRunApp "$c" twoPhaseEulerFoam
    echo "$c"
}

diagT0=$(date +%s)

#--- writeDiagnostics -----------------------------------------------------------
dBase="$(ktcRiserVariant base)"
dOn="$(ktcRiserVariant on writeDiagnostics=on)"
dOff="$(ktcRiserVariant off writeDiagnostics=off)"

if ktcCheckRun "$dBase" foam-diagnostics-base-run && ktcCheckRun "$dOn" foam-diagnostics-on-run \
&& ktcCheckRun "$dOff" foam-diagnostics-off-run
then
    t="$(ktcLatestTime "$dOn")"
    # field:sign:dimensions (sign: + > 0, 0+ >= 0, 0- <= 0, any)
    tDim=0_0_1_0_0_0_0; nDim=0_0_0_0_0_0_0; eDim=1_-1_-3_0_0_0_0
    specs=(t12x:+:$tDim t2c:+:$tDim tEddy:+:$tDim St:0+:$nDim Rep:0+:$nDim nucByNut:0+:$nDim
           ThetaProduction:0+:$eDim ThetaConduction:any:$eDim ThetaPressureWork:any:$eDim
           ThetaCollisionalDissipation:0-:$eDim ThetaDragDissipation:0-:$eDim
           ThetaGasSource:0+:$eDim)
    bad=""
    summary=""
    for spec in "${specs[@]}"
    do
        IFS=: read -r f sign dims <<< "$spec"
        dims="${dims//_/ }"
        file="$dOn/$t/$f.particles"
        if [ ! -f "$file" ]
        then
            bad="$bad $f:missing"
            continue
        fi
        grep -qF "[$dims]" "$file" || bad="$bad $f:dimensions"
        out="$(ktcInternalValues "$file" | awk -v s="$sign" '
            { v = $1; n++
              if (v !~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) nonfinite++
              v += 0; if (n == 1 || v < mn) mn = v; if (n == 1 || v > mx) mx = v
              if (s == "+" && !(v > 0)) wrong++
              if (s == "0+" && v < 0) wrong++
              if (s == "0-" && v > 0) wrong++ }
            END { printf "%d %d %d %.3g %.3g\n", n, nonfinite, wrong, mn, mx }')"
        read -r n nonfinite wrong mn mx <<< "$out"
        [ "$n" -gt 0 ] && [ "$nonfinite" = 0 ] || bad="$bad $f:non-finite"
        [ "$wrong" = 0 ] || bad="$bad $f:sign($wrong cells)"
        summary="$summary $f [$mn, $mx]"
    done
    if [ -z "$bad" ]
    then
        ktcPass foam-diagnostics-fields "12 fields at t=$t, finite, dimensions and signs as" \
                "documented:$summary"
    else
        ktcFail foam-diagnostics-fields "$bad"
    fi

    # St = t12x / tEddy cell by cell
    rel="$(paste <(ktcInternalValues "$dOn/$t/t12x.particles") \
                 <(ktcInternalValues "$dOn/$t/tEddy.particles") \
                 <(ktcInternalValues "$dOn/$t/St.particles") | awk '
        { want = $1 / $2; d = want > 0 ? ($3 - want) / want : $3; if (d < 0) d = -d
          if (d > m) m = d; n++ }
        END { if (n == 0) print "none"; else printf "%.3g %d\n", m, n }')"
    read -r relMax nSt <<< "$rel"
    if [ "$relMax" != none ] && [ "$nSt" -gt 0 ] && ! ktcLess 1e-13 "$relMax"
    then
        ktcPass foam-diagnostics-stokes "St = t12x/tEddy in all $nSt cells (largest relative" \
                "difference $relMax, 17 written digits)"
    else
        ktcFail foam-diagnostics-stokes "St differs from t12x/tEddy: $rel"
    fi

    # the energy-share log line, once per write time, shares summing to 1
    nLines="$(grep -c "^ktc energy shares" "$dOn/log.twoPhaseEulerFoam")"
    line="$(grep "^ktc energy shares" "$dOn/log.twoPhaseEulerFoam" | tail -1)"
    sum="$(echo "$line" | sed 's/^[^:]*: //' | awk '{ for (i = 2; i <= NF; i += 2) s += $i } END { print s }')"
    if [ "$nLines" = 1 ] && ! ktcLess 1.001 "$sum" && ! ktcLess "$sum" 0.999
    then
        ktcPass foam-diagnostics-energy-shares "one log line per write time, shares sum to $sum:" \
                "$(echo "$line" | sed 's/^[^:]*: //')"
    else
        ktcFail foam-diagnostics-energy-shares "$nLines log lines, shares sum $sum: $line"
    fi

    # diagnostics do not change the solution
    ktcCompareCases "$dBase" "$dOn" "$t" alpha.particles U.particles U.air p Theta.particles \
        nut.particles > "$work/riser-diag-on-vs-base.txt"
    if [ "$ktcCompareOK" = true ] && [ "$ktcMaxRel" = 0 ]
    then
        ktcPass foam-diagnostics-no-feedback "writeDiagnostics on: alpha, U, p, Theta, nut" \
                "bit-identical to the run without diagnostics"
    else
        ktcFail foam-diagnostics-no-feedback "the solution changed with writeDiagnostics on: $ktcMaxRel"
    fi

    # writeDiagnostics off: the same files as without the keyword
    if ktcSameTimeDir "$dBase" "$dOff" "$t" && [ ! -f "$dOff/$t/St.particles" ] \
    && ! grep -q "^ktc energy shares" "$dOff/log.twoPhaseEulerFoam"
    then
        ktcPass foam-diagnostics-off-identical "writeDiagnostics off: every file of t=$t" \
                "bit-identical to the run without the keyword, no diagnostic field, no log line"
    else
        ktcFail foam-diagnostics-off-identical "files differ:$ktcDiffFiles"
    fi
fi

#--- reducedModel -----------------------------------------------------------------
# name:switch=value that it sets (the tutorial's explicit "on" entries removed)
for spec in $ktcReducedModelSwitches
do
    m="${spec%%:*}"; sw="${spec#*:}"; key="${sw%%=*}"
    cm="$(ktcRiserVariant "reduced-$m" "-$key" "reducedModel=$m")"
    cs="$(ktcRiserVariant "switch-$key" "-$key" "$sw")"
    ktcCheckRun "$cm" "foam-reduced-$m" || continue
    ktcCheckRun "$cs" "foam-reduced-$m" || continue
    grep -q "reducedModel *$m;" "$cm/log.twoPhaseEulerFoam" \
        || { ktcFail "foam-reduced-$m" "printCoeffs does not show reducedModel $m"; continue; }
    t="$(ktcLatestTime "$cm")"
    if ktcSameTimeDir "$cm" "$cs" "$t"
    then
        ktcPass "foam-reduced-$m" "$dSteps steps; bit-identical to $key ${sw#*=}"
    else
        ktcFail "foam-reduced-$m" "differs from $key ${sw#*=}:$ktcDiffFiles"
    fi
done

# one observable effect: kineticStresses drops nu_c from nut
cm="$work/riser-diag-reduced-kineticStresses"
if [ -f "$cm/$t/nut.particles" ] && [ -f "$dBase/$t/nut.particles" ]
then
    ktcCompareCases "$dBase" "$cm" "$t" nut.particles > "$work/riser-diag-kinetic-nut.txt"
    rk="$ktcMaxRel"
    ktcCompareCases "$dBase" "$cm" "$t" Theta.particles > /dev/null
    if ktcLess 1e-3 "$rk"
    then
        ktcPass foam-reduced-kineticStresses-effect "nut.particles differs from the full model" \
                "by up to $rk (relative), Theta.particles by $ktcMaxRel"
    else
        ktcFail foam-reduced-kineticStresses-effect "nut.particles unchanged ($rk)"
    fi
fi

# unknown name; a switch that contradicts the reduced model
rb="$work/riser-diag-bogus"
ktcPrepareRiser "$rb" 2 > /dev/null 2>&1
foamDictionary "$rb/$tp" -entry "$kt/reducedModel" -add bogus > /dev/null
ktcExpectFatal foam-validate-reducedModel "$rb" "'reducedModel'" "= bogus" \
    "(full jenkinsRichman kineticStresses algebraicT noGasSource)"

ktcPrepareRiser "$rb" 2 > /dev/null 2>&1
foamDictionary "$rb/$tp" -entry "$kt/reducedModel" -add algebraicT > /dev/null
ktcExpectFatal foam-validate-reducedModel-conflict "$rb" "'conduction' = on" \
    "contradicts reducedModel algebraicT" "allowed: conduction off"

echo "# info: diagnostics and reduced-model checks took $(( $(date +%s) - diagT0 )) s"
