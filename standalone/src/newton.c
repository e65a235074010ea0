/* Newton's method: step bounds, Armijo backtracking, chord steps with a
 * contraction monitor (solver.jacobianReuse) and the pseudo-transient phase. */
#include "riser_internal.h"

static double merit(const riser_solver *s, const double *F, const double *w)
{
    double m = 0;
    for (int k = 0; k < s->nt; ++k) {
        double v = F[k] / w[k];
        m += v * v;
    }
    return m;
}

static double max_scaled(const riser_solver *s, const double *F, const double *absF)
{
    double m = 0;
    for (int k = 0; k < s->nt; ++k) {
        double v = fabs(F[k]) / (absF[k] + 1e-300);
        if (v > m)
            m = v;
    }
    return m;
}

/* Mass matrix of the pseudo-time derivative at the state of the last evaluation:
 * U rows eps rho_s vol, V rows eps_g rho_g vol, energy rows (3/2) eps rho_s vol dT/dq. */
static void mass_matrix(const riser_solver *s, double *M)
{
    for (int i = 0; i < s->N; ++i) {
        M[NV * i] = s->eps[i] * s->c.rho_s * s->vol[i];
        M[NV * i + 1] = (1.0 - s->eps[i]) * s->c.rho_g * s->vol[i];
        /* T = P0/coeff(eps(q)): dT/dq = -T coeff'(eps)/coeff(eps) deps/dq */
        ktc_radial_params rp;
        rs_radial_params(&s->c, &rp);
        double g0, g0p, co, dco;
        const double e = s->eps[i];
        ktc_radial_g0(&rp, e, &g0, &g0p);
        ktc_pressure_coeff(KTC_PRESSURE_LUN, e, g0, g0p, s->c.rho_s, s->c.e, &co, &dco);
        const double deps_dq = e * (1.0 - e / s->c.eps_max);
        /* with a uniform solids fraction the unknown is ln T: dT/d ln T = T */
        M[NV * i + 2] = 1.5 * e * s->c.rho_s * s->vol[i] *
                        (s->c.radial_momentum ? -s->T[i] * dco / co * deps_dq : s->T[i]);
        if (NV > 3) /* k = exp(z): dk/dz = k */
            M[NV * i + 3] = (1.0 - e) * s->c.rho_g * s->vol[i] * s->kk[i];
        if (NV > 4) /* epsilon = exp(z_e), its equation divided by nothing: d epsilon / d z_e = epsilon */
            M[NV * i + 4] = (1.0 - e) * s->c.rho_g * s->vol[i] * s->ee[i];
    }
}

/* Newton's method from s->x at the current case parameters: full steps within
 * bounds, Armijo backtracking on the scaled residual, and a pseudo-transient
 * phase (implicit Euler in pseudo-time with the physical mass matrix, step
 * grown by switched evolution relaxation) when backtracking fails. */
