// Closed-form eigen-decomposition of a real symmetric 3x3 matrix, robust for repeated and nearly
// repeated eigenvalues.
//
// Method (after C.M. Scherzinger, C.R. Dohrmann, "A robust algorithm for finding the eigenvalues
// and eigenvectors of 3x3 symmetric matrices", CMAME 197 (2008) 4007-4015,
// doi:10.1016/j.cma.2008.03.031; own implementation):
//   1. shift by the mean eigenvalue and scale the deviator D by its largest entry, so that the
//      rest is scale-free and the small-strain case b - I = O(1e-8) loses no digits;
//   2. the deviatoric cubic in Smith's (1961) scaled form t^3 - 3t - 2 cos3a = 0 gives the
//      eigenvalue that is farthest from the other two (always well conditioned); its root
//      2 cos(acos(.)/3) is found by a cubic fit and two Newton steps instead of acos and cos;
//   3. its eigenvector is the largest cross product of two rows of D - eta I (rank 2 there);
//   4. the other two eigenpairs come from the exact 2x2 problem in the plane orthogonal to it
//      (one Jacobi rotation), which stays accurate when they are equal or nearly equal.
// No open-ended iteration, no allocation, no NaN for any finite input (identity eigenvectors when D = 0).
#pragma once

#include "core/types.hpp"

namespace myodyn::material {

// Eigenvalues (descending) and orthonormal eigenvectors of a symmetric 3x3 matrix.
struct SymEigen3 {
    real_t value[3];      // value[0] >= value[1] >= value[2]
    real_t vector[3][3];  // vector[k] = unit eigenvector of value[k] (a right-handed triad)
};

// a = {a00, a11, a22, a01, a12, a20} (Voigt order xx yy zz xy yz zx, tensor components).
// Accuracy: residual |A v - lambda v| <= ~1e-15 max|dev A| for every pair; eigenvalues accurate
// to ~1e-15 max|dev A| absolutely (so pass b - I, not b, to keep small strains exact).
SymEigen3 eigen_sym3(const real_t a[6]);

}  // namespace myodyn::material
