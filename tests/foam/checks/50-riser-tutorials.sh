#------------------------------------------------------------------------------
# tests/foam/checks/50-riser-tutorials.sh: sourced by tests/foam/Alltest
#     The riser tutorials' small variants (Allrun -small), run on copies:
#     - wedge (project models): runs to its end time, no NaN, solids in = out
#       over the averaging window; on 2 processes it completes and its
#       profiles match the serial run's;
#     - wedgeBuiltin (OpenFOAM's kineticTheory + kEpsilon): runs, no NaN,
#       solids in = out;
#     - periodic: runs, no NaN, solids inventory constant, gas superficial
#       velocity held, profiles and pressure gradient within a stated
#       distance of the 1D twin; and without the Theta part of the particle
#       pressure gradient the solids fraction profile is further from it;
#     - periodic: riser1d's default set (model.preset recommended) is
#       selected by name;
#     - ktcJenkinsLougeParticleTheta: e_w = 1.5 and ktcJenkinsLougeParticleSlip:
#       mu_w = 1.5 stop with the key and range.
#     Tolerances (measured values are printed with each PASS):
#       mass balance |G_out - G_in|/G_in              < 1e-2
#       periodic inventory variation in the window    < 1e-4 (measured 3e-7)
#       periodic V_s                                  within 1 % of 10 m/s
#       periodic against 1D (1.5 s of a 24-cell slice from the twin's
#       profiles): relative L2 of U < 0.03, V < 0.05, Theta < 0.06,
#       eps < 0.35; -dP/dz within 5 % (measured with model.preset
#       recommended 0.0004, 0.0013, 0.010, 0.007 and +0.2 %; with
#       zhangReese2003Tuned from a uniform solids fraction 0.001, 0.002,
#       0.015, 0.008 and +1.4 %; with the paper's set before 0.007, 0.022,
#       0.023, 0.28, -1.4 %)
#       serial against parallel profiles (fixed time step) relative L2 < 1e-2
#       (measured 3.5e-3, in V; the time-averaged profiles of a developing
#       transient amplify the decomposed pressure solve's differences; an
#       order of magnitude below the CFD-1D differences being judged)
#------------------------------------------------------------------------------

ktcRiserCopy()
{
    local src="$KTC_TOP/tutorials/riser/$1" dest="$2"
    rm -rf "$dest"
    mkdir -p "$(dirname "$dest")"
    cp -r "$src" "$dest"
    (cd "$dest" && ./Allclean)
}

# ktcExpectFatalLog name log pattern...: the run stopped with a FOAM FATAL
# message containing every pattern
ktcExpectFatalLog()
{
    local name="$1" log="$2"; shift 2
    if [ ! -f "$log" ] || grep -q "^End" "$log" || ! grep -q "FOAM FATAL" "$log"
    then
        ktcFail "$name" "the run did not stop with a FOAM FATAL message ($log)"
        return
    fi
    local p
    for p in "$@"
    do
        if ! grep -qF -- "$p" "$log"
        then
            ktcFail "$name" "message lacks '$p': $(grep -m1 -A3 "FOAM FATAL" "$log" | tr '\n' ' ' | cut -c1-200)"
            return
        fi
    done
    ktcPass "$name" "$(grep -m1 -A2 "FOAM FATAL" "$log" | tail -2 | tr '\n' ' ' | cut -c1-160)"
}

# ktcRiserFixedStep dest: fixed deltaT 5e-4 s (sed, not foamDictionary, which
# would expand the case's #include of caseSize)
ktcRiserFixedStep()
{
    sed -i -e 's/^adjustTimeStep .*/adjustTimeStep  no;/' -e 's/^deltaT .*/deltaT          5e-4;/' \
        "$1/system/controlDict"
    grep -q "^adjustTimeStep  no;" "$1/system/controlDict" \
    && grep -q "^deltaT          5e-4;" "$1/system/controlDict"
}

# ktcRiserRun dest name [Allrun args]: run, check end/NaN, then the summary
ktcRiserRun()
{
    local dest="$1" name="$2"; shift 2
    (cd "$dest" && ./Allrun -small "$@" > log.Allrun 2>&1)
    ktcCheckRun "$dest" "$name-run" || return 1
    if [ ! -f "$dest/postProcessing/summary.json" ]
    then
        ktcFail "$name-post" "no postProcessing/summary.json: $(tail -3 "$dest/log.Allrun" | tr '\n' ' ')"
        return 1
    fi
    ktcPass "$name-run" "$(head -1 "$dest/postProcessing/summary.txt")"
}

# ktcJson file key...: print a value of summary.json (nested keys)
ktcJson()
{
    python3 - "$@" << 'EOF'
import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2:]:
    v = v[k]
