#include "material/eigen_sym3.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "support/material_point.hpp"

namespace myodyn::material {
namespace {

using test::Mat3;

// Q diag(d) Q^T in Voigt storage.
void rotated_diagonal(const Mat3& q, const real_t d[3], real_t a[6]) {
    real_t m[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            m[i][j] = 0;
            for (int k = 0; k < 3; ++k) m[i][j] += q[3 * i + k] * d[k] * q[3 * j + k];
        }
    a[0] = m[0][0];
    a[1] = m[1][1];
    a[2] = m[2][2];
    a[3] = m[0][1];
    a[4] = m[1][2];
    a[5] = m[2][0];
}

real_t max_abs6(const real_t a[6]) {
    real_t m = 0;
    for (int c = 0; c < 6; ++c) m = std::max(m, std::fabs(a[c]));
    return m;
}

// Residual |A v - l v|, orthonormality and reconstruction, relative to the deviatoric size of A
// (the absolute accuracy the method promises). 1e-13: round-off of ~20 flops on O(1) numbers
// after scaling, with a margin of ~100.
void expect_accurate(const real_t a[6]) {
    const SymEigen3 e = eigen_sym3(a);
    const real_t mean = (a[0] + a[1] + a[2]) / 3;
    real_t dev[6] = {a[0] - mean, a[1] - mean, a[2] - mean, a[3], a[4], a[5]};
    const real_t scale = std::max(max_abs6(dev), 1e-300);
    const real_t A[3][3] = {{a[0], a[3], a[5]}, {a[3], a[1], a[4]}, {a[5], a[4], a[2]}};
    for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(std::isfinite(e.value[k]));
        const real_t* v = e.vector[k];
        for (int i = 0; i < 3; ++i) {
            const real_t av = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
            EXPECT_LE(std::fabs(av - e.value[k] * v[i]), 1e-13 * scale) << "pair " << k;
        }
        for (int m = 0; m < 3; ++m) {
            const real_t dot = v[0] * e.vector[m][0] + v[1] * e.vector[m][1] + v[2] * e.vector[m][2];
            EXPECT_NEAR(dot, k == m ? 1.0 : 0.0, 1e-14);
        }
    }
    EXPECT_GE(e.value[0], e.value[1]);
    EXPECT_GE(e.value[1], e.value[2]);
    // Eigenvalues against Eigen's iterative (QR) solver on the deviator.
    Eigen::Matrix3d d;
    d << dev[0], dev[3], dev[5], dev[3], dev[1], dev[4], dev[5], dev[4], dev[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(d);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.value[k] - mean, ref.eigenvalues()(2 - k), 1e-13 * scale);
}

TEST(EigenSym3, RandomSymmetricMatrices) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<real_t> u(-1.0, 1.0);
    for (int n = 0; n < 2000; ++n) {
        const real_t a[6] = {u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
        expect_accurate(a);
    }
}

TEST(EigenSym3, MultipleOfIdentityGivesIdentityVectors) {
    const real_t a[6] = {2.5, 2.5, 2.5, 0, 0, 0};
    const SymEigen3 e = eigen_sym3(a);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(e.value[k], 2.5);
        for (int j = 0; j < 3; ++j) EXPECT_EQ(e.vector[k][j], j == k ? 1.0 : 0.0);
    }
    const real_t zero[6] = {0, 0, 0, 0, 0, 0};
    const SymEigen3 z = eigen_sym3(zero);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(z.value[k], 0.0);
}

TEST(EigenSym3, RepeatedAndNearlyRepeatedEigenvaluesInRotatedFrames) {
    const auto rotations = std::vector<Mat3>{test::rotation(1, 2, 3, 0.7), test::rotation(-1, 0.3, 0.2, 2.9),
                                             test::rotation(0, 0, 1, 1e-9), test::identity3()};
    // Pairs split by 0, 1e-16 ... 1e-4 relative, in both orders, plus equally spaced.
    for (const Mat3& q : rotations) {
        for (real_t split : {0.0, 1e-16, 1e-13, 1e-10, 1e-7, 1e-4}) {
            for (real_t third : {0.3, 1.7}) {
                const real_t d[3] = {1.0, 1.0 + split, third};
                real_t a[6];
                rotated_diagonal(q, d, a);
                expect_accurate(a);
                const SymEigen3 e = eigen_sym3(a);
                real_t sorted[3] = {d[0], d[1], d[2]};
                std::sort(sorted, sorted + 3, std::greater<>());
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.value[k], sorted[k], 1e-14);
            }
        }
        const real_t spaced[3] = {-1.0, 0.0, 1.0};
        real_t a[6];
        rotated_diagonal(q, spaced, a);
        expect_accurate(a);
    }
}

