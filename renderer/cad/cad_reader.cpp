#include "renderer/cad/cad_reader.h"

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>

#include "renderer/cad/face_patch.h"

namespace nsc::cad {
namespace {

std::string Lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::string LabelName(const TDF_Label& label) {
    Handle(TDataStd_Name) name;
    if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
    return TCollection_AsciiString(name->Get()).ToCString();
}

Placement ToPlacement(const TopLoc_Location& location) {
    const gp_Trsf t = location.Transformation();
    Placement p{};
    for (int r = 1; r <= 3; ++r)
        for (int c = 1; c <= 4; ++c) p[(r - 1) * 4 + (c - 1)] = t.Value(r, c);
    return p;
}

// An identifier from the file's name of a part: letters, digits and '_', not starting with a
// digit, unique among those already given.
std::string Identifier(const std::string& base, const std::string& label,
                       std::set<std::string>* taken) {
    std::string id;
    for (unsigned char c : label) id += std::isalnum(c) ? static_cast<char>(c) : '_';
    id = base + "_" + (id.empty() ? "part" : id);
    std::string unique = id;
    for (int n = 2; taken->count(unique); ++n) unique = id + "_" + std::to_string(n);
    taken->insert(unique);
    return unique;
}

class Builder {
  public:
    Builder(Model* model, std::string base, bool colors,
            const std::function<void(const std::string&)>& warn, Handle(XCAFDoc_ShapeTool) shapes,
            Handle(XCAFDoc_ColorTool) colorTool)
        : model_(model),
          base_(std::move(base)),
          colors_(colors),
          warn_(warn),
          shapes_(std::move(shapes)),
          colorTool_(std::move(colorTool)) {
        taken_.insert(base_);
    }

    // The instance that places the label's shape: a part, or an assembly of instances.
    Instance Visit(const TDF_Label& label) {
        Instance instance;
        if (shapes_->IsAssembly(label)) {
            instance.assembly = VisitAssembly(label);
        } else {
            instance.part = VisitPart(label);
        }
        return instance;
    }

  private:
    std::optional<Rgb> ColorOf(const TDF_Label& label) {
        Quantity_Color c;
        if (!colors_) return std::nullopt;
        if (colorTool_->GetColor(label, XCAFDoc_ColorSurf, c) ||
            colorTool_->GetColor(label, XCAFDoc_ColorGen, c))
            return Rgb{c.Red(), c.Green(), c.Blue()};  // linear RGB, as POV-Ray's rgb
        return std::nullopt;
    }

    int VisitAssembly(const TDF_Label& label) {
        TDF_LabelSequence components;
        shapes_->GetComponents(label, components);
        Assembly a;
        a.label = LabelName(label);
        for (int i = 1; i <= components.Length(); ++i) {
            TDF_Label referred;
            if (!shapes_->GetReferredShape(components(i), referred)) continue;
            Instance child = Visit(referred);
            child.placement = ToPlacement(shapes_->GetLocation(components(i)));
            child.color = ColorOf(components(i));
            a.children.push_back(child);
        }
        a.name = Identifier(base_, a.label.empty() ? "assembly" : a.label, &taken_);
        model_->assemblies.push_back(std::move(a));
        return static_cast<int>(model_->assemblies.size()) - 1;
    }

