#------------------------------------------------------------------------------
# tests/foam/checks/45-foam-case.sh: sourced by tests/foam/Alltest
#     scripts/foam-case (the riser case generator) against OpenFOAM:
#     - for the periodic and the wedge case, each with R = 0.027 m and
#       R = 0.05 m in the riserDict, blockMesh and checkMesh accept the mesh
#       it writes, and the mesh's radius (the largest distance of a point from
#       the axis) is the riserDict's R to 1e-6 (so R in the riserDict alone
#       sets the mesh extent);
#     - a wedge written with its fields from the 1D profiles (--init profiles,
#       R = 0.05 m, 8 x 10 cells) runs 20 time steps without NaN.
#     Small meshes, a few seconds in all.
#------------------------------------------------------------------------------

fcWork="$work/foam-case"
rm -rf "$fcWork" && mkdir -p "$fcWork"
fcSrc="$KTC_TOP/tutorials/riser/wedge/riserDict"

# ktcMeshRadius case: the largest sqrt(x^2 + z^2) of constant/polyMesh/points
ktcMeshRadius()
{
    python3 - "$1/constant/polyMesh/points" << 'EOF2'
import math, re, sys
pts = re.findall(r"\(([-\d.eE+]+) ([-\d.eE+]+) ([-\d.eE+]+)\)", open(sys.argv[1]).read())
print("%.9g" % max(math.hypot(float(p[0]), float(p[2])) for p in pts))
EOF2
}

for kind in periodic wedge
do
    for R in 0.027 0.05
    do
        name="foam-case-$kind-R$R"
        c="$fcWork/$kind-R$R"
        mkdir -p "$fcWork/src-R$R"
        sed "s/^R .*/R           $R;/" "$fcSrc" > "$fcWork/src-R$R/riserDict"
        if ! "$KTC_TOP/scripts/foam-case" --cells 8 --axial-cells 10 --length 0.5 \
                "$fcWork/src-R$R" "$c" "$kind" > "$fcWork/log.$kind-R$R" 2>&1
        then
            ktcFail "$name" "scripts/foam-case failed: $(tail -1 "$fcWork/log.$kind-R$R")"
            continue
        fi
        ktcRunApp "$c" blockMesh
        ktcRunApp "$c" checkMesh
        if ! grep -q "^End" "$c/log.blockMesh"
        then
            ktcFail "$name" "blockMesh failed: $(grep -m1 -A3 "FOAM FATAL" "$c/log.blockMesh" | tr '\n' ' ' | cut -c1-200)"
            continue
        fi
        if ! grep -q "Mesh OK" "$c/log.checkMesh"
        then
            ktcFail "$name" "checkMesh: $(grep -m3 "\*\*\*" "$c/log.checkMesh" | tr '\n' ' ' | cut -c1-200)"
            continue
        fi
        r="$(ktcMeshRadius "$c")"
        if awk -v r="$r" -v R="$R" 'BEGIN { d = (r - R)/R; if (d < 0) d = -d; exit !(d < 1e-6) }'
        then
            ktcPass "$name" "blockMesh and checkMesh (Mesh OK); mesh radius $r m for riserDict R = $R m"
        else
            ktcFail "$name" "mesh radius $r m, riserDict R = $R m"
        fi
    done
done

# R changed in the riserDict alone changed the mesh extent
r1="$(ktcMeshRadius "$fcWork/wedge-R0.027" 2>/dev/null)"
r2="$(ktcMeshRadius "$fcWork/wedge-R0.05" 2>/dev/null)"
if [ -n "$r1" ] && [ -n "$r2" ] && awk -v a="$r1" -v b="$r2" 'BEGIN { exit !(b / a > 1.8 && b / a < 1.9) }'
then
    ktcPass foam-case-R-sets-mesh "mesh radius $r1 m -> $r2 m with R 0.027 -> 0.05 in the riserDict only"
else
    ktcFail foam-case-R-sets-mesh "mesh radius $r1 m -> $r2 m (expected the ratio 0.05/0.027)"
fi

# a generated wedge with 1D-profile initial fields runs a few steps
c="$fcWork/wedge-profiles"
if "$KTC_TOP/scripts/foam-case" --cells 8 --axial-cells 10 --length 0.5 --end-time 0.002 \
        --write-interval 0.002 --average-start 0 --init profiles \
        "$fcWork/src-R0.05" "$c" wedge > "$fcWork/log.wedge-profiles" 2>&1
then
    rm -rf "$c/0" && cp -r "$c/0.orig" "$c/0"
    ktcRunApp "$c" blockMesh
    (cd "$c" && ./setInitial > log.setInitial 2>&1)
    sed -i -e 's/^adjustTimeStep .*/adjustTimeStep  no;/' -e 's/^deltaT .*/deltaT          1e-4;/' "$c/system/controlDict"
    if ! grep -q "nonuniform List<scalar> 80" "$c/0/alpha.particles"
    then
        ktcFail foam-case-init-profiles "setInitial did not write the 1D profiles: $(tail -1 "$c/log.setInitial")"
    else
        ktcRunApp "$c" twoPhaseEulerFoam
        if ktcCheckRun "$c" foam-case-init-profiles
        then
            ktcPass foam-case-init-profiles "20 steps from the 1D profiles (R = 0.05 m): $(cat "$c/log.setInitial")"
        fi
    fi
else
    ktcFail foam-case-init-profiles "scripts/foam-case failed: $(tail -1 "$fcWork/log.wedge-profiles")"
fi
