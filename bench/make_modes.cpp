// make_modes: issue 15's failure modes 1-5 (beyond the paper) as B-rep parts
// built with OCCT and written as STEP, so that `cadseg tessellate` meshes them
// with a mesher's triangles and labels them exactly (bench/modes.sh). Each
// part is refused unless BRepCheck_Analyzer finds it valid and it is one
// solid of positive volume; its B-rep face count is written beside it
// (NAME.faces) for modes.sh to compare with the ground truth.
// usage: make_modes OUTDIR   (writes OUTDIR/modeK_NAME.step and .faces)
#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRepOffsetAPI_MakePipeShell.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Line.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Message.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <fstream>
#include <functional>
#include <iostream>

#include "modes/profile.h"

using modes::Profile;
using modes::rad;

namespace {

TopoDS_Shape extrude(const TopoDS_Shape& s, double h) { return BRepPrimAPI_MakePrism(s, gp_Vec(0, 0, h)).Shape(); }
TopoDS_Shape revolve(const TopoDS_Face& f) { return BRepPrimAPI_MakeRevol(f, gp::OZ(), 2 * M_PI).Shape(); }
TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Cut(a, b).Shape(); }
// A vertical through-hole of radius r at (x, y), for parts within z in [-50, 50].
TopoDS_Shape hole(double x, double y, double r) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, -50), gp::DZ()), r, 100).Shape();
}

// The edges of s for which keep(curve) holds, each once.
template <class Keep>
std::vector<TopoDS_Edge> edges(const TopoDS_Shape& s, Keep keep) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(s, TopAbs_EDGE, map);
  std::vector<TopoDS_Edge> out;
  for (int i = 1; i <= map.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(map(i));
    if (keep(BRepAdaptor_Curve(e))) out.push_back(e);
  }
  return out;
}
bool near(double a, double b) { return std::abs(a - b) < 1e-6; }

// Mode 1: a slotted link plate 3 mm thick whose round ends are chains of 18
// flats at 10 degrees (a polyline outline, each span its own plane wall).
TopoDS_Shape polylinePlate() {
  Profile p(modes::planeXY(), 0, -40, 0);
  p.lineTo(80, -40);
  for (int k = 1; k <= 18; ++k) p.lineTo(80 + 40 * std::cos(rad(-90 + 10 * k)), 40 * std::sin(rad(-90 + 10 * k)));
  p.lineTo(0, 40);
  for (int k = 1; k < 18; ++k) p.lineTo(40 * std::cos(rad(90 + 10 * k)), 40 * std::sin(rad(90 + 10 * k)));
  p.close();
  return cut(cut(extrude(p.face(), 3), hole(0, 0, 10)), hole(80, 0, 10));
}

// Mode 1: a scalloped flange 3 mm thick, its outline 24 arcs of radius 30
// through points 15 degrees apart on a circle of radius 50, meeting at
// ~10 degree kinks; a bore of radius 12.
TopoDS_Shape scallopPlate() {
  const double chord = 2 * 50 * std::sin(rad(7.5)), delta = std::asin(chord / 60) * 180 / M_PI;
  Profile p(modes::planeXY(), 50, 0, 97.5 - delta);
  for (int k = 0; k < 24; ++k) {
    if (k > 0) p.turn(15 - 2 * delta);
    p.arc(30, 2 * delta);
  }
  return cut(extrude(p.face(), 3), hole(0, 0, 12));
}

// Mode 2: a cover 120 x 80 whose top is one large B-spline face (a gentle
// saddle and dome), planar sides and bottom, two holes through the top.
TopoDS_Shape bsplineCover() {
  TColgp_Array2OfPnt grid(1, 11, 1, 9);
  for (int i = 1; i <= 11; ++i)
    for (int j = 1; j <= 9; ++j) {
      const double x = -10 + 14.0 * (i - 1), y = -10 + 12.5 * (j - 1);
      const double z = 25 + 6 * std::sin(M_PI * x / 120) * std::sin(M_PI * y / 80) + 3 * std::cos(M_PI * (x + y) / 90);
      grid.SetValue(i, j, gp_Pnt(x, y, z));
    }
  GeomAPI_PointsToBSplineSurface fit(grid, 3, 8, GeomAbs_C2, 1e-3);
  const TopoDS_Face top = BRepBuilderAPI_MakeFace(fit.Surface(), 1e-6).Face();
  const TopoDS_Shape body = extrude(top, -60);
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(120, 80, 60)).Shape();
  return cut(cut(BRepAlgoAPI_Common(body, box).Shape(), hole(30, 40, 8)), hole(90, 40, 8));
}

