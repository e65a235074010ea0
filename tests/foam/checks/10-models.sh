#------------------------------------------------------------------------------
# tests/foam/checks/10-models.sh: sourced by tests/foam/Alltest
#     - Peirano-Leckner viscosity/conductivity sub-models in fluidisedBed
#     - the riser smoke case (ktcPeiranoLecknerKineticTheory + ktcMixingLengthPsi)
#     - each term of eq. (5) switched off in turn
#     - 2-process decomposed runs: C twins vs built-in (bit-identical), and
#       the riser serial vs parallel
#------------------------------------------------------------------------------
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
riserSrc="$top/tutorials/foam-smoke/riser"

# ktcPrepareRiser dest nSteps
ktcPrepareRiser()
{
    local dest="$1" n="$2"
    rm -rf "$dest"
    mkdir -p "$dest"
    cp -r "$riserSrc/0.orig" "$riserSrc/constant" "$riserSrc/system" "$dest/"
    rm -rf "$dest/constant/polyMesh"
    cp -r "$dest/0.orig" "$dest/0"
    local endTime
    endTime="$(awk -v n="$n" 'BEGIN { printf "%.8g", n*5e-5 }')"
    ktcSetEntry "$dest" system/controlDict endTime "$endTime"
    ktcSetEntry "$dest" system/controlDict writeInterval "$n"
    ktcSetEntry "$dest" system/controlDict libs '("libktcFoamModels.so")'
    ktcRunApp "$dest" blockMesh
}

# ktcRunParallel case
ktcRunParallel()
{
    local c="$1"
    (
        cd "$c" || exit 1
        decomposePar -force > log.decomposePar 2>&1 || exit 1
        mpirun -np 2 twoPhaseEulerFoam -parallel > log.twoPhaseEulerFoam 2>&1 || exit 1
        reconstructPar -latestTime > log.reconstructPar 2>&1 || exit 1
    )
}

ktcSetDecompose()
{
    cat > "$1/system/decomposeParDict" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (1 2 1); }
EOD
}

#--- Peirano-Leckner sub-models inside OpenFOAM's kineticTheory ----------------------
pl="$work/fluidisedBed-PeiranoLeckner"
rm -rf "$pl"; cp -r "$base" "$pl"; ktcUseLib "$pl"
ktcSetSubModels "$pl" ktcPaperLunSavage ktcPeiranoLeckner ktcPeiranoLeckner ktcLun
ktcRunApp "$pl" twoPhaseEulerFoam
if ktcCheckRun "$pl" foam-PeiranoLeckner-submodels
then
    ktcPass foam-PeiranoLeckner-submodels "fluidisedBed, $nSteps steps with" \
        "ktcPaperLunSavage/ktcPeiranoLeckner/ktcPeiranoLeckner/ktcLun, no NaN"
fi

#--- Riser smoke case ------------------------------------------------------------
riserSteps=100
riser="$work/riser-serial"
if ! ktcPrepareRiser "$riser" "$riserSteps"
then
    ktcFail foam-riser-prepare "blockMesh failed (see $riser/log.blockMesh)"
else
    ktcRunApp "$riser" twoPhaseEulerFoam
    if ktcCheckRun "$riser" foam-riser-smoke
    then
        lim="$(grep "limiters" "$riser/log.twoPhaseEulerFoam" | tail -1 | sed 's/^[^:]*: //')"
        ktcPass foam-riser-smoke "$riserSteps steps, no NaN; $lim"
        nLow="$(grep "limiters" "$riser/log.twoPhaseEulerFoam" | tail -1 \
              | sed -n 's/.*Theta<0 [0-9]*\/\([0-9]*\).*/\1/p')"
        tMin="$(awk '/^internalField/{s=1;next} s==1&&/^\(/{s=2;next} s==2&&/^\)/{exit}
                   s==2{v=$1+0; if(n==0||v<m)m=v; n++} END{print m}' \
                   "$riser/$(ktcLatestTime "$riser")/Theta.particles")"
        if [ "$nLow" = 0 ] && ! ktcLess "$tMin" 0
        then
            ktcPass foam-riser-theta-positive "the safety clip Theta<0 never acted" \
                    "in $riserSteps steps; min(Theta) = $tMin"
        else
            ktcFail foam-riser-theta-positive "Theta<0 clip acted in $nLow cells; min(Theta) = $tMin"
        fi
    fi
