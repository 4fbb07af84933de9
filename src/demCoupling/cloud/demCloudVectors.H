/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Description
    Conversions between OpenFOAM's and libdem's vectors, for the demCloud
    sources (cloud/demCloud*.C)
\*---------------------------------------------------------------------------*/

#ifndef lsfb_demCloudVectors_H
#define lsfb_demCloudVectors_H

#include "vector.H"
#include "dem/System.hpp"

namespace
{

inline Foam::vector toFoam(const dem::Vec3& v)
{
    return Foam::vector(v.x(), v.y(), v.z());
}

inline dem::Vec3 toDem(const Foam::vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

} // End anonymous namespace

#endif
