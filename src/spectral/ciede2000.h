#pragma once
// Colour differences between two CIELAB colours (L*, a*, b* in x, y, z).
#include "core/math.h"

namespace prisme::color {

// CIEDE2000 with kL = kC = kH = 1, following G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000
// Color-Difference Formula: Implementation Notes, Supplementary Test Data, and Mathematical
// Observations", Color Res. Appl. 30(1), 2005. Their notes fix the cases the CIE text leaves
// open: hue of an achromatic colour is 0, and if either colour is achromatic the hue
// difference is 0 and the mean hue is the plain sum h1' + h2'.
double deltaE2000(const Vec3d& lab1, const Vec3d& lab2);

// CIE 1976 colour difference: Euclidean distance in L*a*b*.
double deltaE76(const Vec3d& lab1, const Vec3d& lab2);

}  // namespace prisme::color