// Mode 2: an M16 x 2 stud, 8 turns of a modelled thread (a truncated 60
// degree profile swept along a helix at a fixed binormal) fused to its core
// and cut flat at both ends.
TopoDS_Shape threadedStud() {
  const double pitch = 2, major = 8, minor = 6.8, inner = 6.6, crest = pitch / 8, turns = 8;
  const double half = crest / 2 + (major - inner) * std::tan(rad(30));
  Profile tooth(modes::planeXZ(), inner, -half, 0);
  tooth.lineTo(major, -crest / 2);
  tooth.lineTo(major, crest / 2);
  tooth.lineTo(inner, half);
  tooth.close();
  auto cyl = new Geom_CylindricalSurface(gp_Ax3(gp::XOY()), inner);
  const gp_Dir2d d(2 * M_PI, pitch);
  TopoDS_Edge helix =
      BRepBuilderAPI_MakeEdge(new Geom2d_Line(gp_Pnt2d(0, 0), d), cyl, 0, turns * std::hypot(2 * M_PI, pitch)).Edge();
  BRepLib::BuildCurves3d(helix);
  BRepOffsetAPI_MakePipeShell sweep(BRepBuilderAPI_MakeWire(helix).Wire());
  sweep.SetMode(gp_Dir(0, 0, 1));
  sweep.Add(tooth.wire());
  sweep.Build();
  if (!sweep.IsDone() || !sweep.MakeSolid()) throw std::runtime_error("thread sweep failed");
  const double len = turns * pitch;
  const TopoDS_Shape core = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -2), gp::DZ()), minor, len + 4).Shape();
  const TopoDS_Shape fused = BRepAlgoAPI_Fuse(core, sweep.Shape()).Shape();
  const TopoDS_Shape trim = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 1), gp::DZ()), major + 1, len - 2).Shape();
  return BRepAlgoAPI_Common(fused, trim).Shape();
}

// Mode 3: a turned hub: outer cylinder - fillet torus - near-flat cone (85
// degree half-angle) - concave torus - 30 degree cone - torus - boss
// cylinder - torus - top plane, all tangent; bore of radius 8.
TopoDS_Shape hub() {
  Profile p(modes::planeXZ(), 8, 0, 0);
  p.lineTo(45, 0);
  p.lineTo(45, 6);
  p.arc(4, 85);    // heading 175: the cone's generator is 5 degrees off radial
  p.line(18);
  p.arc(6, -55);   // heading 120
  p.line(8);
  p.arc(3, -30);   // heading 90: the boss
  p.line(5);
  p.arc(2, 90);    // heading 180: the top
  p.lineTo(8, p.v());
  p.close();
  return revolve(p.face());
}

// Mode 3: a turned knob: an ogee of two tori (convex then concave), a near
// flat cone of 88 degrees, a concave and a convex torus and a top cone of 82
// degrees meeting the bore (radius 5).
TopoDS_Shape knob() {
  Profile p(modes::planeXZ(), 5, 0, 0);
  p.lineTo(30, 0);
  p.lineTo(30, 4);
  p.arc(10, 40);   // heading 130
  p.arc(12, -40);  // heading 90: torus - torus
  p.line(3);
  p.arc(3, 88);    // heading 178: an 88 degree cone
  p.line(5);
  p.arc(3, -60);   // heading 118
  p.arc(3, 54);    // heading 172: an 82 degree cone down to the bore
  p.lineTo(5, p.v() + (p.u() - 5) * std::tan(rad(8)));
  p.close();
  return revolve(p.face());
}

// Mode 4: a turned file handle whose body is one revolved B-spline, tangent
// at both ends to small rolls (tori of radius 4 and 3 turning 20 degrees:
// one row of the mesh) that lead into a collar and a neck cylinder.
TopoDS_Shape handle() {
  Profile p(modes::planeXZ(), 4, 0, 0);
  p.lineTo(14, 0);
  p.lineTo(14, 3);  // the collar
  p.arc(4, -20);    // heading 70
  p.spline({{17, 12}, {19, 30}, {16, 48}}, {11.5, 60}, 110);
  p.arc(3, -20);    // heading 90: the neck
  p.line(5);
  p.arc(2, 90);     // heading 180
  p.lineTo(4, p.v());
  p.close();
  return revolve(p.face());
}

// Mode 4: a lever 8 mm thick whose curved flank is one extruded B-spline,
// tangent to small corner fillets (cylinders of radius 2); a pivot hole.
TopoDS_Shape lever() {
  Profile p(modes::planeXY(), 0, 0, 0);
  p.line(70);
  p.arc(2, 90);    // heading 90
  p.line(12);
  p.arc(2, 70);    // heading 160
  p.spline({{45, 26}, {25, 24}}, {8, 30}, 150);
  p.arc(2, 60);    // heading 210
  p.lineTo(0, 22);
  p.close();
  return cut(extrude(p.face(), 8), hole(60, 8, 4));
}