int rs_newton(riser_solver *s, riser_result *res, double t_end, int *used_damping, int *used_ptc,
           double dt_start)
{
    const riser_case *c = &s->c;
    s->fresh = 0; /* x is about to move */
    int st = rs_evaluate(s, s->x, s->F, s->absF, s->contrib);
    if (st) {
        snprintf(s->fail, sizeof s->fail, "closure error at the initial state: %s", ktc_strerror(st));
        return st;
    }
    memcpy(s->eps_guess, s->eps, (size_t)s->N * sizeof(double));
    const double dt0 = 1e-4, dt_newton = 1e3;
    /* Newton again once a pseudo-time step of at least NEWTON_DT leaves a scaled residual
     * below NEWTON_R (the pseudo-time steps converge linearly there); if its
     * step is refused, pseudo-time resumes at the step it left (dt_back) */
    const double NEWTON_R = 1e-4, NEWTON_DT = 0.1;
    double dt = dt_start; /* 0: Newton; > 0: pseudo-time step, s */
    double dt_back = 0.0;
    if (dt > 0)
        *used_ptc = 1;
    double *w = s->newton_w, *M = s->newton_m; /* no allocation in a solve */
    /* the factorisation of the previous Newton solve, if it converged, is the
     * first chord step's (continuation and sweep steps start next to it) */
    int nfail = 0, rc = KTC_ENOCONV, reuse_ok = c->jac_reuse && s->factor_ok;
    for (int it = 0; it < c->max_iter; ++it) {
        double r = max_scaled(s, s->F, s->absF);
        res->max_scaled_residual = r;
        if (c->verbose) {
            int kw = 0;
            for (int k = 0; k < s->nt; ++k)
                if (fabs(s->F[k]) / s->absF[k] > fabs(s->F[kw]) / s->absF[kw])
                    kw = k;
            fprintf(stderr, "  iter %3d  scaled residual %.3e (row %d: %s %d)  dpdz %.6g  T_axis %.3g  T_wall %.3g  dt %.3g\n",
                    it, r, kw, kw >= s->n ? "global" : (kw % NV == 0 ? "U" : kw % NV == 1 ? "V" : kw % NV == 2 ? "T" : "k"),
                    kw >= s->n ? kw - s->n : kw / NV, -s->x[s->n], s->T[0], s->T[s->N - 1], dt);
            if (kw < s->n) {
                rs_evaluate(s, s->x, s->Ft, s->w, s->contribt);
                int i = kw / NV;
                fprintf(stderr, "        cell %d r/R %.4f eps %.4g T %.4g U %.4g V %.4g | vol*: prod %.3g src %.3g dcoll %.3g ddrag %.3g | K %.3g mus %.3g | F %.3g abs %.3g\n",
                        i, s->rc[i] / c->R, s->eps[i], s->T[i], s->x[NV * i], s->x[NV * i + 1], s->vol[i] * s->prod[i],
                        s->vol[i] * s->S[i], s->vol[i] * s->gam[i] * s->T[i], s->vol[i] * 3 * s->beta[i] * s->T[i],
                        s->Kt[i], s->mus[i], s->F[kw], s->absF[kw]);
                if (i > 0 && i < s->N - 1)
                    fprintf(stderr, "        neighbours: T %.4g | %.4g | %.4g ; eps %.4g | %.4g | %.4g\n", s->T[i - 1], s->T[i], s->T[i + 1],
                            s->eps[i - 1], s->eps[i], s->eps[i + 1]);
            }
        }
        if (r < c->tol) {
            rc = KTC_OK;
            break;
        }
        if (s->ptc_dt_floor > 0.0 && dt > 0.0 && dt < s->ptc_dt_floor) {
            snprintf(s->fail, sizeof s->fail, "pseudo-time step %.3g s below the floor %.3g s after %d iterations",
                     dt, s->ptc_dt_floor, it);
            break;
        }
        if (rs_now_s() > t_end) {
            snprintf(s->fail, sizeof s->fail,
                     "time limit %.3g s reached after %d Newton iterations (scaled residual %.2e)",
                     c->time_limit, res->newton_iterations, r);
            break;
        }
        memcpy(w, s->absF, (size_t)s->nt * sizeof(double));
        /* Jacobian reuse (solver.jacobianReuse): in Newton mode, after a full
         * step that cut the residual tenfold, the next step uses
         * the same factorisation (a chord step) while each step cuts the
         * residual tenfold; a chord step that does not at least halve it is
         * refused and the Jacobian rebuilt */
        const int chord = dt == 0.0 && reuse_ok;
        if (!chord) {
            mass_matrix(s, M);
            st = rs_jacobian(s, s->x, s->F, s->contrib, dt > 0 ? 1.0 / dt : 0.0, M);
            res->jacobians++;
        }
        if (!st)
            st = rs_bordered_solve(s, s->F, s->dx);
        if (st && chord) {
            reuse_ok = 0;
            continue;
        }
        if (st) {
            if (dt == 0.0 && !c->newton_only) {
                dt = dt_back > 0.0 ? dt_back : dt0;
                dt_back = 0.0;
                *used_ptc = 1;
                continue;
            }
            snprintf(s->fail, sizeof s->fail, "singular Jacobian at iteration %d", it);
            rc = st;
            break;
        }
        /* bounds: q and ln P0 change by at most 2 per step, velocities by 0.5 Vs */
        double lam = 1.0;
        for (int k = 0; k < s->n; ++k) {
            if (k % NV >= 2) {
                /* logit of eps/eps_max and ln k: at most 2 per step */
                if (fabs(s->dx[k]) * lam > 2.0)
                    lam = 2.0 / fabs(s->dx[k]);
                continue;
            }
            double lim = 0.5 * c->Vs + 0.5 * fabs(s->x[k]);
            if (fabs(s->dx[k]) * lam > lim)
                lam = lim / fabs(s->dx[k]);
        }
        if (fabs(s->dx[s->n + 1]) * lam > 2.0)
            lam = 2.0 / fabs(s->dx[s->n + 1]);
        if (lam < 1.0)
            *used_damping = 1;
        if (c->verbose) {
            int km = 0;
            for (int k = 0; k < s->nt; ++k)
                if (fabs(s->dx[k]) > fabs(s->dx[km]))
                    km = k;
            fprintf(stderr, "        step bound %.3g; largest |dx| %.3g at %d; d(dpdz) %.3g d(lnP0) %.3g d(utau) %.3g\n", lam,
                    s->dx[km], km, -s->dx[s->n], s->dx[s->n + 1], s->dx[s->n + 2]);
        }
        const double m0 = merit(s, s->F, w);
        int accepted = 0;
        double m1 = m0;
        const double lam0 = lam;
        for (int ls = 0; ls < (dt > 0 ? 4 : chord ? 1 : 12); ++ls) {
            for (int k = 0; k < s->nt; ++k)
                s->xt[k] = s->x[k] + lam * s->dx[k];
            st = rs_evaluate(s, s->xt, s->Ft, s->absF, s->contribt);
            if (!st) {
                m1 = merit(s, s->Ft, w);
                if (dt > 0 || (chord ? m1 <= 0.25 * m0 : m1 <= (1.0 - 1e-4 * lam) * m0)) {
                    accepted = 1;
                    if (dt > 0) {
                        /* pseudo-time step control by the size of the change:
                         * aim at |dq| = 0.2 and relative velocity change 5% per step */
                        double chg = 0.0;
                        for (int k = 0; k < s->n; ++k) {
                            double rel = k % NV >= 2 ? fabs(lam * s->dx[k]) / 0.2
                                                     : fabs(lam * s->dx[k]) / (0.05 * (fabs(s->x[k]) + 0.1 * c->Vs));
                            if (rel > chg)
                                chg = rel;
                        }
                        double f = chg > 0 ? 1.0 / chg : 2.0;
                        dt *= f > 2.0 ? 2.0 : f < 0.5 ? 0.5 : f;
                        if (dt > dt_newton) {
                            dt = 0.0; /* back to Newton */
                        } else if (dt >= NEWTON_DT && max_scaled(s, s->Ft, s->absF) < NEWTON_R) {
                            dt_back = dt;
                            dt = 0.0;
                        }
                    }
                    break;
                }
            }
            lam *= 0.5;
            if (dt == 0)
                *used_damping = 1;
        }
        res->newton_iterations++;
        if (c->verbose)
            fprintf(stderr, "        %s, step %.3g of the bounded step%s; merit ratio %.3g\n",
                    accepted ? "accepted" : "refused", accepted ? lam / lam0 : 0.0, chord ? " (chord)" : "",
                    m0 > 0 ? m1 / m0 : 0.0);
        if (chord && !accepted) {
            /* the old factorisation no longer contracts: rebuild it at x */
            reuse_ok = 0;
            if ((st = rs_evaluate(s, s->x, s->F, s->absF, s->contrib))) {
                rc = st;
                break;
            }
            continue;
        }
        /* a full step that reduced the residual tenfold keeps its Jacobian */
        reuse_ok = c->jac_reuse && accepted && dt == 0.0 && lam == lam0 && lam0 == 1.0 && m1 <= 0.01 * m0;
        if (!accepted) {
            if (c->newton_only) {
                snprintf(s->fail, sizeof s->fail, "damped Newton found no descent step at iteration %d", it);
                break;
            }
            if (dt == 0.0) {
                dt = dt_back > 0.0 ? dt_back : dt0;
                dt_back = 0.0;
                *used_ptc = 1;
            } else {
                dt *= 0.25;
            }
            if (++nfail > 40 || (dt > 0 && dt < 1e-12)) {
                snprintf(s->fail, sizeof s->fail,
                         "no acceptable step after backtracking and pseudo-transient continuation (%d failures)", nfail);
                break;
            }
            st = rs_evaluate(s, s->x, s->F, s->absF, s->contrib);
            if (st) {
                rc = st;
                break;
            }
            continue;
        }
        memcpy(s->x, s->xt, (size_t)s->nt * sizeof(double));
        memcpy(s->F, s->Ft, (size_t)s->nt * sizeof(double));
        memcpy(s->contrib, s->contribt, (size_t)s->N * RISER_NG * sizeof(double));
        memcpy(s->eps_guess, s->eps, (size_t)s->N * sizeof(double));
        if (it == c->max_iter - 1)
            snprintf(s->fail, sizeof s->fail, "no convergence in %d iterations (scaled residual %.2e)",
                     c->max_iter, res->max_scaled_residual);
    }
    if (rc && c->verbose) {
        rs_evaluate(s, s->x, s->Ft, s->w, s->contribt);
        fprintf(stderr, "  state at failure: i r/R eps T U V mu_t S prod\n");
        for (int i = 0; i < s->N; i += (s->N > 60 ? s->N / 30 : 1))
            fprintf(stderr, "  %4d %.4f %.4g %.4g %.4g %.4g %.3g %.3g %.3g\n", i, s->rc[i] / c->R, s->eps[i], s->T[i],
                    s->x[NV * i], s->x[NV * i + 1], s->mutc[i], s->S[i], s->prod[i]);
    }
    if (rc)
        s->factor_ok = 0;
    return rc;
}