print(v)
EOF
}

# ktcBelow name value tol what: PASS if |value| < tol
ktcBelow()
{
    if awk -v v="$2" -v t="$3" 'BEGIN { if (v < 0) v = -v; exit !(v < t) }'
    then
        ktcPass "$1" "$4 = $2 (< $3)"
    else
        ktcFail "$1" "$4 = $2 (not < $3)"
    fi
}

# ktcProfileDiff a.csv b.csv: largest relative L2 difference over eps, U, V, T
ktcProfileDiff()
{
    python3 - "$1" "$2" << 'EOF'
import csv, math, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b), "different radial cell counts"
worst = 0.0
for k in ("eps", "U_m_per_s", "V_m_per_s", "T_m2_per_s2"):
    num = sum((float(x[k]) - float(y[k])) ** 2 for x, y in zip(a, b))
    den = sum(float(x[k]) ** 2 for x in a)
    worst = max(worst, math.sqrt(num / den))
print("%.3g" % worst)
EOF
}

#--- wedge, serial and parallel -----------------------------------------------
# serial and parallel with the same fixed time step (with adjustTimeStep the
# two runs take different steps, and the profiles differ by that, not by the
# decomposition)
w="$work/riser-wedge"
ktcRiserCopy wedge "$w"
ktcRiserFixedStep "$w"
if ktcRiserRun "$w" foam-riser-wedge
then
    s="$w/postProcessing/summary.json"
    ktcBelow foam-riser-wedge-mass "$(ktcJson "$s" mass_balance_rel)" 1e-2 \
        "solids (G_out - G_in)/G_in over the averaging window"

    wp="$work/riser-wedge-parallel"
    ktcRiserCopy wedge "$wp"
    ktcRiserFixedStep "$wp"
    if ktcRiserRun "$wp" foam-riser-wedge-parallel -parallel
    then
        if grep -q "nProcs : 2" "$wp/log.twoPhaseEulerFoam"
        then
            d="$(ktcProfileDiff "$w/postProcessing/profiles.csv" "$wp/postProcessing/profiles.csv")"
            ktcBelow foam-riser-wedge-serial-vs-parallel "$d" 1e-2 \
                "largest relative L2 difference of the eps, U, V, T profiles"
        else
            ktcFail foam-riser-wedge-parallel "the run did not use 2 processes"
        fi
    fi
fi

#--- built-in baseline ----------------------------------------------------------
b="$work/riser-wedgeBuiltin"
ktcRiserCopy wedgeBuiltin "$b"
if ktcRiserRun "$b" foam-riser-wedgeBuiltin
then
    if grep -q "Selecting RAS turbulence model kineticTheory" "$b/log.twoPhaseEulerFoam" \
    && grep -q "Selecting RAS turbulence model kEpsilon" "$b/log.twoPhaseEulerFoam"
    then
        ktcPass foam-riser-wedgeBuiltin-models "kineticTheory and kEpsilon selected"
    else
        ktcFail foam-riser-wedgeBuiltin-models "kineticTheory / kEpsilon not selected"
    fi
    ktcBelow foam-riser-wedgeBuiltin-mass "$(ktcJson "$b/postProcessing/summary.json" mass_balance_rel)" 1e-2 \
        "solids (G_out - G_in)/G_in over the averaging window"
fi