fi

#--- Each term of eq. (5) off in turn -----------------------------------------------
for term in conduction shearProduction pressureWork collisionalDissipation \
            dragDissipation gasTurbulenceSource
do
    c="$work/riser-no-$term"
    ktcPrepareRiser "$c" 20 || { ktcFail "foam-riser-term-$term-off" "blockMesh failed"; continue; }
    ktcSetEntry "$c" constant/turbulenceProperties.particles \
        "RAS/ktcPeiranoLecknerKineticTheoryCoeffs/$term" off
    ktcRunApp "$c" twoPhaseEulerFoam
    if ktcCheckRun "$c" "foam-riser-term-$term-off"
    then
        tMax="$(grep "limiters" "$c/log.twoPhaseEulerFoam" | tail -1 | sed -n 's/.*max(Theta) \([^ ]*\).*/\1/p')"
        ktcPass "foam-riser-term-$term-off" "20 steps, max(Theta) = $tMax"
    fi
done

#--- Parallel: C twins vs built-in, both decomposed ----------------------------------
if [ -n "$firstRef" ]
then
    pb="$work/parallel-builtin"; pk="$work/parallel-ktc"
    rm -rf "$pb" "$pk"
    cp -r "$work/parity-tutorial-builtin" "$pb"; cp -r "$work/parity-tutorial-ktc" "$pk"
    t="$(ktcLatestTime "$pb")"
    rm -rf "$pb/$t" "$pk/$t"
    ktcSetDecompose "$pb"; ktcSetDecompose "$pk"
    if ktcRunParallel "$pb" && ktcRunParallel "$pk"
    then
        ktcCompareCases "$pb" "$pk" "$t" $fields > "$work/parallel-parity.txt"
        if [ "$ktcCompareOK" = true ] && ! ktcLess "$parityTol" "$ktcMaxRel"
        then
            ktcPass foam-parallel-parity "fluidisedBed on 2 processes (simple 1x2):" \
                    "C twins vs built-in, largest relative difference $ktcMaxRel"
        else
            ktcFail foam-parallel-parity "largest relative difference $ktcMaxRel (see $work/parallel-parity.txt)"
        fi
        ktcCompareCases "$firstRef" "$pb" "$t" $fields > "$work/parallel-vs-serial-builtin.txt"
        echo "# info: built-in kineticTheory fluidisedBed serial vs 2 processes:" \
             "largest relative difference $ktcMaxRel ($nSteps steps, tutorial tolerances)"
    else
        ktcFail foam-parallel-parity "decomposed fluidisedBed run failed (see $pb, $pk)"
    fi
fi

