#include "renderer/shapes/julia_fractal.h"

#include <cmath>
#include <complex>
#include <vector>

namespace nsc::shapes {

namespace {

using Algebra = scene::JuliaFractal::Algebra;
using Function = scene::JuliaFractal::Function;
using Complex = std::complex<double>;

// POV-Ray's tolerances: the bisection's end and the ray's start (fractal.cpp), and the least
// slope along the ray for a hypercomplex distance estimate (hypercomplex.cpp).
constexpr double kTolerance = 1e-7;
constexpr double kSlopeTolerance = 1e-8;
// A ray leaving the set (a shadow ray) starts on its inside, since the crossing reported is the
// point on the inside, and may cross the surface again at once: crossings this near are the
// surface the ray leaves.
constexpr double kNearTolerance = 1e-3;

// The hypercomplex product (commutative): POV-Ray's HMult.
glm::dvec4 HMul(const glm::dvec4& a, const glm::dvec4& b) {
    return glm::dvec4(a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w,
                      a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
                      a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w,
                      a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w);
}

glm::dvec4 HSquare(const glm::dvec4& q) {
    return glm::dvec4(q.x * q.x - q.y * q.y - q.z * q.z + q.w * q.w, 2.0 * (q.x * q.y - q.z * q.w),
                      2.0 * (q.z * q.x - q.w * q.y), 2.0 * (q.w * q.x + q.z * q.y));
}

// 1 / q; zero where q has no inverse (POV-Ray leaves the value undefined there).
glm::dvec4 HReciprocal(const glm::dvec4& q) {
    const double det = ((q.x - q.w) * (q.x - q.w) + (q.y + q.z) * (q.y + q.z)) *
                       ((q.x + q.w) * (q.x + q.w) + (q.y - q.z) * (q.y - q.z));
    if (det == 0.0) return glm::dvec4(0.0);
    const double mod = glm::dot(q, q);
    const double k = q.x * q.w - q.y * q.z;
    return glm::dvec4(q.x * mod - 2 * q.w * k, -q.y * mod - 2 * q.z * k, -q.z * mod - 2 * q.y * k,
                      q.w * mod - 2 * q.x * k) /
           det;
}

// POV-Ray's complex functions, with its formulas and branches.
Complex ComplexSqrt(Complex z) {
    if (z == Complex(0.0)) return Complex(0.0);
    return std::polar(std::sqrt(std::abs(z)), std::atan2(z.imag(), z.real()) / 2);
}
Complex ComplexLn(Complex z) {
    return Complex(std::log(std::abs(z)), std::atan2(z.imag(), z.real()));
}
Complex ComplexAtanh(Complex z) {
    if (z.real() == 0.0) return Complex(0.0, std::atan(z.imag()));
    if (std::fabs(z.real()) == 1.0 && z.imag() == 0.0) return Complex(0.0);
    if (std::fabs(z.real()) < 1.0 && z.imag() == 0.0)
        return Complex(std::log((1 + z.real()) / (1 - z.real())) / 2, 0.0);
    const Complex den = 1.0 - z;
    if (std::norm(den) == 0.0) return Complex(0.0);
    return 0.5 * ComplexLn((1.0 + z) / den);
}
Complex ComplexFunction(Function f, Complex z, Complex exponent) {
    const double x = z.real(), y = z.imag();
    const Complex i(0.0, 1.0);
    switch (f) {
        case Function::Exp:
            return std::polar(std::exp(x), y);
        case Function::Ln:
            return ComplexLn(z);
        case Function::Sin:
            return Complex(std::sin(x) * std::cosh(y), std::cos(x) * std::sinh(y));
        case Function::Sinh:
            return Complex(std::sinh(x) * std::cos(y), std::cosh(x) * std::sin(y));
        case Function::Cos:
            return Complex(std::cos(x) * std::cosh(y), -std::sin(x) * std::sinh(y));
        case Function::Cosh:
            return Complex(std::cosh(x) * std::cos(y), std::sinh(x) * std::sin(y));
        case Function::Asin: {  // -i ln(i z + sqrt(1 - z^2))
            const Complex l = ComplexLn(ComplexSqrt(1.0 - z * z) + i * z);
            return Complex(l.imag(), -l.real());
        }
        case Function::Acos: {  // -i ln(z + sqrt(z^2 - 1))
            const Complex l = ComplexLn(ComplexSqrt(z * z - 1.0) + z);
            return Complex(l.imag(), -l.real());
        }
        case Function::Asinh:
            return ComplexLn(ComplexSqrt(z * z + 1.0) + z);
        case Function::Acosh:
            return ComplexLn(ComplexSqrt(z * z - 1.0) + z);
        case Function::Atanh:
            return ComplexAtanh(z);
        case Function::Atan: {
            if (x == 0.0 && y == 0.0) return Complex(0.0);
            if (y == 0.0) return Complex(std::atan(x), 0.0);
            if (x == 0.0) {
                const Complex t = ComplexAtanh(Complex(y, 0.0));
                return Complex(-t.imag(), t.real());
            }
            const Complex iz = i * z;
            if (std::norm(1.0 + iz) == 0.0) return Complex(0.0);
            const Complex l = ComplexLn((1.0 - iz) / (1.0 + iz));
            return Complex(-0.5 * l.imag(), 0.5 * l.real());
        }
        case Function::Tan: {
            const double d = std::cos(2 * x) + std::cosh(2 * y);
            if (d == 0.0) return Complex(0.0);
            return Complex(std::sin(2 * x) / d, std::sinh(2 * y) / d);
        }
        case Function::Tanh: {
            const double d = std::cosh(2 * x) + std::cos(2 * y);
            if (d == 0.0) return Complex(0.0);
            return Complex(std::sinh(2 * x) / d, std::sin(2 * y) / d);
        }
        case Function::Pwr: {
            if (z == Complex(0.0)) return Complex(0.0);
            const Complex t = ComplexLn(z) * exponent;
            return std::polar(t.real() < -690 ? 0.0 : std::exp(t.real()), t.imag());
        }
        default:
            return z;
    }
}

// f of a hypercomplex number, through its two complex components (POV-Ray's HFunc).
glm::dvec4 HFunction(Function f, const glm::dvec4& q, Complex exponent) {
    const Complex ra = ComplexFunction(f, Complex(q.x - q.w, q.y + q.z), exponent);
    const Complex rb = ComplexFunction(f, Complex(q.x + q.w, q.y - q.z), exponent);
    return glm::dvec4(0.5 * (ra.real() + rb.real()), 0.5 * (ra.imag() + rb.imag()),
                      0.5 * (ra.imag() - rb.imag()), 0.5 * (rb.real() - ra.real()));
}

bool IsHypercomplexFunction(Function f) {
    return f != Function::Sqr && f != Function::Cube && f != Function::Reciprocal;
}

}  // namespace

/// The points of one iteration: q[0] the start, q[i] after step i.
struct JuliaFractalShape::Orbit {
    explicit Orbit(int n) {
        if (n + 1 > kFixed) {
            heap.resize(static_cast<std::size_t>(n) + 1);
            q = heap.data();
        }
    }
    static constexpr int kFixed = 65;
    glm::dvec4 fixed[kFixed];
    std::vector<glm::dvec4> heap;
    glm::dvec4* q = fixed;
};

std::unique_ptr<Shape> JuliaFractalShape::Create(const scene::JuliaFractal& s) {
    return std::make_unique<JuliaFractalShape>(s);
}

JuliaFractalShape::JuliaFractalShape(const scene::JuliaFractal& s) : f_(s) {
    f_.maxIteration = std::max(1, std::min(f_.maxIteration, kMaxIterations));
    step_ = 1.0 / std::max(1.0, f_.precision);
    double r = 4.0;
    exitValue_ = 16.0;
    if (f_.algebra == Algebra::Quaternion) {
        // The set lies within 1 + |c| (and within 2) of the origin.
        r = std::min(2.0, 1.0 + glm::length(f_.c) + kTolerance);
        exitValue_ = r * r + kTolerance;
    }
    radius2_ = r * r;
}

Bounds3 JuliaFractalShape::ObjectBounds() const {
    const double r = std::sqrt(radius2_);
    return Bounds3(glm::dvec3(-r), glm::dvec3(r));
}

glm::dvec4 JuliaFractalShape::Step(glm::dvec4 q, const Complex& exponent) const {
    if (f_.algebra == Algebra::Quaternion) {
        const double d = q.y * q.y + q.z * q.z + q.w * q.w, x2 = q.x * q.x;
        if (f_.function == Function::Cube) {
            const double k = 3.0 * x2 - d;
            q = glm::dvec4(q.x * (x2 - 3.0 * d), q.y * k, q.z * k, q.w * k);
        } else {
            q = glm::dvec4(x2 - d, 2.0 * q.x * q.y, 2.0 * q.x * q.z, 2.0 * q.x * q.w);
        }
    } else if (f_.function == Function::Reciprocal) {
        q = HReciprocal(q);
    } else if (IsHypercomplexFunction(f_.function)) {
        q = HFunction(f_.function, q, exponent);
    } else {
        q = HSquare(q);  // sqr, and cube: POV-Ray iterates z^2 for both
    }
    return q + f_.c;
}

bool JuliaFractalShape::Iterate(const glm::dvec3& p, Orbit& orbit) const {
    glm::dvec4 q(
        p, (f_.distance - f_.slice.x * p.x - f_.slice.y * p.y - f_.slice.z * p.z) / f_.slice.w);
    orbit.q[0] = q;
    const Complex exponent(f_.exponent.x, f_.exponent.y);
    for (int i = 1; i <= f_.maxIteration; ++i) {
        if (glm::dot(q, q) > exitValue_) return false;
        q = Step(q, exponent);
        orbit.q[i] = q;
    }
    return true;
}

bool JuliaFractalShape::IterateWithDistance(const glm::dvec3& p, const glm::dvec3& direction,
                                            Orbit& orbit, double* dist) const {
    glm::dvec4 q(
        p, (f_.distance - f_.slice.x * p.x - f_.slice.y * p.y - f_.slice.z * p.z) / f_.slice.w);
    orbit.q[0] = q;
    const Complex exponent(f_.exponent.x, f_.exponent.y);
    for (int i = 1; i <= f_.maxIteration; ++i) {
        const double norm = glm::dot(q, q);
        if (norm > exitValue_) {
            if (f_.algebra == Algebra::Quaternion) {
                // |z_i| / |dz_i/dz_0| log |z_i|^2, the derivative's norm being the product of
                // the orbit's norms times 2^i (3^i for cube).
                double product = 1.0;
                for (int j = 0; j < i; ++j) product *= glm::dot(orbit.q[j], orbit.q[j]);
                const double power =
                    std::pow(f_.function == Function::Cube ? 3.0 : 2.0, -static_cast<double>(i));
                *dist = power * std::sqrt(norm / product) * std::log(norm);
                return false;
            }
            // The value's slope along the ray, from the normal of the steps so far.
            double slope = glm::dot(OrbitNormal(orbit, i - 1), direction);
            *dist = step_;
            if (slope < -kSlopeTolerance) {
                slope *= -2.0;
                if (norm > step_ * slope && norm < 30 * step_ * slope) *dist = norm / slope;
            }
            return false;
        }
        q = Step(q, exponent);
        orbit.q[i] = q;
    }
    *dist = step_;
    return true;
}

glm::dvec3 JuliaFractalShape::OrbitNormal(const Orbit& orbit, int n) const {
    const glm::dvec4* q = orbit.q;
    if (f_.algebra == Algebra::Quaternion) {
        // The Jacobian's rows for x, y, z carried through the n steps, applied to q[n].
        glm::dvec4 rows[3] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
        for (int i = 1; i <= n; ++i) {
            const glm::dvec4& a = q[i - 1];
            for (glm::dvec4& r : rows) {
                if (f_.function == Function::Cube) {
                    const double d = a.y * a.y + a.z * a.z + a.w * a.w, x2 = a.x * a.x;
                    const double t = 2.0 * (r.y * a.y + r.z * a.z + r.w * a.w);
                    const double t2 = 6.0 * a.x * r.x - t;
                    const double k = 3.0 * x2 - d;
                    r = glm::dvec4((r.x * (x2 - d) - a.x * t) * 3.0, r.y * k + a.y * t2,
                                   r.z * k + a.z * t2, r.w * k + a.w * t2);
                } else {
                    r = glm::dvec4(r.x * a.x - r.y * a.y - r.z * a.z - r.w * a.w,
                                   r.x * a.y + a.x * r.y, r.x * a.z + a.x * r.z,
                                   r.x * a.w + a.x * r.w);
                }
            }
        }
        return glm::dvec3(glm::dot(rows[0], q[n]), glm::dot(rows[1], q[n]),
                          glm::dot(rows[2], q[n]));
    }
    const Complex exponent(f_.exponent.x, f_.exponent.y);
    glm::dvec4 acc = q[0];
    double scale = 1.0;
    if (f_.function == Function::Sqr) scale = 2.0;
    for (int i = 1; i < n; ++i) {
        if (f_.function == Function::Reciprocal) {
            acc = HMul(acc, -HSquare(HReciprocal(q[i])));
        } else if (IsHypercomplexFunction(f_.function)) {
            acc = HMul(HFunction(f_.function, q[i], exponent), acc);
        } else {
            acc = HMul(q[i], acc);
            if (f_.function == Function::Sqr) scale *= 2.0;
        }
    }
    const glm::dvec4 m = q[n] * scale;
    return glm::dvec3(acc.x * m.x + acc.y * m.y + acc.z * m.z + acc.w * m.w,
                      -acc.y * m.x + acc.x * m.y - acc.w * m.z + acc.z * m.w,
                      -acc.z * m.x - acc.w * m.y + acc.x * m.z + acc.y * m.w);
}

bool JuliaFractalShape::Inside(const glm::dvec3& p) const {
    Orbit orbit(f_.maxIteration);
    return Iterate(p, orbit);
}

int JuliaFractalShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                            int maxHits) const {
    return March(ray, tMin, tMax, out, maxHits);
}

