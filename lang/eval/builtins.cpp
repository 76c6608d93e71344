// Built-in functions and constants, with POV-Ray 3.7's exact semantics where output depends
// on them (str() formatting, the rand()/seed() generator, vrotate's rotation order).
#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "lang/build/builders.h"
#include "lang/eval/evaluator.h"
#include "renderer/texture/noise.h"

namespace nsc::lang {

namespace {

// 2000-01-01 00:00:00 UTC in Unix seconds: the origin of POV-Ray's now and datetime().
constexpr double kEpoch2000 = 946684800.0;

}  // namespace

namespace {

double Clamp(double f, double lo, double hi) {
    return f < lo ? lo : f > hi ? hi : f;
}
int ToInt(double f) {
    return std::isfinite(f) ? static_cast<int>(Clamp(f, -2e9, 2e9)) : 0;
}
// POV-Ray's (int) cast as its x86-64 build performs it: truncation, and INT_MIN for NaN and
// beyond int's range (so vturbulence's Octaves 1e10 is INT_MIN there, then held to 1).
int PovrayIntCast(double f) {
    return f > -2147483649.0 && f < 2147483648.0 ? static_cast<int>(f) : INT_MIN;
}

// |v| without overflow: the plain formula first (bit for bit what it always gave), and only
// when its squares overflow, again on v scaled by its largest component (vlength(<1e200,0,0>)
// is 1e200, not inf).
double Length(glm::dvec3 v) {
    double l = glm::length(v);
    if (std::isfinite(l) || !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        return l;
    double big = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return big * glm::length(v / big);
}

}  // namespace

/// POV-Ray's str(): printf("%[0][L][.P]f") built the way POV-Ray 3.7 builds it.
std::string FormatPovFloat(double value, int width, int precision) {
    width = std::max(-200, std::min(width, 200));
    precision = std::min(precision, 100);
    std::string fmt = "%";
    if (width < 0) fmt += '0';
    if (width != 0) fmt += std::to_string(width < 0 ? -width : width);
    if (precision >= 0) {
        fmt += '.';
        fmt += std::to_string(precision);
    }
    fmt += "f";
    int n = std::snprintf(nullptr, 0, fmt.c_str(), value);
    std::string out(static_cast<std::size_t>(std::max(n, 0)) + 1, '\0');
    std::snprintf(out.data(), out.size(), fmt.c_str(), value);
    out.resize(static_cast<std::size_t>(std::max(n, 0)));
    return out;
}

/// POV-Ray's rotate: about x, then y, then z, degrees, in its left-handed frame.
glm::dmat4 PovRotation(glm::dvec3 degrees) {
    glm::dvec3 r = degrees * (M_PI / 180.0);
    glm::dmat4 m(1.0);
    m = glm::rotate(glm::dmat4(1.0), r.x, glm::dvec3(1, 0, 0)) * m;
    m = glm::rotate(glm::dmat4(1.0), r.y, glm::dvec3(0, 1, 0)) * m;
    m = glm::rotate(glm::dmat4(1.0), r.z, glm::dvec3(0, 0, 1)) * m;
    return m;
}

namespace {

// A built-in's call: its arguments read by type, and its domain errors. Arguments where the
// function has no real, finite value are errors (as ln(0) is in POV-Ray too), never a silent
// inf or NaN. A result merely too large for a double (exp(1000)) is inf, as from the operators
// and in POV-Ray; geometry refuses it where it is used.
struct BuiltinCall {
    Evaluator& ev;
    const Expr& e;
    double F(std::size_t i) const { return ev.EvalFloat(*e.args[i]); }
    glm::dvec3 V(std::size_t i) const { return ev.ToVec3(ev.Eval(*e.args[i]), e.args[i]->loc); }
    std::string S(std::size_t i) const { return ev.ToStr(ev.Eval(*e.args[i]), e.args[i]->loc); }
    // The message is built only once the argument is known to be bad.
    [[noreturn]] void OutOfDomain(const std::string& why) const {
        ev.Fail(e.loc, "argument of '" + ev.Name(e.sym) + "' is outside its domain" +
                           (why.empty() ? "" : ": " + why));
    }
    void Domain(bool ok) const {
        if (!ok) OutOfDomain("");
    }
};

}  // namespace

// Built-ins on one or two numbers: powers, logarithms, trigonometry, angles, rounding.
Value Evaluator::EvalMathBuiltin(const Expr& e) {
    BuiltinCall call{*this, e};
    switch (e.builtin) {
        case Builtin::Abs:
            return Value::Float(std::fabs(call.F(0)));
        case Builtin::Sqrt: {
            double a = call.F(0);
            call.Domain(a >= 0);
            return Value::Float(std::sqrt(a));
        }
        case Builtin::Sqr: {
            double a = call.F(0);
            return Value::Float(a * a);
        }
        case Builtin::Pow: {
            double a = call.F(0), b = call.F(1);
            // POV-Ray 3.7 stops at pow(0, 0) too ("Domain error"); it returns inf for pow(0, -1)
            // and NaN for pow(-8, 1/3), which nsc refuses like ln(0) [diff].
            if (a == 0 && b == 0) call.OutOfDomain("pow(0, 0) is undefined");
            if (a == 0 && b < 0)
                call.OutOfDomain("pow(0, " + Num(b) + "): 0 to a negative power is infinite");
            if (a < 0 && std::isfinite(b) && b != std::floor(b))
                call.OutOfDomain("pow(" + Num(a) + ", " + Num(b) +
                                 "): a negative number to a fractional power is not a real number");
            return Value::Float(std::pow(a, b));
        }
        case Builtin::Exp:
            return Value::Float(std::exp(call.F(0)));
        case Builtin::Log: {
            double a = call.F(0);
            call.Domain(a > 0);
            return Value::Float(std::log10(a));
        }
        case Builtin::Ln: {
            double a = call.F(0);
            call.Domain(a > 0);
            return Value::Float(std::log(a));
        }
        case Builtin::Sin:
            return Value::Float(std::sin(call.F(0)));
        case Builtin::Cos:
            return Value::Float(std::cos(call.F(0)));
        case Builtin::Tan:
            return Value::Float(std::tan(call.F(0)));
        case Builtin::Asin: {
            double a = call.F(0);
            call.Domain(a >= -1 && a <= 1);
            return Value::Float(std::asin(a));
        }
        case Builtin::Acos: {
            double a = call.F(0);
            call.Domain(a >= -1 && a <= 1);
            return Value::Float(std::acos(a));
        }
        case Builtin::Atan:
            return Value::Float(std::atan(call.F(0)));
        case Builtin::Atan2: {
            double a = call.F(0), b = call.F(1);
            if (a == 0 && b == 0)
                call.OutOfDomain("atan2(0, 0) has no angle (POV-Ray stops here too)");
            return Value::Float(std::atan2(a, b));
        }
        case Builtin::Sinh:
            return Value::Float(std::sinh(call.F(0)));
        case Builtin::Cosh:
            return Value::Float(std::cosh(call.F(0)));
        case Builtin::Tanh:
            return Value::Float(std::tanh(call.F(0)));
        case Builtin::Asinh:
            return Value::Float(std::asinh(call.F(0)));
        case Builtin::Acosh: {
            double a = call.F(0);
            call.Domain(a >= 1);
            return Value::Float(std::acosh(a));
        }
        case Builtin::Atanh: {
            double a = call.F(0);
            call.Domain(a > -1 && a < 1);
            return Value::Float(std::atanh(a));
        }
        // POV-Ray multiplies by pi/180 in one step (M_PI_180): its last bits (radians(3) differed
        // in the 17th digit), and radians(1e308) does not overflow.
        case Builtin::Radians:
            return Value::Float(call.F(0) * (M_PI / 180.0));
        case Builtin::Degrees:
            return Value::Float(call.F(0) * 180.0 / M_PI);
        case Builtin::Int:
            return Value::Float(std::trunc(call.F(0)));
        case Builtin::Floor:
            return Value::Float(std::floor(call.F(0)));
        case Builtin::Ceil:
            return Value::Float(std::ceil(call.F(0)));
        default:
            break;
    }
    Fail(e.loc, "internal error: a built-in of another family");
}

// Built-ins on several numbers or a stream: mod, div, min, max, select, bitwise, rand and seed.
Value Evaluator::EvalArithmeticBuiltin(const Expr& e) {
    BuiltinCall call{*this, e};
    switch (e.builtin) {
        // Their remainder or quotient by 0 has no value (POV-Ray prints -nan and -2147483648).
        case Builtin::Mod: {
            double a = call.F(0), b = call.F(1);
            if (b == 0) call.OutOfDomain("mod(" + Num(a) + ", 0) divides by zero");
            return Value::Float(std::fmod(a, b));
        }
        case Builtin::Div: {
            double a = call.F(0), b = call.F(1);
            if (b == 0) call.OutOfDomain("div(" + Num(a) + ", 0) divides by zero");
            return Value::Float(std::trunc(a / b));
        }
        case Builtin::Min:
        case Builtin::Max: {
            double r = call.F(0);
            for (std::size_t i = 1; i < e.args.size(); ++i) {
                double a = call.F(i);
                r = e.builtin == Builtin::Min ? std::min(r, a) : std::max(r, a);
            }
            return Value::Float(r);
        }
        case Builtin::Select: {
            double a = call.F(0);
            if (e.args.size() == 3) return Eval(*e.args[a < 0 ? 1 : 2]);
            return Eval(*e.args[a < 0 ? 1 : a == 0 ? 2 : 3]);
        }
        case Builtin::Seed: {
            double s = call.F(0);
            randStreams_.push_back(static_cast<std::uint32_t>(
                static_cast<std::int64_t>(std::isfinite(s) ? Clamp(s, -9e18, 9e18) : 0)));
            return Value::Float(static_cast<double>(randStreams_.size() - 1));
        }
        case Builtin::Rand: {
            double s = call.F(0);
            if (!(s >= 0) || s >= static_cast<double>(randStreams_.size()))
                Fail(e.args[0]->loc, "rand() needs a stream made by seed()");
            std::uint32_t& r = randStreams_[static_cast<std::size_t>(s)];
            r = r * 1812433253u + 12345u;
            return Value::Float(static_cast<double>(r) / 4294967295.0);
        }
        case Builtin::Bitwise_And:
        case Builtin::Bitwise_Or:
        case Builtin::Bitwise_Xor: {
            // Converting a double outside the range of long long is undefined: an error.
            auto whole = [&](std::size_t i) {
                double f = call.F(i);
                if (!(std::fabs(f) < 9.2e18))
                    Fail(e.args[i]->loc,
                         Name(e.sym) + ": " + Num(f) + " is outside the range of 64-bit integers");
                return static_cast<long long>(f);
            };
            long long r = whole(0);
            for (std::size_t i = 1; i < e.args.size(); ++i) {
                long long b = whole(i);
                r = e.builtin == Builtin::Bitwise_And  ? (r & b)
                    : e.builtin == Builtin::Bitwise_Or ? (r | b)
                                                       : (r ^ b);
            }
            return Value::Float(static_cast<double>(r));
        }
        default:
            break;
    }
    Fail(e.loc, "internal error: a built-in of another family");
}

// Built-ins on vectors: length, normalisation, products, rotations.
Value Evaluator::EvalVectorBuiltin(const Expr& e) {
    BuiltinCall call{*this, e};
    switch (e.builtin) {
        case Builtin::Vlength:
            return Value::Float(Length(call.V(0)));
        case Builtin::Vnormalize: {
            glm::dvec3 a = call.V(0);
            double l = Length(a);
            if (l == 0) {
                Warn(e.loc, "normalizing a zero-length vector");
                return Value::Vec3(glm::dvec3(0));
            }
            return Value::Vec3(a / l);
        }
        case Builtin::Vdot: {
            glm::dvec3 a = call.V(0), b = call.V(1);
            return Value::Float(glm::dot(a, b));
        }
        case Builtin::Vcross: {
            glm::dvec3 a = call.V(0), b = call.V(1);
            return Value::Vec3(glm::cross(a, b));
        }
        case Builtin::Vrotate: {
            glm::dvec3 a = call.V(0), r = call.V(1);
            return Value::Vec3(glm::dvec3(PovRotation(r) * glm::dvec4(a, 1.0)));
        }
        case Builtin::VaxisRotate: {
            glm::dvec3 a = call.V(0), axis = call.V(1);
            double deg = call.F(2);
            double axisLength = Length(axis);
            if (axisLength == 0) Fail(e.args[1]->loc, "vaxis_rotate: zero-length axis");
            glm::dmat4 m = glm::rotate(glm::dmat4(1.0), deg * M_PI / 180.0, axis / axisLength);
            return Value::Vec3(glm::dvec3(m * glm::dvec4(a, 1.0)));
        }
        case Builtin::Vturbulence: {
            // vturbulence(Lambda, Omega, Octaves, A): POV-Ray's DTurbulence at A. It ignores
            // global_settings' noise_generator (POV-Ray's vector noise has the original lattice
            // only), and holds Octaves, truncated, to 1..10 without a word, as POV-Ray does.
            const double lambda = call.F(0), omega = call.F(1);
            const int octaves = std::clamp(PovrayIntCast(call.F(2)), 1, 10);
            const glm::dvec3 a = call.V(3);
            const glm::dvec3 turbulence = texture::VectorTurbulence(a, octaves, lambda, omega);
            if (!std::isfinite(turbulence.x) || !std::isfinite(turbulence.y) ||
                !std::isfinite(turbulence.z))
                call.OutOfDomain(
                    "the turbulence is not finite: A, or its last octave's point A * " +
                    ("Lambda^" + std::to_string(octaves - 1)) + ", is not");
            return Value::Vec3(turbulence);
        }
        case Builtin::TransformPoint: {
            // A transform function, as transforms.inc's vtransform() declares one.
            const Value t = Eval(*e.args[0]);
            if (t.kind != ValueKind::Transform)
                Fail(e.args[0]->loc, std::string("a transform function needs a transform, got ") +
                                         KindName(t.kind));
            const glm::dmat4& m = std::get<std::shared_ptr<const TransformValue>>(t.ref)->matrix;
            const glm::dvec3 p(call.F(1), call.F(2), call.F(3));
            return Value::Vec3(glm::dvec3(m * glm::dvec4(p, 1.0)));
        }
        default:
            break;
    }
    Fail(e.loc, "internal error: a built-in of another family");
}

// Built-ins on strings: formatting, concatenation, parts, case, conversions.
Value Evaluator::EvalStringBuiltin(const Expr& e) {
    BuiltinCall call{*this, e};
    switch (e.builtin) {
        case Builtin::Str: {
            double a = call.F(0);
            return Value::String(FormatPovFloat(a, ToInt(call.F(1)), ToInt(call.F(2))));
        }
        case Builtin::Vstr: {
            int n = ToInt(call.F(0));
            Value vec = Eval(*e.args[1]);
            if (!vec.IsNumeric()) Fail(e.args[1]->loc, "vstr() needs a vector");
            std::string sep = call.S(2);
            int w = ToInt(call.F(3)), p = ToInt(call.F(4));
            n = std::max(2, std::min(n, 5));
            std::string out;
            for (int i = 0; i < n; ++i) {
                // POV-Ray quirk: a float is not promoted here, vstr(3, 7, ...) prints 7,0,0.
                double c = i < vec.n ? vec.num[i] : 0.0;
                if (i) out += sep;
                out += FormatPovFloat(c, w, p);
            }
            return Value::String(out);
        }
        case Builtin::Concat: {
            // The parts are shared, not copied; the total is checked against the limit before
            // anything is built, so runaway doubling stops without allocating the result.
            std::vector<Value> parts;
            parts.reserve(e.args.size());
            std::size_t total = 0;
            for (std::size_t i = 0; i < e.args.size(); ++i) {
                parts.push_back(Eval(*e.args[i]));
                if (parts.back().kind != ValueKind::String)
                    ToStr(parts.back(), e.args[i]->loc);  // reports the type error
                total += parts.back().Str().size();
                CheckLength(total, e.loc);
            }
            std::string out;
            out.reserve(total);
            for (const Value& part : parts) out += part.Str();
            return Value::String(std::move(out));
        }
        case Builtin::Chr: {
            int c = ToInt(call.F(0));
            if (c < 0 || c > 255) Fail(e.args[0]->loc, "chr() needs a value from 0 to 255");
            return Value::String(std::string(1, static_cast<char>(c)));
        }
        case Builtin::Strlen:
            return Value::Float(static_cast<double>(call.S(0).size()));
        case Builtin::Substr: {
            std::string s = call.S(0);
            int p = ToInt(call.F(1)), l = ToInt(call.F(2));
            if (p < 1 || l < 0 ||
                static_cast<std::size_t>(p - 1) + static_cast<std::size_t>(l) > s.size())
                Fail(e.loc, "substr(): position " + std::to_string(p) + " and length " +
                                std::to_string(l) + " are outside a string of length " +
                                std::to_string(s.size()));
            return Value::String(
                s.substr(static_cast<std::size_t>(p - 1), static_cast<std::size_t>(l)));
        }
        case Builtin::Strupr:
        case Builtin::Strlwr: {
            std::string s = call.S(0);
            for (char& c : s)
                c = static_cast<char>(e.builtin == Builtin::Strupr
                                          ? std::toupper(static_cast<unsigned char>(c))
                                          : std::tolower(static_cast<unsigned char>(c)));
            return Value::String(s);
        }
        case Builtin::Val: {
            // As a literal that overflows a double is an error, so is val("1e999") (and
            // val("nan"), val("inf"), which strtod reads): POV-Ray would give inf or nan.
            std::string text = call.S(0);
            double d = std::atof(text.c_str());
            if (!std::isfinite(d)) Fail(e.loc, "val(\"" + text + "\") is not a finite number");
            return Value::Float(d);
        }
        case Builtin::Asc: {
            std::string s = call.S(0);
            return Value::Float(s.empty() ? 0.0 : static_cast<unsigned char>(s[0]));
        }
        case Builtin::Datetime: {
            // POV-Ray's datetime(T [, FORMAT]): T days after 2000-01-01 00:00:00 UTC, through
            // strftime (default "%Y-%m-%d %H:%M:%SZ").
            const double days = call.F(0);
            const std::string format = e.args.size() > 1 ? call.S(1) : "%Y-%m-%d %H:%M:%SZ";
            if (!(std::fabs(days) < 1e8))
                Fail(e.args[0]->loc, "datetime(): " + Num(days) + " days is outside the calendar");
            const std::time_t t =
                static_cast<std::time_t>(std::llround(kEpoch2000 + days * 86400.0));
            std::tm utc{};
            gmtime_r(&t, &utc);
            char text[512];
            const std::size_t n =
                format.empty() ? 0 : std::strftime(text, sizeof text, format.c_str(), &utc);
            if (n == 0 && !format.empty())
                Fail(e.args[1]->loc, "datetime(): the format gives no text or more than 511 bytes");
            return Value::String(std::string(text, n));
        }
        case Builtin::Strcmp: {
            // POV-Ray returns C strcmp()'s value, which glibc makes the difference of the
            // first differing bytes (strcmp("abc", "abzz") is -23); scripts see that number.
            std::string a = call.S(0), b = call.S(1);
            std::size_t i = 0;
            while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
            int ca = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
            int cb = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
            return Value::Float(ca - cb);
        }

        default:
            break;
    }
    Fail(e.loc, "internal error: a built-in of another family");
}

// Built-ins on what the scene has: defined identifiers, array dimensions, readable files.
Value Evaluator::EvalQueryBuiltin(const Expr& e) {
    BuiltinCall call{*this, e};
    switch (e.builtin) {
        case Builtin::Defined: {
            const Expr& arg = *e.args[0];
            if (arg.kind != Expr::Kind::Index) return Value::Float(Lookup(arg.sym) ? 1 : 0);
            // defined(A[i]...): false for an unset element; the array itself must exist.
            Value* base = Lookup(arg.args[0]->sym);
            if (!base)  // POV-Ray stops here too ("Expected ')', [ found instead")
                Fail(arg.loc,
                     "defined(" + Name(arg.args[0]->sym) + "[...]): the array is not declared");
            Value cur = *base;
            std::size_t next = 1;
            while (next < arg.args.size()) {
                if (cur.kind != ValueKind::Array)
                    Fail(arg.loc, "'" + Name(arg.args[0]->sym) + "' is not an array");
                std::shared_ptr<ArrayValue> arr = cur.Arr();
                std::size_t nIdx = arr->dims.size();
                if (arg.args.size() - next < nIdx)
                    Fail(arg.loc, "array '" + Name(arg.args[0]->sym) + "' has " +
                                      std::to_string(nIdx) + " dimension(s)");
                std::int64_t flat = 0;
                for (std::size_t d = 0; d < nIdx; ++d) {
                    double f = EvalFloat(*arg.args[next + d]);
                    if (!(f >= 0) || f >= static_cast<double>(arr->dims[d]))
                        Fail(arg.args[next + d]->loc,
                             "array index out of range 0.." + std::to_string(arr->dims[d] - 1));
                    flat = flat * arr->dims[d] + static_cast<std::int64_t>(f);
                }
                next += nIdx;
                cur = arr->elems[static_cast<std::size_t>(flat)];
                if (cur.kind == ValueKind::None) return Value::Float(0);
            }
            return Value::Float(1);
        }
        case Builtin::DimensionSize:
        case Builtin::Dimensions: {
            Value a = Eval(*e.args[0]);
            if (a.kind != ValueKind::Array)
                Fail(e.args[0]->loc, std::string("expected an array, got ") + KindName(a.kind));
            const ArrayValue& arr = *a.Arr();
            if (e.builtin == Builtin::Dimensions)
                return Value::Float(static_cast<double>(arr.dims.size()));
            int d = ToInt(call.F(1));
            if (d < 1 || d > static_cast<int>(arr.dims.size())) return Value::Float(0);
            return Value::Float(static_cast<double>(arr.dims[static_cast<std::size_t>(d - 1)]));
        }
        case Builtin::FileExists: {
            // As POV-Ray's: searched like an #include, and a file the scene may not read does
            // not exist for it (the answer must not reveal what lies outside).
            const std::string name = call.S(0);
            FileRead r = Files().Find(name, FolderOf(e.loc.file), 0);
            if (r.status == FileRead::Status::Refused)
                Warn(e.loc, "file_exists(\"" + name +
                                "\") is 0: " + FileReadMessage(r, "file", name, Files()));
            return Value::Float(
                r.status == FileRead::Status::Ok || r.status == FileRead::Status::TooLarge ? 1 : 0);
        }
        case Builtin::Trace:
        case Builtin::Inside:
        case Builtin::MinExtent:
        case Builtin::MaxExtent:
            return EvalSceneQuery(e);
        default:
            break;
    }
    Fail(e.loc, "internal error: a built-in of another family");
}

// Built-ins on constants and what the command line sets (clock, frame, image size).
Value Evaluator::EvalConstantBuiltin(const Expr& e) {
    switch (e.builtin) {
        case Builtin::Pi:
            return Value::Float(M_PI);
        case Builtin::True:
        case Builtin::On:
        case Builtin::Yes:
            return Value::Float(1);
        case Builtin::False:
        case Builtin::Off:
        case Builtin::No:
            return Value::Float(0);
        case Builtin::X: {
            double c[3] = {1, 0, 0};
            return Value::Vector(3, c);
        }
        case Builtin::Y: {
            double c[3] = {0, 1, 0};
            return Value::Vector(3, c);
        }
        case Builtin::Z: {
            double c[3] = {0, 0, 1};
            return Value::Vector(3, c);
        }
        case Builtin::T: {
            double c[4] = {0, 0, 0, 1};
            return Value::Vector(4, c);
        }
        case Builtin::U: {
            double c[2] = {1, 0};
            return Value::Vector(2, c);
        }
        case Builtin::V: {
            double c[2] = {0, 1};
            return Value::Vector(2, c);
        }
        case Builtin::Clock:
            return Value::Float(options_.clock);
        case Builtin::Now: {
            // POV-Ray's time: days (and their fraction) since 2000-01-01 00:00:00 UTC.
            const auto since = std::chrono::system_clock::now().time_since_epoch();
            const double seconds = std::chrono::duration<double>(since).count();
            return Value::Float((seconds - kEpoch2000) / 86400.0);
        }
        case Builtin::ClockDelta:
            return Value::Float(options_.clockDelta);
        case Builtin::ClockOn:
            return Value::Float(options_.finalFrame > options_.initialFrame ? 1 : 0);
        case Builtin::FrameNumber:
            return Value::Float(options_.frameNumber);
        case Builtin::InitialFrame:
            return Value::Float(options_.initialFrame);
        case Builtin::FinalFrame:
            return Value::Float(options_.finalFrame);
        case Builtin::InitialClock:
            return Value::Float(options_.initialClock);
        case Builtin::FinalClock:
            return Value::Float(options_.finalClock);
        case Builtin::ImageWidth:
            return Value::Float(options_.imageWidth);
        case Builtin::ImageHeight:
            return Value::Float(options_.imageHeight);
        case Builtin::Version:
            return Value::Float(languageVersion_);
        default:
            break;
    }
    Fail(e.loc, "internal error: a built-in of another family");
}

Value Evaluator::EvalBuiltin(const Expr& e) {
    const Builtin b = e.builtin;
    if (b <= Builtin::LastMath) return EvalMathBuiltin(e);
    if (b <= Builtin::LastNumber) return EvalArithmeticBuiltin(e);
    if (b <= Builtin::LastVector) return EvalVectorBuiltin(e);
    if (b <= Builtin::LastString) return EvalStringBuiltin(e);
    if (b <= Builtin::LastQuery) return EvalQueryBuiltin(e);
    return EvalConstantBuiltin(e);
}

}  // namespace nsc::lang
