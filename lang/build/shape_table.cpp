// The shapes the language builds: their builders, the keyword table, boxes and dump fields.
#include "lang/build/shape_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "lang/build/geometry_limits.h"
#include "lang/build/text_font.h"

namespace nsc::lang {

namespace {

// ---- builders: a shape's parameters, in POV-Ray's order ----

scene::Shape BuildSphere(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Sphere s;
    s.center = ReadCheckedPoint(ev, r, "the sphere centre", "sphere: ", "the centre");
    s.radius = ReadCheckedFloat(ev, r, "the sphere radius", "sphere: the radius");
    return s;
}

scene::Shape BuildBox(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Box b;
    b.corner1 = ReadCheckedPoint(ev, r, "the first box corner", "box: ", "the first corner");
    b.corner2 = ReadCheckedPoint(ev, r, "the second box corner", "box: ", "the second corner");
    return b;
}

scene::Shape BuildPlane(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Plane p;
    SourceLoc at = r.HereLoc();
    glm::dvec3 n = r.NextVec3("the plane normal");
    CheckPoint(ev, at, "plane: ", "the normal", n);  // its length is a sum of squares
    double len = glm::length(n);
    if (len < 1e-10) ev.Fail(at, "plane: degenerate (zero-length) normal");
    p.normal = n / len;
    p.distance = ReadCheckedFloat(ev, r, "the plane distance", "plane: the distance");
    return p;
}

scene::Shape BuildCylinder(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Cylinder c;
    c.base = ReadCheckedPoint(ev, r, "the cylinder base point", "cylinder: ", "the base point");
    c.cap = ReadCheckedPoint(ev, r, "the cylinder cap point", "cylinder: ", "the cap point");
    c.radius = ReadCheckedFloat(ev, r, "the cylinder radius", "cylinder: the radius");
    if (glm::length(c.cap - c.base) < 1e-10)
        ev.Fail(loc, "cylinder: base and cap are the same point");
    c.open = r.AcceptKeyword("open");
    return c;
}

scene::Shape BuildCone(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Cone c;
    c.base = ReadCheckedPoint(ev, r, "the cone base point", "cone: ", "the base point");
    c.baseRadius = ReadCheckedFloat(ev, r, "the cone base radius", "cone: the base radius");
    c.cap = ReadCheckedPoint(ev, r, "the cone cap point", "cone: ", "the cap point");
    c.capRadius = ReadCheckedFloat(ev, r, "the cone cap radius", "cone: the cap radius");
    if (glm::length(c.cap - c.base) < 1e-10) ev.Fail(loc, "cone: base and cap are the same point");
    c.open = r.AcceptKeyword("open");
    return c;
}

scene::Shape BuildTorus(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Torus t;
    t.major = ReadCheckedFloat(ev, r, "the torus major radius", "torus: the major radius");
    t.minor = ReadCheckedFloat(ev, r, "the torus minor radius", "torus: the minor radius");
    r.AcceptKeyword("sturm");
    return t;
}

scene::Shape BuildTriangle(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Triangle t;
    for (int i = 0; i < 3; ++i) {
        SourceLoc at = r.HereLoc();
        t.p[i] = r.NextVec3("triangle corner " + std::to_string(i + 1));
        CheckPoint(ev, at, "triangle: ", "corner", t.p[i], static_cast<std::size_t>(i + 1));
    }
    return t;
}

scene::Shape BuildSmoothTriangle(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::SmoothTriangle t;
    for (int i = 0; i < 3; ++i) {
        SourceLoc at = r.HereLoc();
        t.p[i] = r.NextVec3("smooth_triangle corner " + std::to_string(i + 1));
        CheckPoint(ev, at, "smooth_triangle: ", "corner", t.p[i], static_cast<std::size_t>(i + 1));
        at = r.HereLoc();
        t.n[i] = r.NextVec3("smooth_triangle normal " + std::to_string(i + 1));
        CheckPoint(ev, at, "smooth_triangle: ", "normal", t.n[i], static_cast<std::size_t>(i + 1));
    }
    return t;
}

scene::Shape BuildMesh(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Mesh m;
    bool smooth = false;
    std::vector<glm::dvec3> normals;
    std::vector<std::int32_t> faceTextures;  // the triangles' own textures (-1: none)
    while (r.PeekValue(ValueKind::Object)) {
        SourceLoc at = r.HereLoc();
        const ObjNode& tri = r.Next().value.Obj();
        glm::dvec3 p[3], n[3];
        if (auto* inner = std::get_if<scene::Mesh>(&tri.obj.shape)) {
            // `mesh { M ... }` with a declared mesh M (the mesh_camera demos): its triangles.
            const bool innerSmooth = inner->normals.size() == inner->vertices.size();
            const glm::dmat3 normalFrom =
                glm::transpose(glm::inverse(glm::dmat3(tri.obj.worldFromObject)));
            for (std::size_t k = 0; k + 2 < inner->indices.size(); k += 3) {
                glm::dvec3 q[3], qn[3];
                bool valid = true;
                for (int i = 0; i < 3; ++i) {
                    const std::uint32_t index = inner->indices[k + i];
                    valid = valid && index < inner->vertices.size();
                    if (!valid) break;
                    q[i] = glm::dvec3(tri.obj.worldFromObject *
                                      glm::dvec4(inner->vertices[index], 1.0));
                    if (innerSmooth) qn[i] = normalFrom * inner->normals[index];
                }
                if (!valid) continue;
                if (!innerSmooth) {  // flat: the face's normal at its three corners
                    const glm::dvec3 fn = glm::cross(q[1] - q[0], q[2] - q[0]);
                    const double l = glm::length(fn);
                    qn[0] = qn[1] = qn[2] = l > 0 ? fn / l : glm::dvec3(0, 1, 0);
                }
                for (int i = 0; i < 3; ++i) {
                    m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size()));
                    m.vertices.push_back(q[i]);
                    normals.push_back(qn[i]);
                }
            }
            smooth = smooth || innerSmooth;
            faceTextures.resize(m.indices.size() / 3, -1);
            --ev.objectCount_;
            continue;
        }
        // A triangle's own transforms (which nsc allows inside a mesh) move its corners and
        // turn its normals as they would the lone triangle's.
        const glm::dmat4& worldFromTri = tri.obj.worldFromObject;
        if (auto* t = std::get_if<scene::Triangle>(&tri.obj.shape)) {
            for (int i = 0; i < 3; ++i) p[i] = glm::dvec3(worldFromTri * glm::dvec4(t->p[i], 1.0));
            glm::dvec3 fn = glm::cross(p[1] - p[0], p[2] - p[0]);
            double l = glm::length(fn);
            for (int i = 0; i < 3; ++i) n[i] = l > 0 ? fn / l : glm::dvec3(0, 1, 0);
        } else if (auto* s = std::get_if<scene::SmoothTriangle>(&tri.obj.shape)) {
            const glm::dmat3 normalFrom = glm::transpose(glm::inverse(glm::dmat3(worldFromTri)));
            for (int i = 0; i < 3; ++i) {
                p[i] = glm::dvec3(worldFromTri * glm::dvec4(s->p[i], 1.0));
                // POV-Ray's mesh blends its normals made unit (parity scene 967).
                const glm::dvec3 turned = normalFrom * s->n[i];
                const double l = glm::length(turned);
                n[i] = l > 0 && std::isfinite(l) ? turned / l : glm::dvec3(0.0);
            }
            smooth = true;
        } else {
            ev.Fail(at, "mesh: only triangle and smooth_triangle are allowed inside a mesh");
        }
        for (int i = 0; i < 3; ++i) {
            m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size()));
            m.vertices.push_back(p[i]);
            normals.push_back(n[i]);
        }
        // A triangle's own texture (POV-Ray's per-triangle textures), in the mesh's space.
        faceTextures.push_back(-1);
        if (tri.textured) {
            faceTextures.back() = static_cast<std::int32_t>(m.textures.size());
            m.textures.push_back(tri.obj.texture);
        }
        --ev.objectCount_;
    }
    if (m.vertices.empty()) ev.Fail(loc, "mesh: needs at least one triangle");
    if (smooth) m.normals = std::move(normals);
    if (!m.textures.empty()) m.faceTextures = std::move(faceTextures);
    if (r.AcceptKeyword("inside_vector")) {
        const SourceLoc at = r.HereLoc();
        m.insideVector =
            ReadCheckedPoint(ev, r, "the inside_vector", "mesh: ", "the inside_vector");
        if (!(glm::length(m.insideVector) > 0))
            ev.Fail(at, "mesh: the inside_vector must not be zero");
        m.hasInsideVector = true;
    }
    SkipIgnored(ev, r, {"hierarchy"});
    return m;  // moved: C++20 moves a returned local into the variant
}
scene::Shape BuildQuadric(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Quadric q;
    q.square = ReadCheckedPoint(ev, r, "the quadric's <A, B, C> (x^2, y^2, z^2)",
                                "quadric: ", "<A, B, C>");
    q.mixed =
        ReadCheckedPoint(ev, r, "the quadric's <D, E, F> (xy, xz, yz)", "quadric: ", "<D, E, F>");
    q.linear =
        ReadCheckedPoint(ev, r, "the quadric's <G, H, I> (x, y, z)", "quadric: ", "<G, H, I>");
    q.constant = ReadCheckedFloat(ev, r, "the quadric's constant J", "quadric: the constant J");
    return q;
}