// Mode 5: a stepped block (extruded profile) with fillets of radius 3 on the
// convex step edges beside lands 6, 4.5 and 3.5 wide (flat for 3, 1.5 and 0.5
// beside the fillet), and a top of three planes 0.1 degree apart.
TopoDS_Shape steppedBlock() {
  const double t = std::tan(rad(0.1));
  Profile p(modes::planeXZ(), 0, 0, 0);
  p.lineTo(120, 0);
  p.lineTo(120, 30);
  std::vector<std::pair<double, double>> convex = {{120, 30}};
  double x = 120, z = 30;
  for (double land : {12.0, 6.0, 4.5, 3.5}) {  // the top land has a fillet at both ends
    x -= land;
    p.lineTo(x, z);
    convex.emplace_back(x, z);
    z -= 4;
    p.lineTo(x, z);
  }
  p.lineTo(70, z);
  p.lineTo(40, z + 30 * t);
  p.lineTo(0, z + 30 * t);
  p.close();
  const TopoDS_Shape block = BRepPrimAPI_MakePrism(p.face(), gp_Vec(0, 60, 0)).Shape();
  BRepFilletAPI_MakeFillet fillet(block);
  for (const TopoDS_Edge& e : edges(block, [&](const BRepAdaptor_Curve& c) {
         const gp_Pnt m = c.Value(0.5 * (c.FirstParameter() + c.LastParameter()));
         if (c.GetType() != GeomAbs_Line || std::abs(c.Line().Direction().Y()) < 0.999) return false;
         for (auto [cx, cz] : convex)
           if (near(m.X(), cx) && near(m.Z(), cz)) return true;
         return false;
       }))
    fillet.Add(3, e);
  return fillet.Shape();
}

// Mode 5: a cam plate 2 mm thick: a large circular flank (radius 60)
// chamfered 0.4 x 45 degrees at both faces, a B-spline lobe (one row of long
// quads) meeting it at a kink, and a bore of radius 20 chamfered 0.4 on top.
TopoDS_Shape camPlate() {
  Profile p(modes::planeXY(), 60 * std::cos(rad(-100)), 60 * std::sin(rad(-100)), -10);
  p.arc(60, 200);  // to the point at +100 degrees, heading 190
  p.turn(20);
  p.spline({{-40, 50}, {-85, 0}, {-40, -50}}, {60 * std::cos(rad(-100)), 60 * std::sin(rad(-100))}, -30);
  const double h = 2;
  const TopoDS_Shape plate = cut(extrude(p.face(), h), hole(0, 0, 20));
  BRepFilletAPI_MakeChamfer chamfer(plate);
  for (const TopoDS_Edge& e : edges(plate, [&](const BRepAdaptor_Curve& c) {
         if (c.GetType() != GeomAbs_Circle) return false;
         const double r = c.Circle().Radius(), zc = c.Circle().Location().Z();
         return near(r, 60) || (near(r, 20) && near(zc, h));
       }))
    chamfer.Add(0.4, e);
  return chamfer.Shape();
}

// Refuses a shape that is not one valid solid; else writes NAME.step and
// NAME.faces (its B-rep face count) into dir.
bool writePart(const std::string& dir, const std::string& name, const TopoDS_Shape& s) {
  TopTools_IndexedMapOfShape solids, faces;
  TopExp::MapShapes(s, TopAbs_SOLID, solids);
  TopExp::MapShapes(s, TopAbs_FACE, faces);
  GProp_GProps props;
  BRepGProp::VolumeProperties(s, props);
  std::string why;
  if (!BRepCheck_Analyzer(s).IsValid()) why = "BRepCheck_Analyzer finds the shape invalid";
  else if (solids.Extent() != 1) why = std::to_string(solids.Extent()) + " solids, not one";
  else if (!(props.Mass() > 0)) why = "volume " + std::to_string(props.Mass()) + " is not positive";
  if (!why.empty()) {
    std::cerr << "make_modes: " << name << " refused: " << why << "\n";
    return false;
  }
  STEPControl_Writer w;
  const std::string path = dir + "/" + name + ".step";
  if (w.Transfer(s, STEPControl_AsIs) != IFSelect_RetDone || w.Write(path.c_str()) != IFSelect_RetDone) {
    std::cerr << "make_modes: " << name << ": cannot write " << path << "\n";
    return false;
  }
  std::ofstream(dir + "/" + name + ".faces") << faces.Extent() << "\n";
  std::cout << name << ": " << faces.Extent() << " faces, volume " << props.Mass() << "\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_modes OUTDIR   (writes OUTDIR/modeK_NAME.step and NAME.faces)\n";
    return 2;
  }
  const std::vector<std::pair<std::string, std::function<TopoDS_Shape()>>> parts = {
      {"mode1_polyline_plate", polylinePlate}, {"mode1_scallop_plate", scallopPlate},
      {"mode2_bspline_cover", bsplineCover},   {"mode2_threaded_stud", threadedStud},
      {"mode3_hub", hub},                      {"mode3_knob", knob},
      {"mode4_handle", handle},                {"mode4_lever", lever},
      {"mode5_stepped_block", steppedBlock},   {"mode5_cam_plate", camPlate},
  };
  // The STEP writer's progress banners would bury the one line per part.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  int failed = 0;
  for (const auto& [name, make] : parts) {
    try {
      failed += !writePart(argv[1], name, make());
    } catch (const Standard_Failure& e) {
      std::cerr << "make_modes: " << name << ": OCCT failed: " << e.GetMessageString() << "\n";
      ++failed;
    } catch (const std::exception& e) {
      std::cerr << "make_modes: " << name << ": " << e.what() << "\n";
      ++failed;
    }
  }
  return failed ? 1 : 0;
}
