#------------------------------------------------------------------------------
# tests/foam/checks/65-recommended-set.sh: sourced by tests/foam/Alltest
#     The two-phase exchange budget in twoPhaseEulerFoam, and the earlier
#     default model set still selectable by name.
#     - The periodic tutorial (riser1d's default, model.preset recommended:
#       Simonin's covariance source, Hrenya & Sinclair's dilute-term bound)
#       with writeDiagnostics on: the model logs the budget at each write
#       time; the particles' gain from the gas over what the gas has to give
#       (drag work plus gas-stress work) must be <= 1 and within 25 % of the
#       twin's summary.json source_over_available; and the mechanical
#       budget of the same line (pressure work = lifting + drag work +
#       gas-stress work + solids shear + solids wall work, riser1d's
#       energy_budget_W_per_m): each term's share of the pressure work
#       within 10 % of the twin's, and the CFD's imbalance below 0.01
#       (measured: shares within 1 % of the twin's, imbalance 0.0013).
#     - The same slice written by scripts/foam-case with model.preset
#       zhangReese2003Tuned (the paper's source, eq. 10, which gives the
#       particles more energy than the gas has): it must select sourceForm
#       paper and freePath hrenyaSinclairAllKinetic by name, run to its end
#       without NaN, stay near its own twin (relative L2 of U < 0.03 and of
#       eps < 0.35, -dP/dz within 5 %, the tutorials' tolerances of
#       50-riser-tutorials.sh), and its logged budget must be above 1 like
#       its twin's: the diagnostic tells a set that creates energy from one
#       that does not. Measured values are printed with each PASS.
#------------------------------------------------------------------------------

# ktcBudget case: "<CFD source/available> <twin's source_over_available>"
ktcBudget()
{
    python3 - "$1/log.twoPhaseEulerFoam" "$1/oneD/summary.json" << 'EOF2'
import json, re, sys
lines = [l for l in open(sys.argv[1]) if l.startswith("ktc energy budget")]
one = json.load(open(sys.argv[2]))["energy_budget_W_per_m"]["source_over_available"]
if not lines:
    print("none %s" % one)
else:
    print("%s %s" % (re.search(r"source/available (\S+)", lines[-1]).group(1), one))
EOF2
}

# ktcDiagnosticsOn case: writeDiagnostics on in the particle model's coefficients
ktcDiagnosticsOn()
{
    foamDictionary "$1/constant/turbulenceProperties.particles" \
        -entry RAS/ktcPeiranoLecknerKineticTheoryCoeffs/writeDiagnostics -add on > /dev/null 2>&1 \
    && grep -q "writeDiagnostics *on;" "$1/constant/turbulenceProperties.particles"
}

# ktcMechanicalBudget case: one line per term, "<term> <CFD share> <twin share>"
# (share: the term over the pressure work), then "imbalance <CFD> <twin>"
ktcMechanicalBudget()
{
    python3 - "$1/log.twoPhaseEulerFoam" "$1/oneD/summary.json" << 'EOF2'
import json, re, sys
lines = [l for l in open(sys.argv[1]) if l.startswith("ktc energy budget")]
one = json.load(open(sys.argv[2]))["energy_budget_W_per_m"]
names = [("lifting", "lifting"), ("drag work", "drag_work"),
         ("gas-stress work", "gas_stress_work"), ("solids shear", "solids_shear"),
         ("solids wall work", "solids_wall_work")]
if not lines:
    sys.exit(0)
num = r"([-+0-9.eE]+)"
pw = float(re.search(r"pressure work " + num, lines[-1]).group(1))
for label, key in names:
    v = float(re.search(re.escape(label) + " " + num, lines[-1]).group(1))
    print("%s %.5g %.5g" % (key, v / pw, one[key] / one["pressure_work"]))
print("imbalance %s %s" % (re.search(r"imbalance " + num, lines[-1]).group(1),
                           one["relative_imbalance"]))
EOF2
}

#--- the default set's budget ------------------------------------------------
rs="$work/riser-periodic-budget"
ktcRiserCopy periodic "$rs"
if ! ktcDiagnosticsOn "$rs"
then
    ktcFail foam-recommended-setup "could not set writeDiagnostics in the periodic tutorial's copy"
