// mesh2 { vertex_vectors { } normal_vectors { } uv_vectors { } texture_list { }
//         face_indices { } normal_indices { } uv_indices { } inside_vector V }: POV-Ray's
// indexed mesh, read into the corner-per-vertex scene::Mesh (three vertices per face, each
// with its normal and (u, v)), as the mesh builder lays out a mesh of triangles.
#include <cmath>
#include <string>
#include <vector>

#include "lang/build/builders.h"
#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

// One of mesh2's lists: its count, then its entries (each a value of the list's kind).
struct List {
    bool given = false;
    SourceLoc at;
    std::vector<Value> entries;  ///< after the count
};

List ReadList(Evaluator& ev, BlockReader& r, const std::string& name) {
    List l;
    l.given = true;
    l.at = r.HereLoc();
    const Value& v = r.NextValue(name + " { }");
    if (v.kind != ValueKind::Array) ev.Fail(l.at, "mesh2: " + name + " takes a block { N, ... }");
    const ArrayValue& arr = *std::get<std::shared_ptr<ArrayValue>>(v.ref);
    if (arr.elems.empty() || arr.elems[0].kind != ValueKind::Float)
        ev.Fail(l.at, "mesh2: " + name + " begins with the number of its entries");
    const double n = arr.elems[0].num[0];
    if (!(n >= 0 && n <= 1e8)) ev.Fail(l.at, "mesh2: " + name + ": the count is out of range");
    l.entries.assign(arr.elems.begin() + 1, arr.elems.end());
    return l;
}

glm::dvec3 VectorOf(Evaluator& ev, const List& l, const Value& v, const std::string& what) {
    if (!v.IsNumeric() || v.kind == ValueKind::Float)
        ev.Fail(l.at, "mesh2: " + what + " must be a vector");
    const glm::dvec3 p = ev.ToVec3(v, l.at);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        !(std::fabs(p.x) <= kMaxMagnitude && std::fabs(p.y) <= kMaxMagnitude &&
          std::fabs(p.z) <= kMaxMagnitude))
        ev.Fail(l.at, "mesh2: " + what + " is not finite or too large");
    return p;
}

struct Face {
    std::uint32_t v[3];
    int textures = 0;  ///< 0, 1 or 3 texture indices
    std::int32_t texture[3] = {-1, -1, -1};
};

// An index vector <a, b, c>: whole numbers within [0, size).
void ReadIndices(Evaluator& ev, const List& l, const Value& v, std::size_t size,
                 const std::string& list, std::size_t face, std::uint32_t* out) {
    const glm::dvec3 idx = VectorOf(ev, l, v, list + " entry " + std::to_string(face + 1));
    for (int k = 0; k < 3; ++k) {
        const double i = idx[k];
        if (!(i >= 0 && i < static_cast<double>(size)))
            ev.Fail(l.at, "mesh2: " + list + " entry " + std::to_string(face + 1) + ": index " +
                              Num(i) + " is out of range (" + std::to_string(size) + " entries)");
        out[k] = static_cast<std::uint32_t>(i);  // POV-Ray truncates
    }
}

}  // namespace

