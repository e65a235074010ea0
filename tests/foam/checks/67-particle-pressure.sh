#------------------------------------------------------------------------------
# tests/foam/checks/67-particle-pressure.sh: sourced by tests/foam/Alltest
#     The particle pressure's force in the momentum equation, where it
#     matters: the periodic slice with the Johnson-Jackson particle wall
#     (the default set otherwise), whose fully developed solution has a
#     dense, cold core on the axis (1D: eps 0.45 and Theta 0.006 m2/s2 at
#     r = 0, a uniform P_s across the section). The small variant (24 radial
#     cells, wallGrading 0.01, 4 axial cells), 1 s from the 1D twin's
#     profiles, averaged over the last 0.5 s, run twice:
#     - particlePressureForce gradient (the default): -dP/dz within 3 % of
#       its twin;
#     - particlePressureForce split (pPrime grad(alpha) in the pressure
#       equation and (P_s/Theta) grad(Theta) at the cell centres): further
#       from the twin than the default.
#     Measured: -0.7 % (gradient) and +11.2 % (split); with 10 axial
#     cells, steady: -1.0 % (gradient)
#     and +11.1 % (split) against the twin (2867 Pa/m); the full grid study
#     is scripts/cfd-cross-check --run --grid --jj, outside ./Alltest.
#------------------------------------------------------------------------------

# ktcJJRun dest name [particlePressureForce]: the Johnson-Jackson slice, run;
# writes (dP/dz CFD - 1D twin)/1D twin to dest/dpdz-vs-twin
ktcJJRun()
{
    local dest="$1" name="$2" form="$3" rd="$work/riser-jj.riserDict"
    sed 's/^\(\s*model\s\+\)jenkinsLouge;/\1johnsonJackson;/' \
        "$KTC_TOP/tutorials/riser/periodic/riserDict" > "$rd"
    if ! grep -q "model *johnsonJackson;" "$rd"
    then
        ktcFail "$name-setup" "the periodic tutorial's riserDict has no 'model jenkinsLouge;' to change"
        return 1
    fi
    rm -rf "$dest"
    if ! "$KTC_TOP/scripts/foam-case" "$rd" "$dest" periodic > "$work/log.$name-foam-case" 2>&1
    then
        ktcFail "$name-setup" "scripts/foam-case failed: $(tail -1 "$work/log.$name-foam-case")"
        return 1
    fi
    sed -i -e "s/^endTime .*/endTime         1;/" -e "s/^averageStart .*/averageStart    0.5;/" \
        -e "s/^writeInterval .*/writeInterval   0.5;/" "$dest/system/caseSize.small"
    if [ -n "$form" ]
    then
        foamDictionary "$dest/constant/turbulenceProperties.particles" \
            -entry RAS/ktcPeiranoLecknerKineticTheoryCoeffs/particlePressureForce -add "$form" > /dev/null 2>&1
        if ! grep -q "particlePressureForce *$form;" "$dest/constant/turbulenceProperties.particles"
        then
            ktcFail "$name-setup" "could not set particlePressureForce $form"
            return 1
        fi
        "$KTC_TOP/scripts/foam-case" --restamp "$dest" > /dev/null 2>&1
    fi
    ktcRiserRun "$dest" "$name" || return 1
    if ! "$KTC_TOP/scripts/compare-cfd-1d" --json "$dest/compare.json" "$dest" > "$dest/log.compare" 2>&1
    then
        ktcFail "$name-vs-1d" "compare-cfd-1d failed: $(tail -3 "$dest/log.compare" | tr '\n' ' ')"
        return 1
    fi
    python3 -c "import json; r=json.load(open('$dest/compare.json'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))" \
        > "$dest/dpdz-vs-twin"
}

jg="$work/riser-periodic-jj"
js="$work/riser-periodic-jj-split"
if ktcJJRun "$jg" foam-jj-gradient
then
    ktcBelow foam-jj-gradient-vs-1d-dpdz "$(cat "$jg/dpdz-vs-twin")" 0.03 \
        "(dP/dz CFD - 1D twin)/1D twin, Johnson-Jackson wall, particlePressureForce gradient"
    if ktcJJRun "$js" foam-jj-split split
    then
        if awk -v g="$(cat "$jg/dpdz-vs-twin")" -v s="$(cat "$js/dpdz-vs-twin")" \
            'BEGIN { if (g < 0) g = -g; if (s < 0) s = -s; exit !(g < s) }'
        then
            ktcPass foam-jj-gradient-vs-split "(dP/dz CFD - 1D twin)/1D twin $(cat "$jg/dpdz-vs-twin") with the whole gradient, $(cat "$js/dpdz-vs-twin") with the split form"
        else
            ktcFail foam-jj-gradient-vs-split "(dP/dz CFD - 1D twin)/1D twin $(cat "$jg/dpdz-vs-twin") with the whole gradient, $(cat "$js/dpdz-vs-twin") with the split form (the gradient form closer expected)"
        fi
    fi
fi