TEST(EigenSym3, TinyDeviatorKeepsRelativeAccuracy) {
    // b - I at a strain of 1e-9: the eigenvalues must be right to ~1e-15 of 1e-9, not of 1.
    const Mat3 q = test::rotation(0.2, -1, 0.5, 1.1);
    const real_t d[3] = {3e-9, -1e-9, 0.5e-9};
    real_t a[6];
    rotated_diagonal(q, d, a);
    const SymEigen3 e = eigen_sym3(a);
    EXPECT_NEAR(e.value[0], 3e-9, 1e-23);
    EXPECT_NEAR(e.value[1], 0.5e-9, 1e-23);
    EXPECT_NEAR(e.value[2], -1e-9, 1e-23);
}

TEST(EigenSym3, NoNaNForExtremeButFiniteInput) {
    const real_t cases[][6] = {{1e-300, 0, 0, 0, 0, 0},
                               {1e150, -1e150, 0, 1e150, 0, 0},
                               {0, 0, 0, 1e-200, 0, 0},
                               {1, 1, 1, 1e-17, 0, 0}};
    for (const auto& a : cases) {
        const SymEigen3 e = eigen_sym3(a);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(std::isfinite(e.value[k]));
            for (int j = 0; j < 3; ++j) EXPECT_TRUE(std::isfinite(e.vector[k][j]));
        }
    }
}

// Diagonals whose entries differ by an ulp or two: the rounded mean leaves a deviator that is not
// traceless ({a, b, a} one ulp apart became {1, 0, 1} after scaling, D - eta I had rank 1 and the
// eigenvector was 0/0). Found as a NaN in a tet of a resting Ogden muscle (alpha = 21.4, b - I
// ~ 2^-51 on the diagonal). Every pattern of 0, 1 or 2 ulps on every diagonal, at several
// magnitudes, with and without a tiny off-diagonal term.
TEST(EigenSym3, DiagonalsAFewUlpsApartStayFinite) {
    for (real_t base : {0x1p-51, 1.0, 3.7e-9, 1e-200, 5e100}) {
        for (int p = 0; p < 27; ++p) {
            for (real_t off : {0.0, base * 0x1p-60}) {
                const int ulps[3] = {p % 3, (p / 3) % 3, p / 9};
                real_t a[6] = {base, base, base, off, 0, 0};
                for (int k = 0; k < 3; ++k)
                    for (int u = 0; u < ulps[k]; ++u) a[k] = std::nextafter(a[k], 2 * a[k]);
                const SymEigen3 e = eigen_sym3(a);
                for (int k = 0; k < 3; ++k) {
                    ASSERT_TRUE(std::isfinite(e.value[k])) << "base " << base << " pattern " << p;
                    for (int j = 0; j < 3; ++j) ASSERT_TRUE(std::isfinite(e.vector[k][j]));
                    // Eigenvalues within the diagonal's range (Gershgorin, the off term is tiny).
                    EXPECT_GE(e.value[k], base * (1 - 1e-15));
                    EXPECT_LE(e.value[k], a[0] + a[1] + a[2] - 2 * base + base * 1e-15);
                }
                // The deviator is below the resolution of the values here, so the accuracy is a
                // few ulps of the mean rather than 1e-13 of the deviator: residual and
                // orthonormality to that level.
                const real_t tol = 8 * std::numeric_limits<real_t>::epsilon() * base;
                const real_t A[3][3] = {{a[0], a[3], a[5]}, {a[3], a[1], a[4]}, {a[5], a[4], a[2]}};
                for (int k = 0; k < 3; ++k) {
                    const real_t* v = e.vector[k];
                    for (int i = 0; i < 3; ++i)
                        EXPECT_LE(std::fabs(A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2] - e.value[k] * v[i]), tol);
                    for (int m = 0; m < 3; ++m)
                        EXPECT_NEAR(v[0] * e.vector[m][0] + v[1] * e.vector[m][1] + v[2] * e.vector[m][2],
                                    k == m ? 1.0 : 0.0, 1e-14);
                }
            }
        }
    }
}

}  // namespace
}  // namespace myodyn::material
