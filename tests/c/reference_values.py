#!/usr/bin/env python3
"""Independent high-precision reference values for the closures-c tests.

Each formula is written here from the seed paper's printed equations (or the
OpenFOAM v1912 model description), evaluated with mpmath at 40 digits, and
printed as C initialisers. The tests embed the printed numbers; rerun this
script to regenerate them (requires python3-mpmath).
"""
from mpmath import mp, mpf, sqrt, pi, log, cbrt
mp.dps = 40

def lun_savage(eps, em):
    return (1 - eps/em) ** (-mpf('2.5')*em)

def pl(eps, T, d, rho, e, em, inv_t12x=0, k12=0, t12t=0):
    chi = lun_savage(eps, em)
    A = mpf(2)/5*(1+e)*(3*e-1); B = mpf(1)/5*(1+e)*(3-e)
    C = mpf(3)/5*(1+e)**2*(2*e-1); D = (1+e)*(49-33*e)/100
    t2c = d/(24*eps*chi)*sqrt(pi/T)
    nut = (mpf(2)/3*t12t*inv_t12x*k12 + (1+eps*chi*A)*T)/(2*inv_t12x + B/t2c)
    nuc = mpf(4)/5*eps*chi*(1+e)*(nut + d*sqrt(T/pi))
    zeta = mpf(4)/3*d*eps**2*rho*chi*(1+e)*sqrt(T/pi)
    kt = (mpf(3)/5*t12t*inv_t12x*k12 + (1+eps*chi*C)*T)/(mpf(9)/5*inv_t12x + D/t2c)
    kc = eps*chi*(1+e)*(mpf(6)/5*kt + mpf(4)/3*d*sqrt(T/pi))
    return chi, nut, nuc, zeta, kt, kc, 1/t2c

def ps(eps, T, rho, e, em):
    chi = lun_savage(eps, em)
    return eps*rho*(1+2*eps*chi*(1+e))*T

def dissip(eps, T, rho, d, e, em):
    chi = lun_savage(eps, em)
    return 12*eps**2*(e**2-1)*chi*rho*T**mpf('1.5')/(d*sqrt(pi))

def source(eps, mu, mut, rho, d, slip, T):
    # eq (10) per particle times number density n = 6 eps/(pi d^3)
    m = rho*pi*d**3/6
    per_particle = d*(3*pi*(mu+mut)*d)**2*(slip**2 + 8*T/pi)/(2*m*sqrt(T))
    return 6*eps/(pi*d**3)*per_particle

def wenyu(eps, rhog, mu, d, ur):
    eg = 1-eps
    Re = eg*rhog*ur*d/mu
    Cd = 24/Re*(1+mpf('0.15')*Re**mpf('0.687')) if Re < 1000 else mpf('0.44')
    return mpf(3)/4*Cd*eps*eg*rhog*ur/d*eg**mpf('-2.65')

def p(name, v):
    print("    /* %s */ %s," % (name, mp.nstr(v, 20)))

d, rho, e, em = mpf('129e-6'), mpf(2540), mpf('0.98'), mpf('0.645')
print("/* Peirano-Leckner, no gas: eps, T = (0.05, 0.01), (0.3, 0.5); chi nu_t nu_c zeta kappa_t kappa_c inv_t2c */")
for eps, T in [(mpf('0.05'), mpf('0.01')), (mpf('0.3'), mpf('0.5'))]:
    for name, v in zip("chi nu_t nu_c zeta kappa_t kappa_c inv_t2c".split(), pl(eps, T, d, rho, e, em)):
        p(name, v)
print("/* Peirano-Leckner with gas: eps 0.02, T 0.1, 1/t12x 6.5, k12 0.3, t12t 0.01 */")
for name, v in zip("chi nu_t nu_c zeta kappa_t kappa_c inv_t2c".split(),
                   pl(mpf('0.02'), mpf('0.1'), d, rho, e, em, mpf('6.5'), mpf('0.3'), mpf('0.01'))):
    p(name, v)
print("/* P_s at (0.05, 0.01), (0.3, 0.5) */")
p("Ps1", ps(mpf('0.05'), mpf('0.01'), rho, e, em)); p("Ps2", ps(mpf('0.3'), mpf('0.5'), rho, e, em))
print("/* I (7) at (0.05, 0.01), (0.3, 0.5) */")
p("I1", dissip(mpf('0.05'), mpf('0.01'), rho, d, e, em)); p("I2", dissip(mpf('0.3'), mpf('0.5'), rho, d, e, em))
print("/* gas source: eps 0.01, mu 1.8e-5, mu_t 1e-3, slip 0.8, T 0.64 ; and mu_t 0, T 1.6e-3 */")
p("S1", source(mpf('0.01'), mpf('1.8e-5'), mpf('1e-3'), rho, d, mpf('0.8'), mpf('0.64')))
p("S2", source(mpf('0.01'), mpf('1.8e-5'), 0, rho, d, mpf('0.8'), mpf('1.6e-3')))
print("/* Wen-Yu: eps 0.01 ur 0.8; eps 0.3 ur 5; eps 0.001 ur 100 (Re>1000) */")
p("b1", wenyu(mpf('0.01'), mpf('1.2'), mpf('1.8e-5'), d, mpf('0.8')))
p("b2", wenyu(mpf('0.3'), mpf('1.2'), mpf('1.8e-5'), d, mpf('5')))
p("b3", wenyu(mpf('0.001'), mpf('1.2'), mpf('1.8e-5'), mpf('2e-3'), mpf('100')))
print("/* psi at 0.001, 0.1; Nikuradse l at y/R = 0.1, 1 for R = 0.027 */")
p("psi1", (1-cbrt(mpf('0.001')))**2); p("psi2", (1-cbrt(mpf('0.1')))**2)
R = mpf('0.027')
for yr in [mpf('0.1'), mpf(1)]:
    p("l", R*(mpf('0.14')-mpf('0.08')*(1-yr)**2-mpf('0.06')*(1-yr)**4))
print("/* JJ wall: eps 0.1, T 0.05, v 2: c_s, q_gen, q_diss */")
eps, T, v = mpf('0.1'), mpf('0.05'), mpf(2)
chi = lun_savage(eps, em)
cs = pi*sqrt(3)/(6*em)*mpf('0.3')*rho*eps*chi*sqrt(T)
p("cs", cs); p("qgen", cs*v*v); p("qdiss", pi*sqrt(3)/(4*em)*(1-mpf('0.81'))*rho*eps*chi*T**mpf('1.5'))
print("/* log law: V 10 m/s, y 1e-3 m, nu 1.5e-5: u_tau from V/ut = ln(y ut/nu)/0.41 + 5.2 */")
from mpmath import findroot
ut = findroot(lambda u: mpf(10)/u - (log(mpf('1e-3')*u/mpf('1.5e-5'))/mpf('0.41') + mpf('5.2')), mpf('0.5'))
p("utau", ut)
