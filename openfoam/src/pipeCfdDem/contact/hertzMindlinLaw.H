/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::pipeCfdDem::hertzMindlinLaw

Description
    The Hertz-Mindlin (no slip) contact law as in EDEM (docs/models.md, Contacts), the one
    place its formulas live; the particle-particle and particle-wall models
    (hertzMindlinPair, hertzMindlinWall) only supply the geometry.

        1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
        1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j
        beta = ln e / sqrt(ln^2 e + pi^2)                      (<= 0)
        S_n = 2 E* sqrt(R* delta),   S_t = 8 G* sqrt(R* delta)
        c_n = 2 sqrt(5/6) |beta| sqrt(S_n m*),  c_t likewise with S_t
        F_n = (4/3) E* sqrt(R*) delta^(3/2) - c_n v_n,  clipped at 0
        F_t = -S_t xi_t - c_t v_t,  |F_t| <= mu_s F_n
        rolling friction (optional): T_r = -mu_r F_n R_i omega_rel/|omega_rel|

    v_n is the normal relative velocity (positive when the bodies separate),
    v_t the tangential velocity of the contact point relative to the other
    body and xi_t the tangential displacement accumulated since the contact
    began (kept in the tangent plane as the contact rotates).  When the
    contact slides, xi_t is scaled back so that F_t = -S_t xi_t - c_t v_t
    stays on the Coulomb limit.

    With this damping the rebound of a head-on impact is e_eff = 1.0054 e
    at e = 0.85 (0.8546; the force is clipped at 0 before the bodies part),
    independent of the impact speed; the contact time is 1.7 % longer than
    Hertz's elastic T_h = 2.87 (m*^2/(R* E*^2 v))^(1/5) (ODE integration of
    the normal law, see tests/models/test_contacts.py).
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_hertzMindlinLaw_H
#define pipeCfdDem_hertzMindlinLaw_H

#include "vector.H"
#include "mathematicalConstants.H"
#include "dictionary.H"

namespace Foam
{
namespace pipeCfdDem
{

//- The force and torque of one contact on body i
struct contactForce
{
    scalar normal = 0;      //!< |F_n| >= 0
    vector tangential = Zero;
    vector rollingTorque = Zero;
};


class hertzMindlinLaw
{
    scalar Estar_;
    scalar Gstar_;
    //- 2 sqrt(5/6) |beta|: the damping factor of c_n and c_t
    scalar dampingFactor_;
    scalar mu_;
    scalar muRolling_;

public:

    static scalar effectiveYoungsModulus
    (
        const scalar Ei, const scalar nui, const scalar Ej, const scalar nuj
    )
    {
        return 1/((1 - sqr(nui))/Ei + (1 - sqr(nuj))/Ej);
    }

    static scalar effectiveShearModulus
    (
        const scalar Ei, const scalar nui, const scalar Ej, const scalar nuj
    )
    {
        return 1/(2*(2 - nui)*(1 + nui)/Ei + 2*(2 - nuj)*(1 + nuj)/Ej);
    }

    //- beta(e) = ln e / sqrt(ln^2 e + pi^2); 0 for e = 1 (no damping)
    static scalar beta(const scalar e)
    {
        if (e >= 1)
        {
            return 0;
        }
        const scalar lne = Foam::log(e);
        return lne/Foam::sqrt(sqr(lne) + sqr(constant::mathematical::pi));
    }

    //- From the two bodies' elastic constants and the contact's restitution,
    //  sliding and rolling friction coefficients
    hertzMindlinLaw
    (
        const scalar Ei, const scalar nui,
        const scalar Ej, const scalar nuj,
        const scalar e, const scalar mu, const scalar muRolling
    )
    :
        Estar_(effectiveYoungsModulus(Ei, nui, Ej, nuj)),
        Gstar_(effectiveShearModulus(Ei, nui, Ej, nuj)),
        dampingFactor_(2*Foam::sqrt(5.0/6.0)*mag(beta(e))),
        mu_(mu),
        muRolling_(muRolling)
    {}

    //- As above, with e, mu and rollingFriction (default 0) read from a
    //  contact model's coefficients (hertzMindlinPairCoeffs,
    //  hertzMindlinWallCoeffs)
    hertzMindlinLaw
    (
        const dictionary& coeffs,
        const scalar Ei, const scalar nui,
        const scalar Ej, const scalar nuj
    )
    :
        hertzMindlinLaw
        (
            Ei, nui, Ej, nuj,
            coeffs.getScalar("e"),
            coeffs.getScalar("mu"),
            coeffs.getOrDefault<scalar>("rollingFriction", 0)
        )
    {}

    scalar Estar() const { return Estar_; }
    scalar Gstar() const { return Gstar_; }