// text { ttf FONT STRING THICKNESS, OFFSET }: the font is found as an #include file is (and
// may lie in the system's font folders).
scene::Shape BuildText(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    // POV-Ray's built-in fonts, `internal N`: the four fonts povray-includes installs.
    static constexpr const char* kInternalFonts[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf",
                                                     "crystal.ttf"};
    std::string internalFont;
    SourceLoc internalAt{};
    if (r.PeekKeyword("internal")) {
        internalAt = r.Next().loc;
        const double n = r.NextFloat("the internal font number");
        if (!(n >= 0 && n < 4))
            ev.Fail(internalAt,
                    "text: internal fonts are 0 (povlogo), 1 (timrom), 2 (cyrvetic) "
                    "and 3 (crystal), got " +
                        Num(n));
        internalFont = kInternalFonts[static_cast<int>(n)];
    } else if (!r.AcceptKeyword("ttf")) {
        ev.Fail(r.HereLoc(), "text: expected ttf \"FONT.ttf\" or internal N first");
    }
    auto readString = [&](const char* field) {
        const SourceLoc at = r.HereLoc();
        const Value& v = r.NextValue(field);
        if (v.kind != ValueKind::String)
            ev.Fail(at,
                    std::string("text: ") + field + " must be a string, got " + KindName(v.kind));
        return std::make_pair(v.Str(), at);
    };
    const auto [name, nameAt] = internalFont.empty() ? readString("the font file name")
                                                     : std::make_pair(internalFont, internalAt);
    const auto [string, stringAt] = readString("the text string");
    const double thickness = ReadCheckedFloat(ev, r, "the text thickness", "text: the thickness");
    glm::dvec3 offset(0);
    if (r.PeekNumeric())
        offset = ReadCheckedPoint(ev, r, "the text offset", "text: ", "the offset");
    FileRead font = ev.Files().FindFont(name, ev.FolderOf(nameAt.file), ev.MaxFileBytes());
    // As POV-Ray: a name not found is tried with ".ttf" appended ("cyrvetic").
    if (font.status == FileRead::Status::NotFound)
        if (FileRead withType =
                ev.Files().FindFont(name + ".ttf", ev.FolderOf(nameAt.file), ev.MaxFileBytes());
            withType.status != FileRead::Status::NotFound)
            font = std::move(withType);
    if (font.status != FileRead::Status::Ok)
        ev.Fail(nameAt, "text: " + FileReadMessage(font, "font file", name, ev.Files()));
    scene::Text text;
    std::string error;
    const std::vector<std::uint32_t> codes = TextCodes(string);
    // Each character gets its laid-out outline (and the renderer its crossings): some 13 KB a
    // glyph measured on timrom's W, so a huge string is a located error, not an exhausted machine.
    ev.CheckMemory(stringAt,
                   "the outlines of a text of " + std::to_string(codes.size()) + " characters",
                   codes.size() * 16384);
    if (!LayOutText(font.text, codes, thickness, offset, text, error))
        ev.Fail(nameAt, "text: font file \"" + font.path + "\": " + error);
    (void)loc;
    return text;
}

