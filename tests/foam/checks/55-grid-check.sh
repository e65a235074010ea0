#------------------------------------------------------------------------------
# tests/foam/checks/55-grid-check.sh: sourced by tests/foam/Alltest
#     A short grid check of the periodic slice with the tutorials' gas wall
#     treatment (Spalding's nutUSpaldingWallFunction with the van
#     Driest-damped mixing length, wall-graded mesh): the small variant on 12
#     and 24 radial cells (wallGrading 0.01, 4 axial cells), 0.4 s (about 600
#     steps) from the 1D twin's profiles, averaged over the last 0.2 s.
#     Checks: each run ends without NaN; the -dP/dz of each is within 12 % of
#     its own 1D twin (scripts/compare-cfd-1d), and the two meshes' -dP/dz
#     are within 6 % of each other. Measured with model.preset recommended:
#     +0.19 % and +0.22 % against the twins (406.1 and 410.7 Pa/m), the
#     meshes 1.1 % apart; with zhangReese2003Tuned, whose wall annulus is
#     still forming at 0.4 s: -8.7 % on 24 cells (-3 % at 1 s, +2 %
#     developed), 1.5 % apart (twins 1190 and 1238 Pa/m); with the former
#     log-law nutUWallFunction, an undamped mixing length and wallGrading
#     0.25 the twins of 12 and 24 cells gave 681 and 737 Pa/m.
#     The full grid study (24, 48, 96 cells to steady state) is
#     scripts/cfd-cross-check --run --grid, outside ./Alltest.
#------------------------------------------------------------------------------

ktcGridRun()
{
    local n="$1" dest="$work/riser-grid-nr$1"
    ktcRiserCopy periodic "$dest"
    sed -i -e "s/^nr .*/nr              $n;/" -e "s/^endTime .*/endTime         0.4;/" \
        -e "s/^averageStart .*/averageStart    0.2;/" -e "s/^writeInterval .*/writeInterval   0.2;/" \
        "$dest/system/caseSize.small"
    ktcRiserRun "$dest" "foam-grid-check-nr$n" || return 1
    "$KTC_TOP/scripts/compare-cfd-1d" --json "$dest/compare.json" "$dest" > "$dest/log.compare" 2>&1 || {
        ktcFail "foam-grid-check-nr$n-vs-1d" "compare-cfd-1d failed: $(tail -3 "$dest/log.compare" | tr '\n' ' ')"
        return 1
    }
    ktcBelow "foam-grid-check-nr$n-vs-1d-dpdz" \
        "$(python3 -c "import json; r=json.load(open('$dest/compare.json'))['cases'][0]; print('%.4g' % ((r['dpdz_cfd'] - r['dpdz_1d'])/r['dpdz_1d']))")" \
        0.12 "(dP/dz CFD - 1D twin)/1D twin, $n radial cells"
}

if ktcGridRun 12 && ktcGridRun 24
then
    ktcBelow foam-grid-check-dpdz-12-vs-24 \
        "$(python3 -c "
import json
a = json.load(open('$work/riser-grid-nr12/compare.json'))['cases'][0]['dpdz_cfd']
b = json.load(open('$work/riser-grid-nr24/compare.json'))['cases'][0]['dpdz_cfd']
print('%.4g' % ((a - b) / b))")" \
        0.06 "(dP/dz 12 cells - 24 cells)/24 cells, CFD"
fi
