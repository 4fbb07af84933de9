/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::demWall

Description
    The walls of demProperties as a run-time selectable family (entry 'type'
    of each sub-dictionary of walls): plane, cylinder, box, stl (demWalls.C).
    Each type reads and checks its own entries when it is constructed (before
    any particle is inserted), names them for the keyword check, and adds
    itself to the DEM system.  A new wall type is a class derived from this
    one, registered with addToRunTimeSelectionTable; nothing else changes.

\*---------------------------------------------------------------------------*/

#ifndef lsfb_demWall_H
#define lsfb_demWall_H

#include "dictionary.H"
#include "boundBox.H"
#include "fileName.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "dem/System.hpp"

namespace Foam
{
namespace lsfb
{

class demWall
{
protected:

    //- The wall's name (its keyword in walls)
    const word name_;

public:

    //- Runtime type information
    TypeName("demWall");

    declareRunTimeSelectionTable
    (
        autoPtr,
        demWall,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const boundBox& meshBounds,
            const fileName& casePath
        ),
        (name, dict, meshBounds, casePath)
    );


    // Constructors

        explicit demWall(const word& name);


    // Selectors

        //- The type named by dict's 'type' (dict: walls/<name>); unknown
        //  types and entries are a FatalIOError naming the valid ones
        static autoPtr<demWall> New
        (
            const word& name,
            const dictionary& dict,
            const boundBox& meshBounds,
            const fileName& casePath
        );


    //- Destructor
    virtual ~demWall() = default;


    // Member Functions

        //- The entries of this type besides 'type' and 'material'
        virtual wordList keywords() const = 0;

        //- Add the wall to the DEM system with the material index given
        virtual void add(dem::System& sys, const int material) const = 0;
};


} // End namespace lsfb
} // End namespace Foam

#endif

// ************************************************************************* //
