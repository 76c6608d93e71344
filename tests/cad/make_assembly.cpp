// make_assembly ASSEMBLY.stp PLATE.stp PLATE.igs SHAPES.stp: writes small CAD files through
// OpenCASCADE, for the import's tests. ASSEMBLY: assemblies, placements, names and colours (a
// box part placed twice, once moved (that placement blue), once turned, and a red cylinder part
// whose side face is green, under one assembly). PLATE: one solid, a block with a round hole
// through it, whose faces include REVERSED ones (the hole's cylinder, the planes whose normals
// point against the solid's outside); PLATE.igs: the same plate in IGES, as trimmed surfaces
// (its hole a surface of revolution on IGES's periodic seam); SHAPES: a compound of solids with
// every analytic kind the import converts: a sphere (poles as degenerate edges), a torus
// (periodic both ways), a cone (an apex), a surface of revolution (an ellipse arc turned) and
// one of extrusion (an ellipse swept).
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <GC_MakeArcOfEllipse.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <TDF_Label.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Iterator.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax1.hxx>
#include <gp_Elips.hxx>
#include <gp_Trsf.hxx>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: make_assembly ASSEMBLY.stp PLATE.stp PLATE.igs SHAPES.stp\n");
        return 2;
    }
    Message::DefaultMessenger()->ChangePrinters().Clear();
    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    Handle(XCAFDoc_ColorTool) colors = XCAFDoc_DocumentTool::ColorTool(doc->Main());

    const TDF_Label box = shapes->AddShape(BRepPrimAPI_MakeBox(10, 20, 30).Shape(), false);
    TDataStd_Name::Set(box, "Block");
    const TDF_Label cylinder = shapes->AddShape(BRepPrimAPI_MakeCylinder(5, 40).Shape(), false);
    TDataStd_Name::Set(cylinder, "Pin");
    colors->SetColor(cylinder, Quantity_Color(1, 0, 0, Quantity_TOC_RGB), XCAFDoc_ColorSurf);
    // The pin's first face (its side) has a colour of its own.
    const TopoDS_Shape side = TopExp_Explorer(shapes->GetShape(cylinder), TopAbs_FACE).Current();
    const TDF_Label sideLabel = shapes->AddSubShape(cylinder, side);
    colors->SetColor(sideLabel, Quantity_Color(0, 1, 0, Quantity_TOC_RGB), XCAFDoc_ColorSurf);

    const TDF_Label assembly = shapes->NewShape();
    TDataStd_Name::Set(assembly, "Fixture");
    gp_Trsf moved, turned;
    moved.SetTranslation(gp_Vec(100, 0, 0));
    turned.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), M_PI / 2);
    shapes->AddComponent(assembly, box, TopLoc_Location());
    const TDF_Label movedBox = shapes->AddComponent(assembly, box, TopLoc_Location(moved));
    const Quantity_Color blue(0, 0, 1, Quantity_TOC_RGB);
    colors->SetColor(movedBox, blue, XCAFDoc_ColorSurf);
    shapes->AddComponent(assembly, cylinder, TopLoc_Location(turned));
    shapes->UpdateAssemblies();
    {
        TopoDS_Shape top = shapes->GetShape(assembly);
        TopoDS_Iterator it(top);
        it.Next();  // the second component: the moved box
        colors->SetInstanceColor(it.Value(), XCAFDoc_ColorSurf, blue);
    }

    STEPCAFControl_Writer writer;
    writer.SetColorMode(true);
    writer.SetNameMode(true);
    if (!writer.Transfer(doc, STEPControl_AsIs) || writer.Write(argv[1]) != IFSelect_RetDone) {
        std::fprintf(stderr, "make_assembly: cannot write %s\n", argv[1]);
        return 1;
    }

    const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 10).Shape();
    const TopoDS_Shape hole =
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 0, -1), gp_Dir(0, 0, 1)), 6, 12).Shape();
    BRepAlgoAPI_Cut plate(block, hole);
    STEPControl_Writer plain;
    if (!plate.IsDone() || plain.Transfer(plate.Shape(), STEPControl_AsIs) != IFSelect_RetDone ||
        plain.Write(argv[2]) != IFSelect_RetDone) {
        std::fprintf(stderr, "make_assembly: cannot write %s\n", argv[2]);
        return 1;
    }

    Handle(TDocStd_Document) igesDoc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", igesDoc);
    XCAFDoc_DocumentTool::ShapeTool(igesDoc->Main())->AddShape(plate.Shape(), false);
    // Faces mode: trimmed surfaces (entity 144), as most IGES files hold them.
    Interface_Static::SetIVal("write.iges.brep.mode", 0);
    IGESCAFControl_Writer iges;
    if (!iges.Transfer(igesDoc) || !iges.Write(argv[3])) {
        std::fprintf(stderr, "make_assembly: cannot write %s\n", argv[3]);
        return 1;
    }

    TopoDS_Compound shapesOut;
    BRep_Builder builder;
    builder.MakeCompound(shapesOut);
    builder.Add(shapesOut, BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 5).Shape());
    builder.Add(shapesOut,
                BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(20, 0, 0), gp_Dir(0, 1, 1)), 6, 2).Shape());
    builder.Add(shapesOut,
                BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 20, 0), gp_Dir(0, 0, 1)), 4, 0, 7).Shape());
    // An ellipse arc and its chord, turned half a turn about z: a surface of revolution.
    const gp_Elips arc(gp_Ax2(gp_Pnt(-20, 0, 0), gp_Dir(0, 1, 0)), 4, 2);
    Handle(Geom_TrimmedCurve) half = GC_MakeArcOfEllipse(arc, 0, M_PI, true).Value();
    BRepBuilderAPI_MakeWire profile(BRepBuilderAPI_MakeEdge(half).Edge(),
                                    BRepBuilderAPI_MakeEdge(half->EndPoint(), half->StartPoint()));
    const TopoDS_Face section = BRepBuilderAPI_MakeFace(profile.Wire(), true).Face();
    builder.Add(
        shapesOut,
        BRepPrimAPI_MakeRevol(section, gp_Ax1(gp_Pnt(-20, 0, 0), gp_Dir(0, 0, 1)), M_PI).Shape());
    // A whole ellipse swept along z: a surface of extrusion.
    const gp_Elips ring(gp_Ax2(gp_Pnt(0, -20, 0), gp_Dir(0, 0, 1)), 5, 3);
    const TopoDS_Wire outline =
        BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(ring).Edge()).Wire();
    builder.Add(shapesOut, BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(outline, true).Face(),
                                                 gp_Vec(0, 0, 6))
                               .Shape());
    STEPControl_Writer solids;
    if (solids.Transfer(shapesOut, STEPControl_AsIs) != IFSelect_RetDone ||
        solids.Write(argv[4]) != IFSelect_RetDone) {
        std::fprintf(stderr, "make_assembly: cannot write %s\n", argv[4]);
        return 1;
    }
    return 0;
}
