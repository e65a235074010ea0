/**
 * @file status.h
 * @brief Status codes shared by every closures-c function.
 *
 * Every public function returns an int from ::ktc_status. 0 is success; a
 * positive value names the first argument that left the function's valid
 * domain. No function writes NaN or inf into an output without returning a
 * non-zero status; on a non-zero status the outputs are left unspecified
 * (scalar forms) or filled up to the failing index (array forms).
 */
#ifndef KTC_STATUS_H
#define KTC_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/** Status codes (stable values: they may be stored in result files). */
typedef enum ktc_status {
    KTC_OK = 0,        /**< success */
    KTC_ENAN = 1,      /**< an input is NaN or infinite */
    KTC_EEPS = 2,      /**< solids fraction outside its domain (negative, or >= eps_max) */
    KTC_ETEMP = 3,     /**< granular temperature negative (or zero where the closure is singular) */
    KTC_EREST = 4,     /**< restitution coefficient outside (0, 1] */
    KTC_EDIAM = 5,     /**< particle diameter not > 0 */
    KTC_EDENS = 6,     /**< density or viscosity not > 0 */
    KTC_EPARAM = 7,    /**< another parameter outside its documented range */
    KTC_ESINGULAR = 8, /**< a documented singular limit was reached (e.g. dilute kinetic viscosity with no gas) */
    KTC_EARG = 9,      /**< NULL pointer where an output or input array is required */
    KTC_EMODEL = 10,   /**< unknown model selector */
    KTC_ENOCONV = 11,  /**< an iterative evaluation (root finder) did not converge */
    KTC_ERANGE = 12    /**< the result overflows a double */
} ktc_status;

/** One-line English description of a status code; never NULL. */
const char *ktc_strerror(int status);

/** Short identifier of a status code ("KTC_EEPS"); never NULL. */
const char *ktc_status_name(int status);

#ifdef __cplusplus
}
#endif
#endif /* KTC_STATUS_H */