scene::Shape BuildLathe(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    using Spline = scene::Lathe::Spline;
    static constexpr struct {
        const char* keyword;
        Spline spline;
        int fewest;
        const char* fewestText;
    } kSplines[] = {{"linear_spline", Spline::Linear, 2, "two"},
                    {"quadratic_spline", Spline::Quadratic, 3, "three"},
                    {"cubic_spline", Spline::Cubic, 4, "four"},
                    {"bezier_spline", Spline::Bezier, 4, "four"}};
    scene::Lathe l;
    const char* name = "linear_spline";
    int fewest = 2;
    const char* fewestText = "two";
    for (bool more = true; more;) {  // POV-Ray takes the last spline keyword given
        more = false;
        for (const auto& s : kSplines)
            if (r.AcceptKeyword(s.keyword)) {
                l.spline = s.spline;
                name = s.keyword;
                fewest = s.fewest;
                fewestText = s.fewestText;
                more = true;
            }
    }
    SourceLoc at;
    const int n = ReadPointCount(ev, r, "lathe", at);
    if (l.spline == Spline::Bezier ? (n < 4 || n % 4 != 0) : n < fewest)
        ev.Fail(at, l.spline == Spline::Bezier
                        ? "lathe: a bezier_spline needs four points per segment, got " +
                              std::to_string(n)
                        : std::string("lathe: a ") + name + " needs at least " + fewestText +
                              " points, got " + std::to_string(n));
    l.points = ReadPoints2(ev, r, loc, "lathe", n, [&](int i, glm::dvec2 p, SourceLoc pointAt) {
        // POV-Ray 3.7 rejects a negative radius except at the two ends.
        if (i > 0 && i < n - 1 && p.x < 0)
            ev.Fail(pointAt, "lathe: point " + std::to_string(i + 1) + " has a negative radius " +
                                 Num(p.x) + " (only the first and last point may)");
    });
    ReadOpenSturm(r, nullptr, &l.sturm);
    return l;
}