elif ktcRiserRun "$rs" foam-recommended-periodic
then
    budget=$(ktcBudget "$rs")
    cfdr=${budget%% *}; oner=${budget##* }
    if [ "$cfdr" != none ] && awk -v c="$cfdr" -v o="$oner" 'BEGIN { d = (c - o) / o; if (d < 0) d = -d; exit !(c <= 1 && d < 0.25) }'
    then
        ktcPass foam-recommended-energy-budget "source/available $cfdr in the CFD's log, $oner in the twin's summary.json"
    else
        ktcFail foam-recommended-energy-budget "source/available $cfdr in the CFD's log, $oner in the twin's summary.json (<= 1 and within 25 % expected)"
    fi
    mech="$(ktcMechanicalBudget "$rs")"
    if [ -z "$mech" ]
    then
        ktcFail foam-recommended-mechanical-budget "no 'ktc energy budget' line with the mechanical terms in the log"
    else
        while read -r term cfd one
        do
            if [ "$term" = imbalance ]
            then
                ktcBelow foam-recommended-mechanical-imbalance "$cfd" 0.01 \
                    "|pressure work - sum of the terms| / (|pressure work| + |sum|) in the CFD (twin $one)"
            elif awk -v c="$cfd" -v o="$one" 'BEGIN { d = (c - o) / o; if (d < 0) d = -d; exit !(d < 0.1) }'
            then
                ktcPass "foam-recommended-budget-$term" "share of the pressure work $cfd in the CFD, $one in the twin"
            else
                ktcFail "foam-recommended-budget-$term" "share of the pressure work $cfd in the CFD, $one in the twin (within 10 % expected)"
            fi
        done <<< "$mech"
    fi
fi

#--- the earlier default, zhangReese2003Tuned ----------------------------------
rz="$work/riser-periodic-zhangReese2003Tuned"
ktcRiserCopy periodic "$rz"
sed -i 's/^\( *preset *\)recommended;.*/\1zhangReese2003Tuned;/' "$rz/riserDict"
if ! grep -q "preset *zhangReese2003Tuned;" "$rz/riserDict" \
   || ! "$KTC_TOP/scripts/foam-case" --update "$rz" > "$rz/log.foam-case" 2>&1 \
   || ! ktcDiagnosticsOn "$rz" \
   || ! "$KTC_TOP/scripts/foam-case" --restamp "$rz" > /dev/null 2>&1
then
    ktcFail foam-zhangReese-setup "could not write the periodic case with model.preset zhangReese2003Tuned: $(tail -1 "$rz/log.foam-case" 2>/dev/null)"
elif ktcRiserRun "$rz" foam-zhangReese-periodic
then
    if grep -q "sourceForm *paper" "$rz/log.twoPhaseEulerFoam" \
       && grep -q "freePath *hrenyaSinclairAllKinetic;" "$rz/log.twoPhaseEulerFoam"
    then
        ktcPass foam-zhangReese-selected "sourceForm paper, freePath hrenyaSinclairAllKinetic selected by name"
    else
        ktcFail foam-zhangReese-selected "sourceForm paper or freePath hrenyaSinclairAllKinetic not in the run's coefficients"
    fi
    budget=$(ktcBudget "$rz")
    cfdr=${budget%% *}; oner=${budget##* }
    if [ "$cfdr" != none ] && awk -v c="$cfdr" -v o="$oner" 'BEGIN { exit !(c > 1 && o > 1) }'
    then
        ktcPass foam-zhangReese-energy-budget "source/available $cfdr in the CFD's log, $oner in the twin's summary.json (both above 1: the set creates energy)"
    else
        ktcFail foam-zhangReese-energy-budget "source/available $cfdr in the CFD's log, $oner in the twin's summary.json (both > 1 expected)"
    fi
    "$KTC_TOP/scripts/compare-cfd-1d" --json "$rz/compare.json" "$rz" > "$rz/log.compare" 2>&1
    if [ -f "$rz/compare.json" ]
    then
        c="$rz/compare.json"
        for q in U:0.03 eps:0.35
        do
            k="${q%%:*}"; tol="${q##*:}"
            ktcBelow "foam-zhangReese-periodic-vs-1d-$k" \
                "$(python3 -c "import json; print('%.4g' % json.load(open('$c'))['cases'][0]['l2']['$k'])")" \
                "$tol" "relative L2 of $k against the 1D twin"
        done
        ktcBelow foam-zhangReese-periodic-vs-1d-dpdz \
            "$(python3 -c "import json; r=json.load(open('$c'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))")" \
            0.05 "(dP/dz CFD - 1D)/1D"
    else
        ktcFail foam-zhangReese-periodic-vs-1d "compare-cfd-1d failed: $(tail -3 "$rz/log.compare" | tr '\n' ' ')"
    fi
fi
