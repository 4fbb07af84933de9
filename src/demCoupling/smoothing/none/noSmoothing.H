/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::smoothingModels::noSmoothing

Description
    No smoothing: the raw void fraction is used.

        smoothing
        {
            model   none;
        }

SourceFiles
    noSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_smoothingModels_noSmoothing_H
#define lsfb_smoothingModels_noSmoothing_H

#include "smoothingModel.H"

namespace Foam
{
namespace lsfb
{
namespace smoothingModels
{

class noSmoothing
:
    public smoothingModel
{
public:

    //- Runtime type information
    TypeName("none");

    explicit noSmoothing(const dictionary& dict);

    virtual ~noSmoothing() = default;

    virtual void smooth(volScalarField& eps) const;

    virtual void smooth(volVectorField&) const
    {}

    virtual bool active() const
    {
        return false;
    }

    virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace smoothingModels
} // End namespace lsfb
} // End namespace Foam

#endif