// superellipsoid { <e, n> }: POV-Ray divides by both, so they must not be 0; negative ones
// turn the shape inside out to nothing sensible, and are refused too.
scene::Shape BuildSuperellipsoid(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Superellipsoid s;
    const SourceLoc at = r.HereLoc();
    const glm::dvec2 en = r.NextVec2("the superellipsoid's <e, n>");
    if (!(en.x > 0 && en.y > 0 && en.x <= 1e6 && en.y <= 1e6))
        ev.Fail(at, "superellipsoid: e and n must be positive (and at most 1e6), got <" +
                        Num(en.x) + ", " + Num(en.y) + ">");
    s.e = en.x;
    s.n = en.y;
    return s;
}

// ---- object-space boxes (one overload per scene shape) ----

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()},
        hi{-std::numeric_limits<double>::infinity()};
    void Add(glm::dvec3 p, double r = 0) {
        lo = glm::min(lo, p - glm::dvec3(std::fabs(r)));
        hi = glm::max(hi, p + glm::dvec3(std::fabs(r)));
    }
};

struct BoxOf {
    Box operator()(const scene::Sphere& s) const { return Around(s.center, s.radius); }
    Box operator()(const scene::Box& s) const { return Around(s.corner1, 0, s.corner2, 0); }
    // Unbounded: where the plane passes nearest the origin of its object space.
    Box operator()(const scene::Plane& s) const { return Around(s.normal * s.distance, 0); }
    Box operator()(const scene::Cylinder& s) const {
        return Around(s.base, s.radius, s.cap, s.radius);
    }
    Box operator()(const scene::Cone& s) const {
        return Around(s.base, s.baseRadius, s.cap, s.capRadius);
    }
    Box operator()(const scene::Torus& s) const {
        return Around(glm::dvec3(0), std::fabs(s.major) + std::fabs(s.minor));
    }
    // Unbounded, and no one point stands for where it reaches: only the transform is checked.
    Box operator()(const scene::Quadric&) const { return Box{}; }
    // The points' box turned about the axis (the limits' check: splines stay near their points).
    Box operator()(const scene::Lathe& s) const {
        Box b;
        for (const glm::dvec2& p : s.points) {
            b.Add(glm::dvec3(p.x, p.y, p.x));
            b.Add(glm::dvec3(-p.x, p.y, -p.x));
        }
        return b;
    }
    Box operator()(const scene::Triangle& s) const { return Points(s.p, 3); }
    Box operator()(const scene::SmoothTriangle& s) const { return Points(s.p, 3); }
    Box operator()(const scene::Mesh& s) const {
        return Points(s.vertices.data(), s.vertices.size());
    }
    Box operator()(const scene::NurbsPatch& s) const {
        Box b;
        for (const glm::dvec4& p : s.points) b.Add(glm::dvec3(p));
        return b;
    }
    Box operator()(const scene::Text& s) const {
        Box b;
        for (const scene::Text::Glyph& g : s.glyphs) {
            b.Add(glm::dvec3(g.boxMin, 0));
            b.Add(glm::dvec3(g.boxMax, s.thickness));
        }
        return b;
    }
    Box operator()(const scene::Csg&) const { return Box{}; }
    // Unbounded as the quadric: only the transform is checked.
    Box operator()(const scene::Poly&) const { return Box{}; }
    Box operator()(const scene::Superellipsoid&) const {
        return Around(glm::dvec3(-1.0001), 0, glm::dvec3(1.0001), 0);
    }
    Box operator()(const scene::HeightField&) const {
        return Around(glm::dvec3(0.0), 0, glm::dvec3(1.0), 0);
    }
    // The components' spheres of influence (a cylinder's from end to end), in the blob's space.
    Box operator()(const scene::Blob& s) const {
        Box b;
        for (const scene::Blob::Component& c : s.components) {
            const double r = std::fabs(c.radius);
            const bool cylinder = c.kind == scene::Blob::Component::Kind::Cylinder;
            for (int corner = 0; corner < 16; ++corner) {
                const glm::dvec3 end = cylinder && (corner & 8) ? c.apex : c.center;
                const glm::dvec3 q = end + glm::dvec3((corner & 1) ? r : -r, (corner & 2) ? r : -r,
                                                      (corner & 4) ? r : -r);
                b.Add(glm::dvec3(c.blobFromComponent * glm::dvec4(q, 1.0)));
            }
        }
        return b;
    }
    // POV-Ray's bounding sphere: radius 2 at most (quaternion), 4 (hypercomplex).
    Box operator()(const scene::JuliaFractal& s) const {
        return Around(glm::dvec3(0), s.algebra == scene::JuliaFractal::Algebra::Quaternion ? 2 : 4);
    }
    Box operator()(const scene::Prism& s) const {
        // The points' rectangle swept over the heights (for the conic sweep scaled by them).
        Box b;
        for (const glm::dvec2& p : s.points)
            for (const double h : {s.height1, s.height2}) {
                const double scale = s.sweep == scene::Prism::Sweep::Conic ? h : 1.0;
                b.Add(glm::dvec3(p.x * scale, h, p.y * scale));
            }
        return b;
    }
    Box operator()(const scene::Disc& s) const { return Around(s.center, s.radius); }
    Box operator()(const scene::Polygon& s) const {
        Box b;
        for (const glm::dvec2& p : s.points) b.Add(s.origin + p.x * s.axisU + p.y * s.axisV);
        return b;
    }
    Box operator()(const scene::Sor& s) const {
        Box b;
        for (const glm::dvec2& p : s.points) {
            b.Add(glm::dvec3(p.x, p.y, p.x));
            b.Add(glm::dvec3(-p.x, p.y, -p.x));
        }
        return b;
    }
    Box operator()(const scene::Ovus& s) const {
        const double w = std::max(s.bottomRadius, s.topRadius);
        return Around(glm::dvec3(-w, -s.bottomRadius, -w), 0,
                      glm::dvec3(w, s.bottomRadius + s.topRadius, w), 0);
    }
    Box operator()(const scene::Lemon& s) const {
        const double m = std::max({s.baseRadius, s.apexRadius, s.innerRadius});
        return Around(s.base, m, s.apex, m);
    }
    Box operator()(const scene::SphereSweep& s) const {
        // The spheres' box; b_spline and cubic_spline centres stay near their control points
        // (within the radii's largest, twice, for the cubic's overshoot).
        double r = 0;
        for (const glm::dvec4& p : s.spheres) r = std::max(r, std::fabs(p.w));
        Box b;
        for (const glm::dvec4& p : s.spheres) b.Add(glm::dvec3(p), 2 * r);
        return b;
    }
    Box operator()(const scene::Isosurface& s) const { return Of(s.container); }
    Box operator()(const scene::Parametric& s) const { return Of(s.container); }
    static Box Of(const scene::ContainedBy& c) {
        if (c.kind == scene::ContainedBy::Kind::Sphere) return Around(c.center, c.radius);
        return Around(c.corner1, 0, c.corner2, 0);
    }