bool JuliaFractalShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    return March(ray, tMin, tMax, hit, 1) == 1;
}

int JuliaFractalShape::March(const Ray& ray, double tMin, double tMax, LocalHit* out,
                             int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0.0) || !std::isfinite(len)) return 0;
    const glm::dvec3 d = ray.direction / len;
    const glm::dvec3& o = ray.origin;
    // The bounding sphere about the origin.
    const double closest = -glm::dot(o, d);
    const double oc2 = glm::dot(o, o);
    if (oc2 >= radius2_ && closest < 1e-10) return 0;
    const double half2 = radius2_ - oc2 + closest * closest;
    if (!(half2 > 1e-10)) return 0;
    double depth = closest - std::sqrt(half2);
    const double depthMax = closest + std::sqrt(half2);
    if (depthMax < kTolerance) return 0;
    if (depth < kTolerance) depth = kTolerance;

    Orbit orbit(f_.maxIteration);
    int n = 0;
    double dist = 0, distNext = 0;
    glm::dvec3 next = o + depth * d;
    bool inside = IterateWithDistance(next, d, orbit, &dist);
    if (inside) {  // a ray leaving the set (a shadow ray) starts a little further
        next += 2.0 * kTolerance * d;
        depth += 2.0 * kTolerance;
        if (depth > depthMax) return 0;
        inside = IterateWithDistance(next, d, orbit, &dist);
    }
    bool lastInside = false;
    while (depth < depthMax) {
        // March until a step changes sides.
        glm::dvec3 p;
        bool nextInside;
        for (;;) {
            if (dist < step_) dist = step_;
            depth += dist;
            if (depth > depthMax) return n;
            p = next;
            next += dist * d;
            nextInside = IterateWithDistance(next, d, orbit, &distNext);
            if (nextInside != inside) {
                depth -= dist;
                break;
            }
            dist = distNext;
        }
        // Bisect the step, keeping p on the side the ray came from.
        while (dist > kTolerance) {
            dist *= 0.5;
            const glm::dvec3 mid = p + dist * d;
            lastInside = Iterate(mid, orbit);
            if (lastInside == inside) {
                p = mid;
                depth += dist;
                if (depth > depthMax) return n;
            }
        }
        // The normal is taken from the orbit of the point on the inside.
        if (!inside) {
            p += dist * d;
            depth += dist;
            Iterate(p, orbit);
        } else if (lastInside != inside) {
            Iterate(p, orbit);
        }
        const double t = depth / len;
        if (t > tMin && t > kNearTolerance && t < tMax) {
            PushHit(out, n, maxHits, t, OrbitNormal(orbit, f_.maxIteration));
            if (n >= maxHits) return n;
        }
        dist = distNext;
        inside = nextInside;
    }
    return n;
}

}  // namespace nsc::shapes