    //- The contact on body i: overlap delta > 0, unit normal n pointing from
    //  the other body to i, relative velocity vRel of i's contact point,
    //  relative spin omegaRel = omega_i - omega_j, effective radius and
    //  mass, body i's radius, the step dt; xi is the contact's tangential
    //  displacement, updated here.
    contactForce evaluate
    (
        const scalar delta,
        const vector& n,
        const vector& vRel,
        const vector& omegaRel,
        const scalar Rstar,
        const scalar mstar,
        const scalar Ri,
        const scalar dt,
        vector& xi
    ) const
    {
        contactForce c;

        const scalar vn = vRel & n;
        const vector vt = vRel - vn*n;
        const scalar sqrtRdelta = Foam::sqrt(Rstar*delta);
        const scalar Sn = 2*Estar_*sqrtRdelta;
        const scalar St = 8*Gstar_*sqrtRdelta;
        const scalar cn = dampingFactor_*Foam::sqrt(Sn*mstar);
        const scalar ct = dampingFactor_*Foam::sqrt(St*mstar);

        // Normal: (4/3) E* sqrt(R*) delta^(3/2) = (2/3) S_n delta
        c.normal = max((2.0/3.0)*Sn*delta - cn*vn, 0.0);

        // Tangential displacement: rotate into the current tangent plane
        // (keeping its length), then add this step's slip
        const scalar xiMag0 = mag(xi);
        xi -= (xi & n)*n;
        const scalar xiMag1 = mag(xi);
        if (xiMag1 > VSMALL)
        {
            xi *= xiMag0/xiMag1;
        }
        xi += vt*dt;

        vector Ft = -St*xi - ct*vt;
        const scalar FtMag = mag(Ft);
        const scalar FtMax = mu_*c.normal;
        if (FtMag > FtMax)
        {
            // Sliding: F_t on the Coulomb limit, xi consistent with it
            Ft *= FtMax/FtMag;
            xi = (St > VSMALL) ? vector(-(Ft + ct*vt)/St) : vector(Zero);
        }
        c.tangential = Ft;

        if (muRolling_ > 0)
        {
            const scalar omegaMag = mag(omegaRel);
            if (omegaMag > VSMALL)
            {
                c.rollingTorque = -muRolling_*c.normal*Ri*omegaRel/omegaMag;
            }
        }

        return c;
    }
};


//- What one contact does to the two bodies: the force on A (B takes -force)
//  and the torques on A and B
struct contactResult
{
    vector force;
    vector torqueA;
    vector torqueB;
};


//- A particle-particle contact of A and B: overlap delta > 0, unit normal n
//  from B to A, their velocities, spins, radii and masses; xiAB is A's
//  tangential displacement (B's is -xiAB)
inline contactResult pairContact
(
    const hertzMindlinLaw& law,
    const scalar delta,
    const vector& n,
    const vector& UA, const vector& UB,
    const vector& omegaA, const vector& omegaB,
    const scalar RA, const scalar RB,
    const scalar mA, const scalar mB,
    const scalar dt,
    vector& xiAB
)
{
    const vector vRel(UA - UB - ((RA*omegaA + RB*omegaB) ^ n));
    const scalar Rstar = RA*RB/(RA + RB);
    const scalar mstar = mA*mB/(mA + mB);

    const contactForce c = law.evaluate
    (
        delta, n, vRel, omegaA - omegaB, Rstar, mstar, RA, dt, xiAB
    );

    return contactResult
    {
        c.normal*n + c.tangential,
        ((-RA*n) ^ c.tangential) + c.rollingTorque,
        ((-RB*n) ^ c.tangential) - c.rollingTorque*(RB/RA)
    };
}


//- A particle-wall contact: overlap delta > 0, unit normal n from the
//  wall's contact site to the centre, the particle's velocity, spin, radius
//  and mass, the wall's velocity; xi is the contact's tangential
//  displacement
inline contactResult wallContact
(
    const hertzMindlinLaw& law,
    const scalar delta,
    const vector& n,
    const vector& U,
    const vector& omega,
    const scalar R,
    const scalar m,
    const vector& Uwall,
    const scalar dt,
    vector& xi
)
{
    const vector vRel(U - Uwall - ((R*omega) ^ n));
    const contactForce c = law.evaluate(delta, n, vRel, omega, R, m, R, dt, xi);
    return contactResult
    {
        c.normal*n + c.tangential,
        ((-R*n) ^ c.tangential) + c.rollingTorque,
        Zero
    };
}


//- The DEM sub-steps in a CFD step deltaT for a DEM step demDeltaT: the
//  CFD step must be a whole multiple of it (a shorter CFD step is one
//  sub-step)
inline label demSubSteps(const scalar deltaT, const scalar demDeltaT)
{
    const scalar ratio = deltaT/demDeltaT;
    if (ratio <= 1)
    {
        return 1;
    }
    const label n = label(std::floor(ratio + 0.5));
    if (mag(ratio - n) > 1e-6*ratio)
    {
        FatalErrorInFunction
            << "The CFD step " << deltaT << " s is not a whole multiple of the"
            << " DEM step demTimeStep " << demDeltaT << " s" << nl
            << "    Allowed: deltaT = k demTimeStep, k integer"
            << exit(FatalError);
    }
    return n;
}

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