    static Box Around(glm::dvec3 a, double ra, glm::dvec3 b, double rb) {
        Box box;
        box.Add(a, ra);
        box.Add(b, rb);
        return box;
    }
    static Box Around(glm::dvec3 a, double ra) { return Around(a, ra, a, ra); }
    static Box Points(const glm::dvec3* p, std::size_t n) {
        Box box;
        for (std::size_t i = 0; i < n; ++i) box.Add(p[i]);
        return box;
    }
};

// ---- keywords and dump fields (one overload per scene shape) ----

struct Describe {
    std::string_view& keyword;
    std::vector<ShapeField>* fields;  // null: the keyword only

    void operator()(const scene::Sphere& s) const {
        Is("sphere", {{"center", s.center}, {"radius", s.radius}});
    }
    void operator()(const scene::Box& s) const {
        Is("box", {{"corner1", s.corner1}, {"corner2", s.corner2}});
    }
    void operator()(const scene::Plane& s) const {
        Is("plane", {{"normal", s.normal}, {"distance", s.distance}});
    }
    void operator()(const scene::Cylinder& s) const {
        Is("cylinder", {{"base", s.base}, {"cap", s.cap}, {"radius", s.radius}, {"open", s.open}});
    }
    void operator()(const scene::Cone& s) const {
        Is("cone", {{"base", s.base},
                    {"base_radius", s.baseRadius},
                    {"cap", s.cap},
                    {"cap_radius", s.capRadius},
                    {"open", s.open}});
    }
    void operator()(const scene::Torus& s) const {
        Is("torus", {{"major", s.major}, {"minor", s.minor}});
    }
    void operator()(const scene::Quadric& s) const {
        Is("quadric", {{"square", s.square},
                       {"mixed", s.mixed},
                       {"linear", s.linear},
                       {"constant", s.constant}});
    }
    void operator()(const scene::Lathe& s) const {
        using Spline = scene::Lathe::Spline;
        const std::size_t degree = s.spline == Spline::Linear      ? 1
                                   : s.spline == Spline::Quadratic ? 2
                                                                   : 3;
        Is("lathe", {{"points", s.points.size()},
                     {"spline_degree", degree},
                     {"bezier", s.spline == Spline::Bezier},
                     {"sturm", s.sturm}});
    }
    void operator()(const scene::Triangle& s) const {
        Is("triangle", {{"p0", s.p[0]}, {"p1", s.p[1]}, {"p2", s.p[2]}});
    }
    void operator()(const scene::SmoothTriangle& s) const {
        Is("smooth_triangle", {{"p0", s.p[0]},
                               {"n0", s.n[0]},
                               {"p1", s.p[1]},
                               {"n1", s.n[1]},
                               {"p2", s.p[2]},
                               {"n2", s.n[2]}});
    }
    void operator()(const scene::Mesh& s) const {
        Is("mesh", {{"triangles", s.indices.size() / 3},
                    {"vertices", s.vertices.size()},
                    {"smooth", !s.normals.empty()}});
    }
    void operator()(const scene::NurbsPatch& s) const {
        Is("nurbs_patch", {{"order", glm::dvec2(s.orderU, s.orderV)},
                           {"size", glm::dvec2(s.countU, s.countV)},
                           {"u_knots", &s.knotsU},
                           {"v_knots", &s.knotsV},
                           {"u_range", s.uRange},
                           {"v_range", s.vRange},
                           {"points", &s.points}});
        if (s.trimLoops.empty() || !fields) return;
        std::size_t curves = 0;
        for (const scene::NurbsPatch::TrimLoop& l : s.trimLoops) curves += l.curves.size();
        fields->push_back({"trim_loops", s.trimLoops.size()});
        fields->push_back({"trim_curves", curves});
    }
    void operator()(const scene::Text& s) const {
        std::size_t segments = 0;
        for (const scene::Text::Glyph& g : s.glyphs) segments += g.segments.size();
        Is("text",
           {{"glyphs", s.glyphs.size()}, {"segments", segments}, {"thickness", s.thickness}});
    }
    void operator()(const scene::Csg& s) const {
        static constexpr const char* kOps[] = {"union", "merge", "intersection", "difference"};
        Is(kOps[static_cast<int>(s.op)], {{"children", s.children.size()}});
    }