#--- Parallel: riser serial vs 2 processes ---------------------------------------------
# With Johnson-Jackson walls (the paper's) and with slip/zeroGradient walls.
# OpenFOAM v1912's JohnsonJacksonParticleSlip leaves partialSlip's refValue
# uninitialised; ktcPeiranoLecknerKineticTheory sets it to 0 at start-up.
# Without that, two runs of the same case differed by several per cent.
for variant in ${KTC_FOAM_PARALLEL_VARIANTS:-JJWalls}
do
    rs="$work/riser-$variant-serial"; rp="$work/riser-$variant-parallel"
    rm -rf "$rs" "$rp"
    ktcPrepareRiser "$rs" 20 || { ktcFail "foam-riser-parallel-$variant" "blockMesh failed"; continue; }
    # Tight linear-solver tolerances: what remains is the solvers' own
    # (decomposition-dependent) convergence, not the models
    sed -i 's/tolerance       1e-[0-9]*;/tolerance       1e-13;/' "$rs/system/fvSolution"
    if [ "$variant" = slipWalls ]
    then
        foamDictionary "$rs/0/U.particles" -entry boundaryField/walls -set "{ type slip; }" > /dev/null
        foamDictionary "$rs/0/Theta.particles" -entry boundaryField/walls -set "{ type zeroGradient; }" > /dev/null
    fi
    cp -r "$rs" "$rp"
    ktcSetDecompose "$rp"
    ktcRunApp "$rs" twoPhaseEulerFoam
    if ! ktcRunParallel "$rp"
    then
        ktcFail "foam-riser-parallel-$variant" "decomposed run failed (see $rp/log.*)"
        continue
    fi
    ktcCheckRun "$rs" "foam-riser-parallel-$variant-serial-run" || continue
    t="$(ktcLatestTime "$rs")"
    ktcCompareCases "$rs" "$rp" "$t" nut.air nut.particles > "$work/riser-$variant-parallel-nut.txt"
    nutRel="$ktcMaxRel"
    ktcCompareCases "$rs" "$rp" "$t" alpha.particles alpha.air U.particles U.air p Theta.particles \
        > "$work/riser-$variant-parallel.txt"
    if [ "$ktcCompareOK" = true ] && ! ktcLess 1e-3 "$ktcMaxRel"
    then
        ktcPass "foam-riser-parallel-$variant" "riser 20 steps serial vs 2 processes (simple 1x2)," \
                "solver tolerances 1e-13: largest relative difference $ktcMaxRel" \
                "(alpha, U, p, Theta); derived nut.air/nut.particles $nutRel"
    else
        ktcFail "foam-riser-parallel-$variant" "largest relative difference $ktcMaxRel > 1e-3" \
                "or fields missing (see $work/riser-$variant-parallel.txt)"
    fi

    # Determinism: the same serial case again, from a folder with another name
    if [ "$variant" = JJWalls ]
    then
        rd="$work/riser-JJWalls-serial-again-with-a-longer-name"
        rm -rf "$rd"
        cp -r "$rs" "$rd"
        rm -rf "$rd/$t" "$rd"/log.*
        ktcRunApp "$rd" twoPhaseEulerFoam
        ktcCompareCases "$rs" "$rd" "$t" alpha.particles U.particles U.air p Theta.particles \
            > "$work/riser-JJWalls-repeat.txt"
        if [ "$ktcCompareOK" = true ] && [ "$ktcMaxRel" = 0 ]
        then
            ktcPass foam-riser-deterministic "the same JJ-wall riser run twice: bit-identical"
        else
            ktcFail foam-riser-deterministic "two runs of the same case differ: $ktcMaxRel"
        fi
    fi
done

#--- ktcJohnsonJacksonParticleSlip with OpenFOAM's own kineticTheory -------------------
# (the stock condition with partialSlip's refValue initialised to 0)
for c in "$work/riser-stockKT-ktcJJ" "$work/riser-stockKT-ktcJJ-again-with-a-longer-name"
do
    ktcPrepareRiser "$c" 10 || continue
    f="$c/constant/turbulenceProperties.particles"
    foamDictionary "$f" -entry RAS/RASModel -set kineticTheory > /dev/null
    foamDictionary "$f" -entry RAS/kineticTheoryCoeffs -set "{ equilibrium off; e 0.98; alphaMax 0.645;
        alphaMinFriction 0.5; residualAlpha 1e-6; viscosityModel ktcGidaspow; conductivityModel ktcGidaspow;
        granularPressureModel ktcLun; frictionalStressModel JohnsonJackson; radialModel ktcLunSavage;
        JohnsonJacksonCoeffs { Fr 0.05; eta 2; p 5; phi 28.5; alphaDeltaMin 0.05; } }" > /dev/null
    foamDictionary "$c/0/U.particles" -entry boundaryField/walls/type -set ktcJohnsonJacksonParticleSlip > /dev/null
    ktcRunApp "$c" twoPhaseEulerFoam
done
c1="$work/riser-stockKT-ktcJJ"; c2="$work/riser-stockKT-ktcJJ-again-with-a-longer-name"
if ktcCheckRun "$c1" foam-ktcJohnsonJacksonParticleSlip && ktcCheckRun "$c2" foam-ktcJohnsonJacksonParticleSlip
then
    t="$(ktcLatestTime "$c1")"
    ktcCompareCases "$c1" "$c2" "$t" alpha.particles U.particles U.air p Theta.particles \
        > "$work/riser-stockKT-ktcJJ-repeat.txt"
    if [ "$ktcCompareOK" = true ] && [ "$ktcMaxRel" = 0 ]
    then
        ktcPass foam-ktcJohnsonJacksonParticleSlip "OpenFOAM's kineticTheory (C-twin sub-models)" \
                "with ktcJohnsonJacksonParticleSlip walls, riser 10 steps run twice: bit-identical"
    else
        ktcFail foam-ktcJohnsonJacksonParticleSlip "two runs of the same case differ: $ktcMaxRel"
    fi
fi
