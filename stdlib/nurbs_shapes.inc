// nurbs_shapes.inc: exact rational NURBS primitives for nsc (POV-Ray 3.7 scene language).
//
//   NURBS_Sphere(Center, Radius)                     9 x 5 net, orders <3, 3>
//   NURBS_Torus(Major, Minor)                        9 x 9 net about +y, as POV-Ray's torus
//   NURBS_Cylinder(Base, Cap, Radius)                open tube, 9 x 2 net, orders <3, 2>
//   NURBS_Capped_Cylinder(Base, Cap, Radius)         union of the tube and two disks
//   NURBS_Cone(Base, BaseRadius, Cap, CapRadius)     open frustum, 9 x 2 net
//   NURBS_Disk(Center, Normal, Radius)               flat disk facing Normal, 9 x 2 net
//
// Each shape is a surface of revolution (The NURBS Book A8.1) of an exact profile, so a
// sphere is at its radius everywhere, up to rounding. u runs around the axis (+y for the
// sphere and torus), v along the profile; normals Su x Sv point outwards. Poles (sphere) and
// the disk centre are collapsed edges, which nsc's kernel handles. Use them as objects:
//   object { NURBS_Sphere(<0, 1, 0>, 1) pigment { rgb <1, 0.2, 0.1> } }
#ifndef (NURBS_Shapes_Inc_Temp)
#declare NURBS_Shapes_Inc_Temp = version;
#version 3.7;

#include "nurbs_builders.inc"

#macro NURBS_Sphere(Center, Radius)
  #local SP = array[5];
  #local K = 0;
  #while (K < 5)
    #local Q = NURBS_Semicircle_Points[K];
    #local SP[K] = <Radius * Q.x, Radius * Q.y, 0, Q.t>;
    #local K = K + 1;
  #end
  NURBS_Revolve_Axis(Center, <0, 1, 0>, <1, 0, 0>, 3, 5, NURBS_Semicircle_Knots, SP)
#end

#macro NURBS_Torus(Major, Minor)
  #local TP = array[9];
  #local K = 0;
  #while (K < 9)
    #local Q = NURBS_Circle_Points[K];
    #local TP[K] = <Major + Minor * Q.x, Minor * Q.y, 0, Q.t>;
    #local K = K + 1;
  #end
  NURBS_Revolve(3, 9, NURBS_Circle_Knots, TP)
#end

#macro NURBS_Cone(Base, BaseRadius, Cap, CapRadius)
  #local CA = Cap - Base;
  #local CH = vlength(CA);
  #if (CH <= 0)
    #error "NURBS_Cone: base and cap coincide"
  #end
  #local CP = array[2] {<BaseRadius, 0, 0, 1>, <CapRadius, CH, 0, 1>}
  NURBS_Revolve_Axis(Base, CA, NURBS_Perpendicular(CA), 2, 2, NURBS_Line_Knots, CP)
#end

#macro NURBS_Cylinder(Base, Cap, Radius)
  NURBS_Cone(Base, Radius, Cap, Radius)
#end

#macro NURBS_Disk(Center, Normal, Radius)
  #if (vlength(Normal) <= 0)
    #error "NURBS_Disk: the normal has zero length"
  #end
  // From the rim to the centre: with u turning from E1 towards A x E1 this faces +Normal.
  #local DP = array[2] {<Radius, 0, 0, 1>, <0, 0, 0, 1>}
  NURBS_Revolve_Axis(Center, Normal, NURBS_Perpendicular(Normal), 2, 2, NURBS_Line_Knots, DP)
#end

#macro NURBS_Capped_Cylinder(Base, Cap, Radius)
  union {
    NURBS_Cylinder(Base, Cap, Radius)
    NURBS_Disk(Base, Base - Cap, Radius)
    NURBS_Disk(Cap, Cap - Base, Radius)
  }
#end

#version NURBS_Shapes_Inc_Temp;
#end
