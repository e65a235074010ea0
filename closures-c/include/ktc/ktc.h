/**
 * @file ktc.h
 * @brief closures-c: kinetic-theory closures for gas-solid flow (umbrella header).
 *
 * Families: status.h (error codes), radial.h (g0), pressure.h (P_s),
 * transport.h (viscosities, conductivities), energy.h (granular energy sources
 * and sinks), drag.h (beta), turbulence.h (psi, mixing length, wall function),
 * wall.h (Johnson-Jackson), regime.h (time scales, Stokes and Reynolds
 * numbers, stress ratios, energy shares), reduced.h (the named reduced
 * models). All quantities SI. No global state.
 */
#ifndef KTC_KTC_H
#define KTC_KTC_H

#include "ktc/status.h"
#include "ktc/radial.h"
#include "ktc/pressure.h"
#include "ktc/transport.h"
#include "ktc/particle.h"
#include "ktc/energy.h"
#include "ktc/drag.h"
#include "ktc/turbulence.h"
#include "ktc/wall.h"
#include "ktc/regime.h"
#include "ktc/reduced.h"

#define KTC_VERSION_MAJOR 0
#define KTC_VERSION_MINOR 1
#define KTC_VERSION_PATCH 0

#ifdef __cplusplus
extern "C" {
#endif

/** Library version string, "0.1.0". */
const char *ktc_version(void);

#ifdef __cplusplus
}
#endif
#endif /* KTC_KTC_H */
