#------------------------------------------------------------------------------
# tests/foam/checks/60-kl-model.sh: sourced by tests/foam/Alltest
#     The one-equation k-l gas model ktcOneEquationKL on the periodic riser's
#     small variant with the earlier default set (model.preset
#     zhangReese2003Tuned: the paper's source), with OpenFOAM's
#     kqRWallFunction / nutkWallFunction on the walls, against its 1D twin
#     (riser1d model.eddyViscosity kl) on the CFD's grid. Without the particle
#     sink: riser1d's k-l solve with the sink does not converge on this case.
#     Tolerances: those of the periodic check (50-riser-tutorials.sh):
#     relative L2 of U < 0.03, V < 0.05, Theta < 0.06, eps < 0.35, -dP/dz
#     within 5 % (measured 0.002, 0.001, 0.021, 0.011 and -1.3 %).
#     Also: a bad Cmu stops with the key and range. The mesh keeps
#     wallGrading 0.25 (wall cells at y+ about 12, the log layer's edge).
#------------------------------------------------------------------------------

# ktcKlVariant dest [preset [particleSink]]: the periodic slice with
# ktcOneEquationKL (default: zhangReese2003Tuned, particleSink off)
ktcKlVariant()
{
    local preset="${2:-zhangReese2003Tuned}" sink="${3:-off}"
    ktcRiserCopy periodic "$1"
    if [ "$preset" != recommended ]
    then
        sed -i "s/^\( *preset *\)recommended;.*/\1$preset;/" "$1/riserDict"
        grep -q "preset *$preset;" "$1/riserDict" || return 1
        "$KTC_TOP/scripts/foam-case" --update "$1" > "$1/log.foam-case" 2>&1 || return 1
    fi
    # the k-l model's wall functions (nutkWallFunction, the 1D k wall
    # function) need the wall cell in the log layer: the former uniform-ish
    # mesh, not the tutorials' wall-graded one
    sed -i "s/^wallGrading .*/wallGrading     0.25;/" "$1/system/caseSize.small"
    python3 - "$1" "$sink" << 'EOF2'
import re, sys
d, sink = sys.argv[1], sys.argv[2]
nut = open(d + "/0.orig/nut.air").read()
nut = re.sub(r"(walls\n    \{).*?(\n    \})",
             r"\1\n        type            nutkWallFunction;\n        Cmu             0.09;\n"
             r"        kappa           0.41;\n        E               8.4317;\n        value           uniform 0;\2",
             nut, flags=re.S)
open(d + "/0.orig/nut.air", "w").write(nut)
k = nut.replace("object      nut.air;", "object      k.air;")
k = k.replace("[0 2 -1 0 0 0 0]", "[0 2 -2 0 0 0 0]").replace("internalField   uniform 0;", "internalField   uniform 0.5;")
k = re.sub(r"(walls\n    \{).*?(\n    \})", r"\1\n        type            kqRWallFunction;\n        value           uniform 0.5;\2",
           k, flags=re.S)
open(d + "/0.orig/k.air", "w").write(k)
t = open(d + "/constant/turbulenceProperties.air").read()
t = re.sub(r"RASModel +ktcMixingLengthPsi;", "RASModel        ktcOneEquationKL;", t)
t = re.sub(r"ktcMixingLengthPsiCoeffs\n    \{.*?\n    \}",
           "ktcOneEquationKLCoeffs\n    {\n        R               0.027;\n        psi             off;\n"
           "        particleSink    %s;\n        Cmu             0.09;\n    }" % sink, t, flags=re.S)
open(d + "/constant/turbulenceProperties.air", "w").write(t)
r = open(d + "/riserDict").read()
r = r.replace("    dragFluctuations off;", "    dragFluctuations off;\n    eddyViscosity    kl;\n    klParticleSink   %s;" % sink)
open(d + "/riserDict", "w").write(r)
EOF2
    # the case files were edited by hand to match the edited riserDict
    # (scripts/foam-case writes ktcMixingLengthPsi cases only)
    "$KTC_TOP/scripts/foam-case" --restamp "$1" > /dev/null || return 1
    grep -q "ktcOneEquationKL;" "$1/constant/turbulenceProperties.air" \
    && grep -q "kqRWallFunction" "$1/0.orig/k.air" \
    && grep -q "eddyViscosity    kl;" "$1/riserDict"
}

kl="$work/riser-periodic-kl"
if ! ktcKlVariant "$kl"
then
    ktcFail foam-kl-setup "could not make the k-l variant of the periodic case"
elif ktcRiserRun "$kl" foam-kl-periodic
then
    if grep -q "Selecting RAS turbulence model ktcOneEquationKL" "$kl/log.twoPhaseEulerFoam"
    then
        ktcPass foam-kl-selected "ktcOneEquationKL selected by name"
    else
        ktcFail foam-kl-selected "ktcOneEquationKL not selected"
    fi
    "$KTC_TOP/scripts/compare-cfd-1d" --json "$kl/compare.json" "$kl" > "$kl/log.compare" 2>&1
    if [ -f "$kl/compare.json" ]
    then
        c="$kl/compare.json"
        for q in U:0.03 V:0.05 eps:0.35 T:0.06
        do
            k="${q%%:*}"; tol="${q##*:}"
            ktcBelow "foam-kl-periodic-vs-1d-$k" \
                "$(python3 -c "import json; print('%.4g' % json.load(open('$c'))['cases'][0]['l2']['$k'])")" \
                "$tol" "relative L2 of $k against the 1D k-l twin"
        done
        ktcBelow foam-kl-periodic-vs-1d-dpdz \
            "$(python3 -c "import json; r=json.load(open('$c'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))")" \
            0.05 "(dP/dz CFD - 1D)/1D"
    else
        ktcFail foam-kl-periodic-vs-1d "compare-cfd-1d failed: $(tail -3 "$kl/log.compare" | tr '\n' ' ')"
    fi