scene::Shape BuildMesh2(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    List vertexList, normalList, uvList, textureList, faceList, normalIndexList, uvIndexList;
    scene::Mesh m;
    for (;;) {
        if (r.AcceptKeyword("vertex_vectors")) {
            vertexList = ReadList(ev, r, "vertex_vectors");
        } else if (r.AcceptKeyword("normal_vectors")) {
            normalList = ReadList(ev, r, "normal_vectors");
        } else if (r.AcceptKeyword("uv_vectors")) {
            uvList = ReadList(ev, r, "uv_vectors");
        } else if (r.AcceptKeyword("texture_list")) {
            textureList = ReadList(ev, r, "texture_list");
        } else if (r.AcceptKeyword("face_indices")) {
            faceList = ReadList(ev, r, "face_indices");
        } else if (r.AcceptKeyword("normal_indices")) {
            normalIndexList = ReadList(ev, r, "normal_indices");
        } else if (r.AcceptKeyword("uv_indices")) {
            uvIndexList = ReadList(ev, r, "uv_indices");
        } else if (r.AcceptKeyword("inside_vector")) {
            m.insideVector =
                ReadCheckedPoint(ev, r, "the inside_vector", "mesh2: ", "the inside_vector");
            if (!(glm::length(m.insideVector) > 0))
                ev.Fail(loc, "mesh2: the inside_vector must not be zero");
            m.hasInsideVector = true;
        } else if (!SkipIgnored(ev, r, {"hierarchy"})) {
            break;
        }
    }
    if (!vertexList.given) ev.Fail(loc, "mesh2: vertex_vectors { } is required");
    if (!faceList.given) ev.Fail(loc, "mesh2: face_indices { } is required");
    std::vector<glm::dvec3> vertices, normals;
    std::vector<glm::dvec2> uvs;
    for (std::size_t i = 0; i < vertexList.entries.size(); ++i)
        vertices.push_back(
            VectorOf(ev, vertexList, vertexList.entries[i], "vertex " + std::to_string(i + 1)));
    for (std::size_t i = 0; i < normalList.entries.size(); ++i) {
        // POV-Ray blends the normals made unit (a mesh2 with longer ones shades as with
        // unit ones: parity scene 964).
        const glm::dvec3 n =
            VectorOf(ev, normalList, normalList.entries[i], "normal " + std::to_string(i + 1));
        const double len = glm::length(n);
        normals.push_back(len > 0 ? n / len : n);
    }
    for (std::size_t i = 0; i < uvList.entries.size(); ++i) {
        const Value& v = uvList.entries[i];
        if (!v.IsNumeric())
            ev.Fail(uvList.at,
                    "mesh2: uv vector " + std::to_string(i + 1) + " must be a 2-D vector");
        uvs.push_back(v.n == 1 ? glm::dvec2(v.num[0]) : glm::dvec2(v.num[0], v.num[1]));
    }
    for (std::size_t i = 0; i < textureList.entries.size(); ++i) {
        const Value& v = textureList.entries[i];
        if (v.kind != ValueKind::Texture)
            ev.Fail(textureList.at, "mesh2: texture_list entry " + std::to_string(i + 1) +
                                        " must be a texture { }");
        m.textures.push_back(*std::get<std::shared_ptr<const scene::Texture>>(v.ref));
    }
    // face_indices: <a, b, c> each, then one texture index or three (one per corner).
    std::vector<Face> faces;
    const std::vector<Value>& fe = faceList.entries;
    for (std::size_t i = 0; i < fe.size();) {
        Face f;
        ReadIndices(ev, faceList, fe[i], vertices.size(), "face_indices", faces.size(), f.v);
        ++i;
        while (i < fe.size() && fe[i].kind == ValueKind::Float && f.textures < 3) {
            const double t = fe[i].num[0];
            if (!(t >= 0 && t < static_cast<double>(m.textures.size())))
                ev.Fail(faceList.at, "mesh2: face " + std::to_string(faces.size() + 1) +
                                         ": texture index " + Num(t) + " is out of range (" +
                                         std::to_string(m.textures.size()) + " textures)");
            f.texture[f.textures++] = static_cast<std::int32_t>(t);
            ++i;
        }
        if (f.textures == 2)
            ev.Fail(faceList.at, "mesh2: face " + std::to_string(faces.size() + 1) +
                                     " has two texture indices; one or three are expected");
        faces.push_back(f);
    }
    if (faces.empty()) ev.Fail(loc, "mesh2: needs at least one face");
    // normal_indices and uv_indices default to the face's own indices.
    auto cornerIndices = [&](const List& indexList, std::size_t size, const std::string& name,
                             std::vector<std::uint32_t>& out) {
        if (!indexList.given) {
            for (const Face& f : faces)
                for (int k = 0; k < 3; ++k) {
                    if (f.v[k] >= size)
                        ev.Fail(loc, "mesh2: without " + name + ", the face indices index the " +
                                         (name == "normal_indices" ? "normals" : "uv vectors") +
                                         ", and " + std::to_string(f.v[k]) + " is out of range");
                    out.push_back(f.v[k]);
                }
            return;
        }
        if (indexList.entries.size() != faces.size())
            ev.Fail(indexList.at, "mesh2: " + name + " has " +
                                      std::to_string(indexList.entries.size()) +
                                      " entries; one per face (" + std::to_string(faces.size()) +
                                      ") is expected");
        for (std::size_t i = 0; i < faces.size(); ++i) {
            std::uint32_t idx[3];
            ReadIndices(ev, indexList, indexList.entries[i], size, name, i, idx);
            out.insert(out.end(), idx, idx + 3);
        }
    };
    std::vector<std::uint32_t> normalIdx, uvIdx;
    if (!normals.empty())
        cornerIndices(normalIndexList, normals.size(), "normal_indices", normalIdx);
    if (!uvs.empty()) cornerIndices(uvIndexList, uvs.size(), "uv_indices", uvIdx);
    bool mixed = false;  // a face with three texture indices that differ
    std::vector<std::int32_t> cornerTextures;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        for (int k = 0; k < 3; ++k) {
            m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size()));
            m.vertices.push_back(vertices[faces[f].v[k]]);
            if (!normals.empty()) m.normals.push_back(normals[normalIdx[3 * f + k]]);
            if (!uvs.empty()) m.uvs.push_back(uvs[uvIdx[3 * f + k]]);
        }
        const Face& face = faces[f];
        if (face.textures == 3 &&
            (face.texture[0] != face.texture[1] || face.texture[0] != face.texture[2]))
            mixed = true;
        if (!m.textures.empty()) m.faceTextures.push_back(face.texture[0]);
        for (int k = 0; k < 3; ++k)
            cornerTextures.push_back(face.textures == 3 ? face.texture[k] : face.texture[0]);
    }
    if (mixed) m.cornerTextures = std::move(cornerTextures);
    return m;
}

}  // namespace nsc::lang
