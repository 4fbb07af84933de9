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

    phi = 1 - eps, C_D Schiller-Naumann (eq. 22).  Two forms, selected by
    the required entry 'form':

      textbook  beta = B V_p/phi, Gidaspow's published form: a packed bed
                under VANS model A gives Ergun's pressure drop exactly.
      paper     beta = B V_p/(phi eps): the form behind the paper's Gidaspow
                results.  Its Ergun branch is eq. 21 as printed (divided by
                eps); its Wen-Yu branch carries eps^-3.65 (eq. 21 prints
                that branch without eps^-1.65, which would make the law
                jump by eps^2.65 = 0.55 at eps = 0.8 and fit none of the
                paper's numbers).  Evidence: the paper's section 5.4 reports
                mean C_D^Gidaspow/C_D^Rong of 1.9 (alumina) and 1.7
                (alginate) over its (Re_p/eps, eps) maps; over eps 0.4-1 at
                the beds' Re_p this form gives 1.95 and 1.74, the textbook
                form 1.25 and 1.11.  The 1/eps also is how the paper's code
                (Lethe's VANS Gidaspow assembler, 2022-23) evaluates it.

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   Gidaspow;
            form    textbook;       // textbook | paper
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

    //- The two normalisations (see above)
    enum class form { textbook, paper };

private:

    //- Selected form
    form form_;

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
        //- Entries of forces/drag
        virtual wordList keywords() const
        {
            return wordList({"model", "form"});
        }

        virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace dragModels
} // End namespace lsfb
} // End namespace Foam

#endif