fi

#--- Simonin's model in full: the default set (model.preset recommended,
# Simonin's covariance source) with the transported k and its particle term
# beta (2k - k12), k12 from the one closures-c call both models make
# (ktc_simonin_kl_array). The CFD does not settle on this case (-dP/dz
# oscillates about the twin's value, docs/foam-wrapper.md), so over 1.5 s the
# check is the exchange, not the profiles: the run ends without NaN, the source beta
# k12 and the gas's particle term are positive, and the particles' net gain
# (source less drag dissipation) does not exceed what the gas loses.
ks="$work/riser-periodic-kl-simonin"
if ! ktcKlVariant "$ks" recommended on \
   || ! foamDictionary "$ks/constant/turbulenceProperties.particles" \
        -entry RAS/ktcPeiranoLecknerKineticTheoryCoeffs/writeDiagnostics -add on > /dev/null 2>&1 \
   || ! "$KTC_TOP/scripts/foam-case" --restamp "$ks" > /dev/null 2>&1
then
    ktcFail foam-kl-simonin-setup "could not make the k-l variant of the periodic case with the default set"
elif ktcRiserRun "$ks" foam-kl-simonin-periodic
then
    b="$(grep "^ktc energy budget" "$ks/log.twoPhaseEulerFoam" | tail -1 \
        | sed -n 's/.*granular source \([^ ]*\) granular gain \([^ ]*\) gas available \([^ ]*\) .*/\1 \2 \3/p')"
    if [ -z "$b" ]
    then
        ktcFail foam-kl-simonin-budget "no 'ktc energy budget' line with the granular source, gain and gas available in the log"
    elif awk -v s="${b%% *}" -v g="$(echo "$b" | cut -d' ' -f2)" -v a="${b##* }" \
        'BEGIN { exit !(s > 0 && a > 0 && g >= 0 && g <= a) }'
    then
        ktcPass foam-kl-simonin-budget "source beta k12 ${b%% *} W, net gain $(echo "$b" | cut -d' ' -f2) W <= the gas's particle term ${b##* } W"
    else
        ktcFail foam-kl-simonin-budget "source ${b%% *} W, net gain $(echo "$b" | cut -d' ' -f2) W, the gas's particle term ${b##* } W (source and term > 0, gain <= term expected)"
    fi
fi

# ... and the twin's fully developed solution is the CFD's own steady state to
# start with: 0.5 s from the twin's profiles, averaged over the last 0.25 s,
# with the periodic check's tolerances (the particles' relaxation time, about
# 0.05 s, is far below 0.5 s: an exchange that differed from the twin's would
# move the slip and Theta within it)
k0="$work/riser-periodic-kl-simonin-start"
if ! ktcKlVariant "$k0" recommended on
then
    ktcFail foam-kl-simonin-start-setup "could not make the k-l variant of the periodic case with the default set"
else
    sed -i -e "s/^endTime .*/endTime         0.5;/" -e "s/^averageStart .*/averageStart    0.25;/" \
        -e "s/^writeInterval .*/writeInterval   0.25;/" "$k0/system/caseSize.small"
    if ktcRiserRun "$k0" foam-kl-simonin-start
    then
        "$KTC_TOP/scripts/compare-cfd-1d" --json "$k0/compare.json" "$k0" > "$k0/log.compare" 2>&1
        if [ -f "$k0/compare.json" ]
        then
            c="$k0/compare.json"
            for q in U:0.03 V:0.05 eps:0.35 T:0.06
            do
                k="${q%%:*}"; tol="${q##*:}"
                ktcBelow "foam-kl-simonin-start-vs-1d-$k" \
                    "$(python3 -c "import json; print('%.4g' % json.load(open('$c'))['cases'][0]['l2']['$k'])")" \
                    "$tol" "relative L2 of $k against the 1D twin (Simonin in full), after 0.5 s"
            done
            ktcBelow foam-kl-simonin-start-vs-1d-dpdz \
                "$(python3 -c "import json; r=json.load(open('$c'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))")" \
                0.05 "(dP/dz CFD - 1D)/1D after 0.5 s"
        else
            ktcFail foam-kl-simonin-start-vs-1d "compare-cfd-1d failed: $(tail -3 "$k0/log.compare" | tr '\n' ' ')"
        fi
    fi
fi

q="$work/riser-kl-badCmu"
if ktcKlVariant "$q"
then
    sed -i 's/^\( *Cmu\) *0.09;/\1 1.5;/' "$q/constant/turbulenceProperties.air"
    (cd "$q" && ./Allrun -small > log.Allrun 2>&1)
    ktcExpectFatalLog foam-validate-kl-Cmu "$q/log.twoPhaseEulerFoam" "'Cmu' = 1.5" "(0, 1)"
fi
