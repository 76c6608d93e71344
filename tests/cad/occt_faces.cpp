#include "tests/cad/occt_faces.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <cmath>
#include <stdexcept>

namespace nsc::cad::test {

OcctFaces LoadFaces(const std::string& path) {
    Message::DefaultMessenger()->ChangePrinters().Clear();
    OcctFaces out;
    const std::string ext = path.substr(path.find_last_of('.') + 1);
    if (ext == "stp" || ext == "step" || ext == "STP" || ext == "STEP") {
        STEPControl_Reader r;
        if (r.ReadFile(path.c_str()) != IFSelect_RetDone) throw std::runtime_error("cannot read");
        r.TransferRoots();
        out.shape = r.OneShape();
    } else {
        IGESControl_Reader r;
        if (r.ReadFile(path.c_str()) != IFSelect_RetDone) throw std::runtime_error("cannot read");
        r.TransferRoots();
        out.shape = r.OneShape();
    }
    for (TopExp_Explorer e(out.shape, TopAbs_FACE); e.More(); e.Next()) {
        out.faces.push_back(TopoDS::Face(e.Current()));
        const TopoDS_Face face = TopoDS::Face(e.Current());
        const GeomAbs_SurfaceType type = BRepAdaptor_Surface(face, false).GetType();
        const bool spline = type == GeomAbs_BSplineSurface || type == GeomAbs_BezierSurface;
        if (spline) {
            out.nurbs.push_back(face);
        } else {
            BRepBuilderAPI_NurbsConvert conv(face, true);
            out.nurbs.push_back(TopoDS::Face(conv.ModifiedShape(face)));
        }
    }
    Bnd_Box box;
    BRepBndLib::Add(out.shape, box);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    out.diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
    return out;
}

}  // namespace nsc::cad::test