#--- periodic slice against the 1D twin ----------------------------------------
p="$work/riser-periodic"
ktcRiserCopy periodic "$p"
if ktcRiserRun "$p" foam-riser-periodic
then
    s="$p/postProcessing/summary.json"
    ktcBelow foam-riser-periodic-inventory "$(ktcJson "$s" inventory_variation_rel)" 1e-4 \
        "solids inventory variation (max - min)/mean in the averaging window"
    vs="$(ktcJson "$s" Vs_profile_m_per_s)"
    ktcBelow foam-riser-periodic-Vs "$(awk -v v="$vs" 'BEGIN { print (v - 10)/10 }')" 1e-2 \
        "(V_s - 10)/10 at the measuring height"

    "$KTC_TOP/scripts/compare-cfd-1d" --json "$p/compare.json" "$p" > "$p/log.compare" 2>&1
    if [ -f "$p/compare.json" ]
    then
        c="$p/compare.json"
        for q in U:0.03 V:0.05 eps:0.35 T:0.06
        do
            k="${q%%:*}"; tol="${q##*:}"
            ktcBelow "foam-riser-periodic-vs-1d-$k" \
                "$(python3 -c "import json; print('%.4g' % json.load(open('$c'))['cases'][0]['l2']['$k'])")" \
                "$tol" "relative L2 of $k against the 1D twin"
        done
        ktcBelow foam-riser-periodic-vs-1d-dpdz \
            "$(python3 -c "import json; r=json.load(open('$c'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))")" \
            0.05 "(dP/dz CFD - 1D)/1D"

        # the Theta part of grad P_s is what moves the solids to the axis:
        # particlePressureForce split without it (thetaPressureGradient off)
        po="$work/riser-periodic-noThetaGradient"
        ktcRiserCopy periodic "$po"
        foamDictionary "$po/constant/turbulenceProperties.particles" \
            -entry RAS/ktcPeiranoLecknerKineticTheoryCoeffs/particlePressureForce -add split > /dev/null
        foamDictionary "$po/constant/turbulenceProperties.particles" \
            -entry RAS/ktcPeiranoLecknerKineticTheoryCoeffs/thetaPressureGradient -set off > /dev/null
        if ktcRiserRun "$po" foam-riser-periodic-noThetaGradient
        then
            "$KTC_TOP/scripts/compare-cfd-1d" --json "$po/compare.json" "$po" > "$po/log.compare" 2>&1
            l2on="$(python3 -c "import json; print('%.4g' % json.load(open('$c'))['cases'][0]['l2']['eps'])")"
            l2off="$(python3 -c "import json; print('%.4g' % json.load(open('$po/compare.json'))['cases'][0]['l2']['eps'])")"
            if awk -v a="$l2on" -v b="$l2off" 'BEGIN { exit !(a < b) }'
            then
                ktcPass foam-riser-periodic-theta-gradient "eps L2 against 1D: $l2on with the Theta part of grad P_s, $l2off without"
            else
                ktcFail foam-riser-periodic-theta-gradient "eps L2 against 1D not smaller with the Theta term: $l2on vs $l2off"
            fi
        fi
    else
        ktcFail foam-riser-periodic-vs-1d "compare-cfd-1d failed: $(tail -3 "$p/log.compare" | tr '\n' ' ')"
    fi
fi

#--- the periodic case selects the recommended set by name --------------------
if [ -f "$p/log.twoPhaseEulerFoam" ]
then
    missing=""
    for pat in "Selecting RAS turbulence model ktcMixingLengthPsi" "eddyViscosity   mixingLengthFloor" \
               "psi             off" "Selecting RAS turbulence model ktcPeiranoLecknerKineticTheory" \
               "freePath        hrenyaSinclair;" "sourceForm      simonin"
    do
        grep -qF -- "$pat" "$p/log.twoPhaseEulerFoam" || missing="$missing '$pat'"
    done
    for pat in "ktcJenkinsLougeParticleSlip:0/U.particles" "ktcJenkinsLougeParticleTheta:0/Theta.particles"
    do
        grep -q "type *${pat%%:*};" "$p/${pat#*:}" || missing="$missing '${pat%%:*}'"
    done
    if [ -z "$missing" ]
    then
        ktcPass foam-riser-periodic-recommended-set "ktcMixingLengthPsi mixingLengthFloor psi off, ktcPeiranoLecknerKineticTheory freePath hrenyaSinclair sourceForm simonin, ktcJenkinsLouge walls (riser1d model.preset recommended)"
    else
        ktcFail foam-riser-periodic-recommended-set "not found:$missing"
    fi
fi

#--- ktcJenkinsLougeParticleSlip: a coefficient out of range stops the run -----
q="$work/riser-badWallSlip"
ktcRiserCopy periodic "$q"
sed -i 's/^\( *frictionCoefficient\) 0.092;/\1 1.5;/' "$q/0.orig/U.particles"
if grep -q "frictionCoefficient 1.5;" "$q/0.orig/U.particles"
then
    (cd "$q" && ./Allrun -small > log.Allrun 2>&1)
    ktcExpectFatalLog foam-validate-wall-slip-mu_w "$q/log.twoPhaseEulerFoam" \
        "'frictionCoefficient' = 1.5" "[0, 1]"
else
    ktcFail foam-validate-wall-slip-mu_w "could not set frictionCoefficient in the copy"
fi

#--- ktcJenkinsLougeParticleTheta: a coefficient out of range stops the run ----
q="$work/riser-badWallTheta"
ktcRiserCopy periodic "$q"
sed -i 's/^\( *restitutionCoefficient\) 0.9;/\1 1.5;/' "$q/0.orig/Theta.particles"
if grep -q "restitutionCoefficient 1.5;" "$q/0.orig/Theta.particles"
then
    (cd "$q" && ./Allrun -small > log.Allrun 2>&1)
    ktcExpectFatalLog foam-validate-wall-Theta-e_w "$q/log.twoPhaseEulerFoam" \
        "'restitutionCoefficient' = 1.5" "(0, 1]"
else
    ktcFail foam-validate-wall-Theta-e_w "could not set restitutionCoefficient in the copy"
fi