    void operator()(const scene::Poly& s) const {
        Is("poly", {{"order", static_cast<std::size_t>(s.order)},
                    {"coefficients", &s.coefficients},
                    {"sturm", s.sturm}});
    }

    void operator()(const scene::Superellipsoid& s) const {
        Is("superellipsoid", {{"e", s.e}, {"n", s.n}});
    }
    void operator()(const scene::HeightField& s) const {
        Is("height_field", {{"image", s.image != nullptr},
                            {"size", glm::dvec2(s.width, s.depth)},
                            {"water_level", s.waterLevel},
                            {"smooth", s.smooth}});
    }
    void operator()(const scene::Blob& s) const {
        std::size_t cylinders = 0;
        for (const scene::Blob::Component& c : s.components)
            if (c.kind == scene::Blob::Component::Kind::Cylinder) ++cylinders;
        Is("blob", {{"threshold", s.threshold},
                    {"components", s.components.size()},
                    {"cylinders", cylinders},
                    {"sturm", s.sturm}});
    }
    void operator()(const scene::JuliaFractal& s) const {
        Is("julia_fractal",
           {{"parameter", glm::dvec3(s.c)},
            {"parameter_t", s.c.w},
            {"hypercomplex", s.algebra == scene::JuliaFractal::Algebra::Hypercomplex},
            {"function", static_cast<std::size_t>(s.function)},
            {"max_iteration", static_cast<std::size_t>(s.maxIteration)},
            {"precision", s.precision},
            {"slice", glm::dvec3(s.slice)},
            {"slice_t", s.slice.w},
            {"distance", s.distance}});
    }
    void operator()(const scene::Prism& s) const {
        Is("prism", {{"points", s.points.size()},
                     {"segments", s.segments.size()},
                     {"spline_degree",
                      static_cast<std::size_t>(s.spline == scene::SplineKind::Linear      ? 1
                                               : s.spline == scene::SplineKind::Quadratic ? 2
                                                                                          : 3)},
                     {"bezier", s.spline == scene::SplineKind::Bezier},
                     {"conic", s.sweep == scene::Prism::Sweep::Conic},
                     {"heights", glm::dvec2(s.height1, s.height2)},
                     {"open", s.open},
                     {"sturm", s.sturm}});
    }
    void operator()(const scene::Disc& s) const {
        Is("disc", {{"center", s.center},
                    {"normal", s.normal},
                    {"radius", s.radius},
                    {"hole_radius", s.holeRadius}});
    }
    void operator()(const scene::Polygon& s) const {
        Is("polygon", {{"points", s.points.size()}, {"normal", glm::cross(s.axisU, s.axisV)}});
    }
    void operator()(const scene::Sor& s) const {
        Is("sor", {{"points", s.points.size()}, {"open", s.open}, {"sturm", s.sturm}});
    }
    void operator()(const scene::Isosurface& s) const {
        const scene::ContainedBy& c = s.container;
        Is("isosurface", {{"sphere", c.kind == scene::ContainedBy::Kind::Sphere},
                          {"corner1", c.corner1},
                          {"corner2", c.corner2},
                          {"center", c.center},
                          {"radius", c.radius},
                          {"threshold", s.threshold},
                          {"accuracy", s.accuracy},
                          {"max_gradient", s.maxGradient},
                          {"evaluate", s.evaluate},
                          {"open", s.open},
                          {"max_trace", static_cast<std::size_t>(s.maxTrace)}});
    }

