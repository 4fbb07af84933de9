/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModels::Gidaspow

Description
    Gidaspow (1994) drag: Ergun (1952) below eps = 0.8, Wen and Yu (1966)
    above (paper eqs. 21-23), per unit volume of suspension

        eps <  0.8: B = 150 phi^2 mu/(eps d^2) + 1.75 phi rho |u - v|/d
        eps >= 0.8: B = 3/4 C_D eps phi rho |u - v| eps^-2.65/d

    phi = 1 - eps, C_D Schiller-Naumann (eq. 22), and per particle
    beta = B V_p/phi.  This is Gidaspow's published form; it makes a packed
    bed under VANS model A reproduce Ergun's pressure drop exactly.  The
    paper's eq. 21 prints the Ergun branch divided by eps and the Wen-Yu
    branch without eps^-1.65, i.e. in another normalisation.

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   Gidaspow;
        }

SourceFiles
    Gidaspow.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModels_Gidaspow_H
#define lsfb_dragModels_Gidaspow_H

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{

class Gidaspow
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("Gidaspow");


    // Constructors

        //- Construct from forces/drag
        explicit Gidaspow(const dictionary& dict);


    //- Destructor
    virtual ~Gidaspow() = default;


    // Member Functions

        //- Per-particle coefficient beta [kg/s]
        virtual scalar beta
        (
            const scalar eps,
            const scalar Re,
            const scalar d,
            const scalar magUr,
            const scalar rho,
            const scalar mu
        ) const;

        //- The formula, for the start-up log
        virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace dragModels
} // End namespace lsfb
} // End namespace Foam

#endif