    int VisitPart(const TDF_Label& label) {
        TCollection_AsciiString entry;
        TDF_Tool::Entry(label, entry);
        if (auto it = parts_.find(entry.ToCString()); it != parts_.end()) return it->second;
        Part part;
        part.label = LabelName(label);
        part.name = Identifier(base_, part.label, &taken_);
        part.color = ColorOf(label);
        const TopoDS_Shape shape = shapes_->GetShape(label);
        for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
            const TopoDS_Face face = TopoDS::Face(e.Current());
            const int index = ++part.faceCount;
            const std::string where = "part '" + part.name + "' face " + std::to_string(index);
            const std::string kind = SurfaceKind(face);
            FaceConversion fc;
            try {
                // B-spline and Bezier faces are taken as they are: the conversion would only
                // re-project their pcurves, which it sometimes does badly (a 0.08 gap on a
                // face of NIST_MBE_PMI_2). The others need its pcurves, re-parameterised for
                // their new rational surfaces; each is converted alone (the whole part's
                // conversion took 4 s of NIST_MBE_PMI_2's 7, mostly on B-spline faces).
                TopoDS_Face modified = face;
                if (kind != "B-spline" && kind != "Bezier") {
                    BRepBuilderAPI_NurbsConvert nurbs(face, /*Copy=*/true);
                    if (!nurbs.IsDone()) throw Standard_Failure("the conversion to NURBS failed");
                    // ModifiedShape answers FORWARD: the face keeps its orientation in the part.
                    modified = TopoDS::Face(nurbs.ModifiedShape(face));
                    modified.Orientation(face.Orientation());
                }
                fc = ConvertFace(modified);
            } catch (const Standard_Failure& f) {
                fc.error = std::string("OpenCASCADE failed: ") + f.GetMessageString();
            }
            for (const std::string& w : fc.warnings) warn_(where + " (" + kind + "): " + w);
            if (!fc.patch) {
                part.skipped.push_back({index, kind + ": " + fc.error});
                warn_(where + " (" + kind + ") not converted: " + fc.error);
                continue;
            }
            if (!ConvertsExactly(face))
                warn_(where + ": an " + kind + " surface, approximated by a B-spline");
            fc.patch->kind = kind;
            Quantity_Color c;
            if (colors_ && colorTool_->GetColor(face, XCAFDoc_ColorSurf, c))
                fc.patch->color = Rgb{c.Red(), c.Green(), c.Blue()};
            part.patches.push_back(std::move(*fc.patch));
        }
        if (part.faceCount == 0) warn_("part '" + part.name + "' has no faces");
        model_->parts.push_back(std::move(part));
        return parts_[entry.ToCString()] = static_cast<int>(model_->parts.size()) - 1;
    }

    Model* model_;
    std::string base_;
    bool colors_;
    const std::function<void(const std::string&)>& warn_;
    Handle(XCAFDoc_ShapeTool) shapes_;
    Handle(XCAFDoc_ColorTool) colorTool_;
    std::map<std::string, int> parts_;  // by label entry ("0:1:1:2")
    std::set<std::string> taken_;
};

}  // namespace

Model ReadModel(const std::string& path, const std::string& baseName, bool colors,
                const std::function<void(const std::string&)>& warn) {
    // The readers print their progress to stdout: the command's output is the .inc alone.
    Message::DefaultMessenger()->ChangePrinters().Clear();
    if (!std::ifstream(path)) throw ReadError{"cannot read '" + path + "'", false};
    const std::string ext = Lower(path.substr(path.find_last_of('.') + 1));
    Model model;
    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    try {
        if (ext == "step" || ext == "stp") {
            model.format = "STEP";
            STEPCAFControl_Reader reader;
            reader.SetColorMode(colors);
            reader.SetNameMode(true);
            if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
                throw ReadError{"'" + path + "' is not a readable STEP file"};
            TColStd_SequenceOfAsciiString lengths, angles, solids;
            reader.ChangeReader().FileUnits(lengths, angles, solids);
            if (lengths.Length() > 0) model.fileUnit = lengths(1).ToCString();
            if (!reader.Transfer(doc))
                throw ReadError{"'" + path + "': OpenCASCADE transferred no shape from it"};
        } else if (ext == "iges" || ext == "igs") {
            model.format = "IGES";
            IGESCAFControl_Reader reader;
            reader.SetColorMode(colors);
            reader.SetNameMode(true);
            if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
                throw ReadError{"'" + path + "' is not a readable IGES file"};
            Handle(IGESData_IGESModel) iges = reader.IGESModel();
            if (!iges.IsNull() && !iges->GlobalSection().UnitName().IsNull())
                model.fileUnit = Lower(iges->GlobalSection().UnitName()->ToCString());
            if (!reader.Transfer(doc))
                throw ReadError{"'" + path + "': OpenCASCADE transferred no shape from it"};
        } else {
            throw ReadError{"'" + path + "': not a STEP (.step, .stp) or IGES (.iges, .igs) file",
                            true};
        }
    } catch (const Standard_Failure& f) {
        throw ReadError{"'" + path + "': OpenCASCADE failed to read it: " + f.GetMessageString()};
    }
    Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    Handle(XCAFDoc_ColorTool) colorTool = XCAFDoc_DocumentTool::ColorTool(doc->Main());
    TDF_LabelSequence free;
    shapes->GetFreeShapes(free);
    Builder builder(&model, baseName, colors, warn, shapes, colorTool);
    for (int i = 1; i <= free.Length(); ++i) model.roots.push_back(builder.Visit(free(i)));
    int faces = 0;
    for (const Part& p : model.parts) faces += p.faceCount;
    if (faces == 0) throw ReadError{"'" + path + "' holds no faces"};
    return model;
}

}  // namespace nsc::cad