    void operator()(const scene::Parametric& s) const {
        const scene::ContainedBy& c = s.container;
        Is("parametric", {{"uv_min", s.uvMin},
                          {"uv_max", s.uvMax},
                          {"sphere", c.kind == scene::ContainedBy::Kind::Sphere},
                          {"corner1", c.corner1},
                          {"corner2", c.corner2},
                          {"center", c.center},
                          {"radius", c.radius},
                          {"accuracy", s.accuracy},
                          {"max_gradient", s.maxGradient},
                          {"precompute", static_cast<std::size_t>(s.precomputeDepth)}});
    }

    void operator()(const scene::Ovus& s) const {
        Is("ovus", {{"bottom_radius", s.bottomRadius}, {"top_radius", s.topRadius}});
    }
    void operator()(const scene::Lemon& s) const {
        Is("lemon", {{"base", s.base},
                     {"base_radius", s.baseRadius},
                     {"apex", s.apex},
                     {"apex_radius", s.apexRadius},
                     {"inner_radius", s.innerRadius},
                     {"open", s.open}});
    }

    void operator()(const scene::SphereSweep& s) const {
        using Spline = scene::SphereSweep::Spline;
        Is("sphere_sweep", {{"b_spline", s.spline == Spline::BSpline},
                            {"cubic_spline", s.spline == Spline::Cubic},
                            {"spheres", s.spheres.size()},
                            {"tolerance", s.tolerance}});
    }

    void Is(std::string_view name, std::initializer_list<ShapeField> list) const {
        keyword = name;
        if (fields) fields->assign(list.begin(), list.end());
    }
};

// ---- the table ----

