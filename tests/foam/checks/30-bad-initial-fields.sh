#------------------------------------------------------------------------------
# tests/foam/checks/30-bad-initial-fields.sh: sourced by tests/foam/Alltest
#     A riser started from an impossible field is stopped by the model with a
#     FatalError naming the closure, the cell and its inputs (the documented
#     behaviour, docs/foam-wrapper.md), not run on with clipped or NaN values:
#     - Theta.particles negative (KTC_ETEMP),
#     - alpha.particles above alphaMax (KTC_EEPS).
#------------------------------------------------------------------------------
c="$work/riser-badTheta"
ktcPrepareRiser "$c" 10
ktcSetEntry "$c" 0/Theta.particles internalField "uniform -1"
ktcExpectFatal foam-initial-negative-Theta "$c" "KTC_ETEMP" "at cell index" "Theta.particles=-1"

c="$work/riser-badAlpha"
ktcPrepareRiser "$c" 10
ktcSetEntry "$c" 0/alpha.particles internalField "uniform 0.7"
ktcSetEntry "$c" 0/alpha.air internalField "uniform 0.3"
ktcExpectFatal foam-initial-alpha-above-alphaMax "$c" "KTC_EEPS" "at cell index" "alpha.particles"
