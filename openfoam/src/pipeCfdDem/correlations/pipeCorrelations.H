/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Namespace
    Foam::pipeCfdDem::correlations

Description
    The project's coefficient correlations, each once, as pure functions of
    dimensionless numbers (no mesh, no cloud), so that they can be tested
    alone (openfoam/tests/correlationsEval, tests/models/test_correlations.py) and
    called by the force, torque, turbulence and contact classes.

    Each function's comment gives its equation and source (with the
    paper's typos corrected); the paper is Zhang, Zhou, Zhao, Shi,
    Trans. CSAM 53(12) 2022.

    Every function is safe at its limits (Re -> 0, zero vorticity, zero
    spin): it returns the finite limit, never NaN.
\*---------------------------------------------------------------------------*/

#ifndef pipeCorrelations_H
#define pipeCorrelations_H

#include "scalar.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace pipeCfdDem
{
namespace correlations
{

//- Below this a Reynolds number (or rate) counts as zero
constexpr scalar tiny = 1e-12;


// * * * * * * * * * * * *  Di Felice (1994) drag  * * * * * * * * * * * * //

//- C_d0 = (0.63 + 4.8/sqrt(Re))^2, Re = eps d |u_r|/nu (docs/models.md, Particle motion)
inline scalar diFeliceCd0(const scalar Re)
{
    const scalar r = Foam::max(Re, tiny);
    return Foam::sqr(0.63 + 4.8/Foam::sqrt(r));
}

//- C_d0 Re = (0.63 sqrt(Re) + 4.8)^2: finite as Re -> 0 (Stokes-like 23.04)
inline scalar diFeliceCd0Re(const scalar Re)
{
    return Foam::sqr(0.63*Foam::sqrt(Foam::max(Re, 0.0)) + 4.8);
}

//- chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2); tends to 3.7 as Re -> 0
inline scalar diFeliceChi(const scalar Re)
{
    if (Re < tiny)
    {
        return 3.7;
    }
    return 3.7 - 0.65*Foam::exp(-0.5*Foam::sqr(1.5 - Foam::log10(Re)));
}


// * * * * * * * * * *  Loth lift (Loth 2008; Loth & Dorgan 2009)  * * * * * //

//- Shear-lift coefficient C_L,omega(Re_p, omega*), omega* = |omega_f| d/|u_r|.
//  Re_p <= 50: J*(eps_s) (12.92/pi) eps_s with eps_s = sqrt(omega*/Re_p);
//  Re_p > 50: -(omega*)^(1/3) [0.0525 + 0.0575 tanh(5 log10(Re_p/120))].
inline scalar lothShearLift(const scalar Rep, const scalar omegaStar)
{
    if (omegaStar < tiny)
    {
        return 0;
    }
    if (Rep <= 50)
    {
        // eps_s -> infinity as Re_p -> 0: J* -> 0.3*2*(5/3) = 1 (Saffman)
        const scalar epsS = Foam::sqrt(omegaStar/Foam::max(Rep, tiny));
        const scalar Jstar =
            0.3
           *(1 + Foam::tanh(2.5*(Foam::log10(epsS) + 0.191)))
           *(2.0/3.0 + Foam::tanh(6*(epsS - 0.32)));
        return Jstar*(12.92/constant::mathematical::pi)*epsS;
    }
    return
       -Foam::cbrt(omegaStar)
       *(0.0525 + 0.0575*Foam::tanh(5*Foam::log10(Rep/120)));
}

//- Spin-lift coefficient C_L,Omega(Re_p, Omega*), Omega* = |Omega_p| d/|u_r|:
//  Omega* (1 - {0.675 + 0.15 (1 + tanh[0.28 (Omega* - 2)])} tanh(0.18 sqrt Re_p))
inline scalar lothSpinLift(const scalar Rep, const scalar spinStar)
{
    const scalar Re = Foam::max(Rep, 0.0);
    return
        spinStar
       *(
            1
          - (0.675 + 0.15*(1 + Foam::tanh(0.28*(spinStar - 2))))
           *Foam::tanh(0.18*Foam::sqrt(Re))
        );
}


// * * * * * * * * * *  Saffman-Mei lift (paper Eqs. 13-15)  * * * * * * * * //

//- C_ls(Re_p, beta), beta = d |omega_f|/(2 |u_r|).  Re_p <= 40:
//  (1 - 0.3314 beta^0.5) exp(-Re_p/10) + 0.3314 beta^0.5 (the paper prints
//  exp(+Re_p/10): a typo); Re_p > 40: 0.0524 (beta Re_p)^0.5.  C_ls -> 1
//  (Saffman) as Re_p -> 0.
inline scalar saffmanMeiCls(const scalar Rep, const scalar beta)
{
    const scalar sb = Foam::sqrt(Foam::max(beta, 0.0));
    if (Rep <= 40)
    {
        return (1 - 0.3314*sb)*Foam::exp(-Foam::max(Rep, 0.0)/10) + 0.3314*sb;
    }
    return 0.0524*Foam::sqrt(beta*Rep);
}

//- The Saffman-Mei force as a lift coefficient of (pi/8) rho d^2 |u_r|^2, for
//  comparison with Loth's: 1.615 d^2 sqrt(rho mu |omega|) |u_r| C_ls divided by
//  (pi/8) rho d^2 |u_r|^2 is (12.92/pi) eps_s C_ls, eps_s = sqrt(2 beta/Re_p).
inline scalar saffmanMeiLiftCoefficient(const scalar Rep, const scalar beta)
{
    const scalar epsS = Foam::sqrt(2*Foam::max(beta, 0.0)/Foam::max(Rep, tiny));
    return (12.92/constant::mathematical::pi)*epsS*saffmanMeiCls(Rep, beta);
}


// * * * * *  Magnus lift (Oesterle & Bui Dinh 1998; paper Eqs. 16-19)  * * * //

//- C_lm(Re_p, Re_r) = 0.45 + (Re_r/Re_p - 0.45) exp(-0.05684 Re_r^0.4 Re_p^0.3),
//  Re_r = |Omega_rel| d^2/nu (the paper prints d for d^2: a typo)
inline scalar magnusClm(const scalar Rep, const scalar Rer)
{
    const scalar Re = Foam::max(Rep, tiny);
    const scalar Rr = Foam::max(Rer, 0.0);
    return
        0.45
      + (Rr/Re - 0.45)
       *Foam::exp(-0.05684*Foam::pow(Rr, 0.4)*Foam::pow(Re, 0.3));
}

//- (Re_p/Re_r) C_lm, the factor of (pi/8) rho d^3 (Omega_rel x u_r); tends to
//  1 (Rubinow-Keller) as Re_p -> 0.  Its product with |Omega_rel| vanishes as
//  Re_r -> 0 (as Re_r^0.4), so the force is returned as zero there.
inline scalar magnusFactor(const scalar Rep, const scalar Rer)
{
    if (Rer < tiny)
    {
        return 0;
    }
    return Foam::max(Rep, tiny)/Rer*magnusClm(Rep, Rer);
}


// * * * * * * *  Rotational drag (Dennis, Singh & Ingham 1980)  * * * * * * //

//- C_R(Re_r): 64 pi/Re_r for Re_r <= 32, 12.9/sqrt(Re_r) + 128.4/Re_r above
inline scalar dennisCR(const scalar Rer)
{
    const scalar Rr = Foam::max(Rer, tiny);
    if (Rr <= 32)
    {
        return 64*constant::mathematical::pi/Rr;
    }
    return 12.9/Foam::sqrt(Rr) + 128.4/Rr;
}

//- C_R Re_r: finite as Re_r -> 0 (64 pi, the Stokes torque pi mu d^3 Omega)
inline scalar dennisCRRe(const scalar Rer)
{
    const scalar Rr = Foam::max(Rer, 0.0);
    if (Rr <= 32)
    {
        return 64*constant::mathematical::pi;
    }
    return 12.9*Foam::sqrt(Rr) + 128.4;
}


// * * * * * * * *  Crowe turbulence modulation (paper Eqs. 5-9)  * * * * * * //

//- Drag correction f_p = 1 + 0.15 Re_p^0.687
inline scalar croweFp(const scalar Rep)
{
    return 1 + 0.15*Foam::pow(Foam::max(Rep, 0.0), 0.687);
}

//- C'_eps3 = C'_eps2 C_eps_p Re_p^1.416 with C'_eps2 = 1.92, C_eps_p = 0.085
inline scalar croweCeps3(const scalar Rep)
{
    return 1.92*0.085*Foam::pow(Foam::max(Rep, 0.0), 1.416);
}


} // End namespace correlations
} // End namespace pipeCfdDem
} // End namespace Foam

#endif
