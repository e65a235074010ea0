#------------------------------------------------------------------------------
# tests/foam/checks/68-filtered-drag.sh: sourced by tests/foam/Alltest
#     The mesoscale closure in the CFD: ktcFilteredDrag (Igci & Sundaresan
#     2011 with the wall correction of Igci et al. 2012, closures-c
#     ktc_filtered_drag_factor) over WenYu, on the periodic slice's small
#     variant with the default set otherwise, against its 1D twin (riser1d
#     model.filteredDrag igciSundaresan, filter size 2 R) on the CFD's grid.
#     The slice does not settle with this drag (from the twin's profiles it
#     holds the twin's state for about 0.6 s, then -dP/dz wanders by about
#     10 %: docs/foam-wrapper.md), so the check is that the twin's fully
#     developed solution is the CFD's own steady state to start with: 0.5 s
#     from the twin's profiles, averaged over the last 0.25 s, with the
#     tolerances of the periodic check (50-riser-tutorials.sh): relative L2
#     of U < 0.03, V < 0.05, eps < 0.35, Theta < 0.06, -dP/dz within 5 %.
#     The particles' relaxation time (about 0.05 s) is far below 0.5 s, so a
#     drag that differed from the twin's would move the slip within it.
#     Also: a filter size of 0 and a base model that is itself
#     ktcFilteredDrag stop with the key and the allowed values.
#------------------------------------------------------------------------------

# ktcFilteredDragVariant dest: the periodic slice with the filtered drag
ktcFilteredDragVariant()
{
    ktcRiserCopy periodic "$1"
    python3 - "$1" << 'EOF2'
import re, sys
d = sys.argv[1]
p = open(d + "/constant/phaseProperties").read()
p, n = re.subn(r"(\(particles in air\)\n    \{\n)        type            WenYu;\n        residualRe      1e-3;\n"
               r"(        swarmCorrection\n        \{\n            type        none;\n        \}\n)",
               r"\1        type            ktcFilteredDrag;\n        filterSize      0.054;\n"
               r"        g               9.81;\n        wallCorrection  on;\n\2"
               r"        baseDrag\n        {\n            type            WenYu;\n            residualRe      1e-3;\n"
               r"            swarmCorrection { type none; }\n        }\n", p)
if n != 1:
    sys.exit("the periodic tutorial's drag entry is not WenYu as expected")
open(d + "/constant/phaseProperties", "w").write(p)
r = open(d + "/riserDict").read()
r, n = re.subn(r"    dragFluctuations off;", "    dragFluctuations off;\n    filteredDrag     igciSundaresan;", r)
if n != 1:
    sys.exit("no dragFluctuations entry in the riserDict")
open(d + "/riserDict", "w").write(r)
EOF2
    [ $? -eq 0 ] || return 1
    sed -i -e "s/^endTime .*/endTime         0.5;/" -e "s/^averageStart .*/averageStart    0.25;/" \
        -e "s/^writeInterval .*/writeInterval   0.25;/" "$1/system/caseSize.small"
    # the case files were edited by hand to match the edited riserDict
    "$KTC_TOP/scripts/foam-case" --restamp "$1" > /dev/null || return 1
    grep -q "type            ktcFilteredDrag;" "$1/constant/phaseProperties" \
    && grep -q "filteredDrag     igciSundaresan;" "$1/riserDict"
}

fd="$work/riser-periodic-filtered-drag"
if ! ktcFilteredDragVariant "$fd"
then
    ktcFail foam-filtered-drag-setup "could not make the filtered-drag variant of the periodic case"
elif ktcRiserRun "$fd" foam-filtered-drag-periodic
then
    "$KTC_TOP/scripts/compare-cfd-1d" --json "$fd/compare.json" "$fd" > "$fd/log.compare" 2>&1
    if [ -f "$fd/compare.json" ]
    then
        c="$fd/compare.json"
        for q in U:0.03 V:0.05 eps:0.35 T:0.06
        do
            k="${q%%:*}"; tol="${q##*:}"
            ktcBelow "foam-filtered-drag-vs-1d-$k" \
                "$(python3 -c "import json; print('%.4g' % json.load(open('$c'))['cases'][0]['l2']['$k'])")" \
                "$tol" "relative L2 of $k against the 1D twin (model.filteredDrag igciSundaresan)"
        done
        ktcBelow foam-filtered-drag-vs-1d-dpdz \
            "$(python3 -c "import json; r=json.load(open('$c'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))")" \
            0.05 "(dP/dz CFD - 1D)/1D"
    else
        ktcFail foam-filtered-drag-vs-1d "compare-cfd-1d failed: $(tail -3 "$fd/log.compare" | tr '\n' ' ')"
    fi
fi

q="$work/riser-filtered-drag-bad"
if ktcFilteredDragVariant "$q"
then
    sed -i 's/^\( *filterSize\) *0.054;/\1 0;/' "$q/constant/phaseProperties"
    (cd "$q" && ./Allrun -small > log.Allrun 2>&1)
    ktcExpectFatalLog foam-validate-filterSize "$q/log.twoPhaseEulerFoam" "'filterSize'" "(0, inf)"
fi
if ktcFilteredDragVariant "$q"
then
    sed -i 's/^\( *\)type            WenYu;/\1type            ktcFilteredDrag;/' "$q/constant/phaseProperties"
    (cd "$q" && ./Allrun -small > log.Allrun 2>&1)
    ktcExpectFatalLog foam-validate-filtered-drag-base "$q/log.twoPhaseEulerFoam" "'type' = ktcFilteredDrag" "is not a homogeneous drag model"
fi
