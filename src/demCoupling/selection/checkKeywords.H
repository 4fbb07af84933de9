/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Description
    An unknown keyword is an error, not a silent default: checkKeywords
    stops with a FatalIOError naming the file, the dictionary, the unknown
    entry, the closest valid name and all valid names.  A misspelled
    optional entry (ddtVoidFracton for ddtVoidFraction) would otherwise be
    ignored and the default would change the physics without a word.

Usage
    checkKeywords(dict, {"model", "length", "barriers"});

\*---------------------------------------------------------------------------*/

#ifndef lsfbCheckKeywords_H
#define lsfbCheckKeywords_H

#include "dictionary.H"
#include "error.H"
#include "wordList.H"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace lsfb
{

//- Edit distance (insertions, deletions, substitutions; case-insensitive)
inline std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        prev[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const bool same =
                std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
            cur[j] = std::min
            ({
                prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)
            });
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}


//- Stop on the first entry of dict whose keyword is not in valid
inline void checkKeywords(const dictionary& dict, const wordList& valid)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile" || valid.found(key))
        {
            continue;
        }
        word closest;
        std::size_t best = std::string::npos;
        for (const word& v : valid)
        {
            const std::size_t d = editDistance(key, v);
            if (d < best)
            {
                best = d;
                closest = v;
            }
        }
        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' in " << dict.dictName();
        if (!closest.empty() && best <= std::max<std::size_t>(2, key.size()/3))
        {
            FatalIOError << " (did you mean '" << closest << "'?)";
        }
        FatalIOError
            << nl << "Valid entries are: " << valid
            << exit(FatalIOError);
    }
}


inline void checkKeywords
(
    const dictionary& dict,
    std::initializer_list<const char*> valid
)
{
    wordList w;
    for (const char* v : valid)
    {
        w.append(word(v));
    }
    checkKeywords(dict, w);
}

} // End namespace lsfb
} // End namespace Foam

#endif