constexpr ShapeKind kShapeKinds[] = {
    {"sphere", BuildSphere},
    {"box", BuildBox},
    {"plane", BuildPlane},
    {"cylinder", BuildCylinder},
    {"cone", BuildCone},
    {"torus", BuildTorus},
    {"quadric", BuildQuadric},
    {"lathe", BuildLathe},
    {"triangle", BuildTriangle},
    {"smooth_triangle", BuildSmoothTriangle},
    {"mesh", BuildMesh},
    {"bicubic_patch", BuildBicubic},
    {"nurbs_patch", BuildNurbs},
    {"text", BuildText},
    {"poly", BuildPoly},
    {"cubic", BuildCubic},
    {"superellipsoid", BuildSuperellipsoid},
    {"height_field", BuildHeightField},
    {"quartic", BuildQuartic},
    {"blob", BuildBlob},
    {"julia_fractal", BuildJuliaFractal},
    {"prism", BuildPrism},
    {"sor", BuildSor},
    {"disc", BuildDisc},
    {"polygon", BuildPolygon},
    {"isosurface", BuildIsosurface},
    {"parametric", BuildParametric},
    {"ovus", BuildOvus},
    {"lemon", BuildLemon},
    {"sphere_sweep", BuildSphereSweep},
    {"mesh2", BuildMesh2},
};

// POV-Ray 3.7's shapes that nsc does not build yet.
constexpr std::array<std::string_view, 0> kUnsupportedShapes{};

}  // namespace

int ReadPointCount(Evaluator& ev, BlockReader& r, std::string_view shape, SourceLoc& at) {
    at = r.HereLoc();
    const double count = r.NextFloat("the number of " + std::string(shape) + " points");
    if (!(std::fabs(count) <= 1e6))
        ev.Fail(at, std::string(shape) + ": the number of points is too large");
    return static_cast<int>(count);  // POV-Ray truncates it
}

std::vector<glm::dvec2> ReadPoints2(Evaluator& ev, BlockReader& r, SourceLoc loc,
                                    std::string_view shape, int n,
                                    const std::function<void(int, glm::dvec2, SourceLoc)>& check) {
    const std::string prefix = std::string(shape) + ": ";
    std::vector<glm::dvec2> points;
    for (int i = 0; i < n; ++i) {
        const SourceLoc at = r.HereLoc();
        if (r.AtEnd() || !r.PeekNumeric())
            ev.Fail(r.AtEnd() ? loc : at,
                    prefix + "expected " + std::to_string(n) + " points, got " + std::to_string(i));
        const glm::dvec2 p = r.NextVec2(std::string(shape) + " point " + std::to_string(i + 1));
        CheckPoint(ev, at, prefix, "point", glm::dvec3(p, 0.0), static_cast<std::size_t>(i + 1));
        if (check) check(i, p, at);
        points.push_back(p);
    }
    return points;
}

void ReadOpenSturm(BlockReader& r, bool* open, bool* sturm) {
    for (bool more = true; more;) {
        more = false;
        if (open && r.AcceptKeyword("open")) *open = more = true;
        if (r.AcceptKeyword("sturm")) *sturm = more = true;
    }
}

std::span<const ShapeKind> ShapeKinds() {
    return kShapeKinds;
}

const ShapeKind* FindShapeKind(std::string_view keyword) {
    for (const ShapeKind& k : kShapeKinds)
        if (k.keyword == keyword) return &k;
    return nullptr;
}

bool ShapeReadsFunctions(std::string_view keyword) {
    return keyword == "isosurface" || keyword == "parametric";
}

bool IsUnsupportedShape(std::string_view keyword) {
    return std::find(std::begin(kUnsupportedShapes), std::end(kUnsupportedShapes), keyword) !=
           std::end(kUnsupportedShapes);
}

bool ObjectBoxOf(const scene::Shape& shape, glm::dvec3& lo, glm::dvec3& hi) {
    const Box box = std::visit(BoxOf{}, shape);
    lo = box.lo;
    hi = box.hi;
    return lo.x <= hi.x;
}

std::string_view ShapeKeyword(const scene::Shape& shape) {
    std::string_view keyword;
    std::visit(Describe{keyword, nullptr}, shape);
    return keyword;
}

std::vector<ShapeField> ShapeFields(const scene::Shape& shape) {
    std::string_view keyword;
    std::vector<ShapeField> fields;
    std::visit(Describe{keyword, &fields}, shape);
    return fields;
}

}  // namespace nsc::lang
