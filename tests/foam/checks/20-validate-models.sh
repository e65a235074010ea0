#------------------------------------------------------------------------------
# tests/foam/checks/20-validate-models.sh: sourced by tests/foam/Alltest
#     Coefficient validation of the RAS models (FatalIOError naming the key
#     and the allowed range)
#------------------------------------------------------------------------------
vr="$work/riser-validate"
kt=RAS/ktcPeiranoLecknerKineticTheoryCoeffs

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/e" 1.5
ktcExpectFatal foam-validate-e-range "$vr" "'e'" "(0, 1]"

ktcPrepareRiser "$vr" 2
foamDictionary "$vr/constant/turbulenceProperties.particles" -entry "$kt/e" -remove > /dev/null
ktcExpectFatal foam-validate-e-missing "$vr" "Missing coefficient 'e'"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.air RAS/ktcMixingLengthPsiCoeffs/R -0.01
ktcExpectFatal foam-validate-R-range "$vr" "'R'" "(0, inf)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles RAS/kineticTheoryCoeffs/alphaMax 0.6
ktcExpectFatal foam-validate-JJ-alphaMax "$vr" "'alphaMax'" "Johnson-Jackson"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/relaxationTime" sometimes
ktcExpectFatal foam-validate-relaxationTime "$vr" "'relaxationTime'" "(drag none)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/particlePressureForce" both
ktcExpectFatal foam-validate-particlePressureForce "$vr" "'particlePressureForce'" "(split gradient)"

# the whole gradient has the Theta part: switching it off contradicts it
ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/thetaPressureGradient" off
ktcExpectFatal foam-validate-thetaPressureGradient "$vr" "'thetaPressureGradient' = off" "particlePressureForce split"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/phaseProperties particles/constantCoeffs/d -1e-4
ktcExpectFatal foam-validate-negative-diameter "$vr" "'d'" "(0, inf)"

# the recommended set's switches (ktcPeiranoLecknerKineticTheory, ktcMixingLengthPsi)
ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/freePath" hrenyaSinclair
ktcExpectFatal foam-validate-freePath-L-missing "$vr" "Missing coefficient 'L'" "(0, inf)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/freePath" sometimes
ktcExpectFatal foam-validate-freePath "$vr" "'freePath'" "(unbounded hrenyaSinclair hrenyaSinclairAllKinetic)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/sourceForm" bogus
ktcExpectFatal foam-validate-sourceForm "$vr" "'sourceForm'" "(paper koch simonin)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.particles "$kt/sourceForm" simonin
ktcExpectFatal foam-validate-sourceForm-simonin-R-missing "$vr" "Missing coefficient 'R'" "(0, inf)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.air RAS/ktcMixingLengthPsiCoeffs/eddyViscosity bogus
ktcExpectFatal foam-validate-eddyViscosity "$vr" "'eddyViscosity'" "(mixingLength mixingLengthFloor reichardt)"

ktcPrepareRiser "$vr" 2
ktcSetEntry "$vr" constant/turbulenceProperties.air RAS/ktcMixingLengthPsiCoeffs/kappa 1.5
ktcExpectFatal foam-validate-kappa-range "$vr" "'kappa'" "(0, 1)"
