#include "renderer/cad/inc_writer.h"

#include <cstdio>
#include <map>

namespace nsc::cad {
namespace {

std::string Num(double v) {
    if (v == 0) return "0";  // also turns -0 into 0
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

void WriteList(std::string& out, const std::vector<double>& values) {
    for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + Num(values[i]);
}

std::string Color(const Rgb& c) {
    return "texture { pigment { rgb <" + Num(c[0]) + ", " + Num(c[1]) + ", " + Num(c[2]) + "> } }";
}

void WriteCurve(std::string& out, const TrimCurve& c, const std::string& indent) {
    out += indent + "nurbs_curve { order " + std::to_string(c.order) + " knots { ";
    WriteList(out, c.knots);
    out += " }\n" + indent + "  points {";
    for (const auto& p : c.points)
        out += " <" + Num(p[0]) + ", " + Num(p[1]) + ", " + Num(p[2]) + ">";
    out += " } }\n";
}

void WritePatch(std::string& out, const Patch& p, int face, double scale) {
    out += "  // face " + std::to_string(face) + ": " + p.kind +
           (p.reversed ? ", reversed (u mirrored)" : "") + "\n";
    out += "  nurbs_patch {\n    order <" + std::to_string(p.orderU) + ", " +
           std::to_string(p.orderV) + "> size <" + std::to_string(p.countU) + ", " +
           std::to_string(p.countV) + ">\n    u_knots { ";
    WriteList(out, p.knotsU);
    out += " }\n    v_knots { ";
    WriteList(out, p.knotsV);
    out += " }\n    points {\n";
    for (int j = 0; j < p.countV; ++j) {
        out += "     ";
        for (int i = 0; i < p.countU; ++i) {
            const auto& q = p.points[i + j * p.countU];
            out += " <" + Num(q[0] * scale) + ", " + Num(q[1] * scale) + ", " + Num(q[2] * scale) +
                   ", " + Num(q[3]) + ">";
        }
        out += "\n";
    }
    out += "    }\n";
    if (!p.loops.empty()) {
        out += "    trimmed_by {\n";
        for (const TrimLoop& loop : p.loops) {
            out += "      loop {\n";
            for (const TrimCurve& c : loop.curves) WriteCurve(out, c, "        ");
            out += "      }\n";
        }
        out += "    }\n";
    }
    if (p.color) out += "    " + Color(*p.color) + "\n";
    out += "  }\n";
}

std::string Matrix(const Placement& m, double scale) {
    // POV-Ray's matrix maps the row vector <x,y,z,1>: its columns are the rows of M.
    std::string s = "matrix <";
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) {
            const double v = m[r * 4 + c] * (c == 3 ? scale : 1);
            s += Num(v) + (c == 3 && r == 2 ? ">" : ", ");
        }
    return s;
}

bool IsIdentity(const Placement& m) {
    return m == kIdentity;
}

std::string InstanceLine(const Model& model, const Instance& i, double scale) {
    const std::string& name =
        i.part >= 0 ? model.parts[i.part].name : model.assemblies[i.assembly].name;
    return "  object { " + name +
           (IsIdentity(i.placement) ? "" : " " + Matrix(i.placement, scale)) +
           (i.color ? " " + Color(*i.color) : "") + " }\n";
}

}  // namespace

std::string WriteInc(const Model& model, const IncOptions& options) {
    int faces = 0, patches = 0, skipped = 0;
    std::map<std::string, int> kinds;
    for (const Part& p : model.parts) {
        faces += p.faceCount;
        patches += static_cast<int>(p.patches.size());
        skipped += static_cast<int>(p.skipped.size());
        for (const Patch& q : p.patches) ++kinds[q.kind];
    }
    std::string out;
    out += "// " + options.name + ": imported by nsc import from " + options.sourceFile + " (" +
           model.format + ")\n";
    out += "// Length unit: OpenCASCADE's millimetre";
    if (options.scale != 1) out += " times " + Num(options.scale) + " (--scale)";
    out += "; the file declares " + (model.fileUnit.empty() ? "no unit" : model.fileUnit) + ".\n";
    out += "// " + std::to_string(model.parts.size()) + " part(s), " + std::to_string(faces) +
           " face(s): " + std::to_string(patches) + " written as trimmed nurbs_patch (";
    bool first = true;
    for (const auto& [kind, n] : kinds) {
        out += (first ? "" : ", ") + std::to_string(n) + " " + kind;
        first = false;
    }
    out += "), " + std::to_string(skipped) + " not converted.\n";
    out += "// Use: #include \"this.inc\"  object { " + options.name + " texture { ... } }\n\n";

    // A single part placed as it is: the part itself is the top-level object.
    const bool single =
        model.roots.size() == 1 && model.roots[0].part >= 0 && IsIdentity(model.roots[0].placement);
    for (size_t k = 0; k < model.parts.size(); ++k) {
        const Part& part = model.parts[k];
        const std::string& name = single ? options.name : part.name;
        out += "// part " + (part.label.empty() ? "(unnamed)" : "'" + part.label + "'") + ": " +
               std::to_string(part.faceCount) + " faces\n";
        for (const Skipped& s : part.skipped)
            out += "// face " + std::to_string(s.face) + " not converted: " + s.reason + "\n";
        out += "#declare " + name + " = union {\n";
        size_t next = 0;
        int face = 0;
        for (const Patch& p : part.patches) {
            ++face;
            while (next < part.skipped.size() && part.skipped[next].face == face) ++face, ++next;
            WritePatch(out, p, face, options.scale);
        }
        if (part.color) out += "  " + Color(*part.color) + "\n";
        out += "}\n\n";
    }
    if (single) return out;
    for (const Assembly& a : model.assemblies) {
        out += "// assembly " + (a.label.empty() ? "(unnamed)" : "'" + a.label + "'") + "\n";
        out += "#declare " + a.name + " = union {\n";
        for (const Instance& i : a.children) out += InstanceLine(model, i, options.scale);
        out += "}\n\n";
    }
    out += "#declare " + options.name + " = union {\n";
    for (const Instance& i : model.roots) out += InstanceLine(model, i, options.scale);
    out += "}\n";
    return out;
}

}  // namespace nsc::cad
