// POV-Ray keeps each transform with an inverse built alongside it rather than inverted after:
// translate negates, scale takes reciprocals, rotate transposes its rotation; only the matrix
// keyword (and a transform block's `inverse`) is inverted, by the cofactors of the 4 x 4 matrix
// over its determinant (POV-Ray's MInvers).
#include "lang/build/transform_inverse.h"

#include <cmath>

namespace nsc::lang {

namespace {

bool LinearIsIdentity(const glm::dmat4& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (m[c][r] != (c == r ? 1.0 : 0.0)) return false;
    return true;
}

bool LinearIsDiagonal(const glm::dmat4& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (c != r && m[c][r] != 0.0) return false;
    return true;
}

// A rotation as `rotate` builds it: orthonormal to rounding, determinant +1.
bool LinearIsRotation(const glm::dmat4& m) {
    const glm::dmat3 a(m);
    const glm::dmat3 p = glm::transpose(a) * a;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::fabs(p[c][r] - (c == r ? 1.0 : 0.0)) > 1e-13) return false;
    return glm::determinant(a) > 0;
}

// The 3 x 3 determinant of rows (a, b, c) of POV-Ray's row-vector matrix, its six products in
// the order POV-Ray sums them.
double Minor(double a0, double a1, double a2, double b0, double b1, double b2, double c0, double c1,
             double c2) {
    return a0 * b1 * c2 + a1 * b2 * c0 + a2 * b0 * c1 - c0 * b1 * a2 - c1 * b2 * a0 - c2 * b0 * a1;
}

}  // namespace

// The cofactor inverse. In POV-Ray's row-vector matrices element [i][j] is glm's m[i][j]
// (column i, row j), so the formulas read m as they stand.
glm::dmat4 CofactorInverse(const glm::dmat4& m) {
    double d[4][4];
    for (int i = 0; i < 4; ++i) {
        int rows[3], n = 0;
        for (int k = 0; k < 4; ++k)
            if (k != i) rows[n++] = k;
        for (int j = 0; j < 4; ++j) {
            int cols[3], c = 0;
            for (int k = 0; k < 4; ++k)
                if (k != j) cols[c++] = k;
            const auto e = [&](int row, int col) { return m[rows[row]][cols[col]]; };
            d[i][j] = Minor(e(0, 0), e(0, 1), e(0, 2), e(1, 0), e(1, 1), e(1, 2), e(2, 0), e(2, 1),
                            e(2, 2));
        }
    }
    const double det =
        m[0][0] * d[0][0] - m[0][1] * d[0][1] + m[0][2] * d[0][2] - m[0][3] * d[0][3];
    glm::dmat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = ((i + j) % 2 ? -d[j][i] : d[j][i]) / det;
    return r;
}

glm::dmat4 PovInverse(const glm::dmat4& m) {
    const bool affine = m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0;
    const bool moves = m[3][0] != 0.0 || m[3][1] != 0.0 || m[3][2] != 0.0;
    if (affine && LinearIsIdentity(m)) {
        glm::dmat4 r(1.0);
        r[3] = glm::dvec4(-m[3][0], -m[3][1], -m[3][2], 1.0);
        return r;
    }
    if (affine && !moves && LinearIsDiagonal(m))
        return glm::dmat4(glm::dvec4(1.0 / m[0][0], 0, 0, 0), glm::dvec4(0, 1.0 / m[1][1], 0, 0),
                          glm::dvec4(0, 0, 1.0 / m[2][2], 0), glm::dvec4(0, 0, 0, 1));
    if (affine && !moves && LinearIsRotation(m)) return glm::transpose(m);
    return CofactorInverse(m);
}

}  // namespace nsc::lang
