#pragma once
// Deformable registration of a 4D-CT phase to the reference phase: ITK's multi-resolution
// diffeomorphic demons (the default), or a B-spline free-form deformation to compare it with
// (ITK types stay in itk_demons.cpp and itk_bspline.cpp). docs/measure.md says why demons and
// what the settings do.
#include <functional>

#include "core/volume.h"
#include "imaging/itk_bspline.h"
#include "imaging/itk_demons.h"

namespace pneuma::imaging {

using DemonsSettings = detail::RawDemonsSettings;
using DemonsReport = detail::RawDemonsReport;

// The displacement field u on the fixed image's grid, with moving(X + u(X)) ~ fixed(X): for
// fixed = the reference phase, u carries reference points to where they are in the moving
// phase (the convention of the phantom's ground truth). Throws InputError when the two
// images are not on the same grid.
// `initial`, when given, is the field to start from (on the fixed grid): a neighbouring phase's.
DisplacementField register_demons(const Volume<float>& fixed, const Volume<float>& moving, const DemonsSettings& settings,
                                  DemonsReport* report = nullptr,
                                  const std::function<void(unsigned level, unsigned iteration, double metric)>& progress = {},
                                  const DisplacementField* initial = nullptr);

using BsplineSettings = detail::RawBsplineSettings;
using BsplineReport = detail::RawBsplineReport;

// The same field by a B-spline transform (same convention, same grid check).
DisplacementField register_bspline(const Volume<float>& fixed, const Volume<float>& moving, const BsplineSettings& settings,
                                   BsplineReport* report = nullptr,
                                   const std::function<void(unsigned level, unsigned iteration, double metric)>& progress = {});

}  // namespace pneuma::imaging
