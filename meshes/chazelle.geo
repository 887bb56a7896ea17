// Chazelle's polyhedron, coarse: a block notched by parallel grooves from
// above and crossing grooves from below, so that the notches nearly meet
// inside.  It needs many interior points; surfaces meshed by Gmsh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
For i In {0:3}
  Box(10 + i) = {0.1 + 0.22 * i, -0.1, 0.52, 0.02, 1.2, 0.6};
  Box(20 + i) = {-0.1, 0.1 + 0.22 * i, -0.1, 1.2, 0.02, 0.58};
EndFor
BooleanDifference{ Volume{1}; Delete; }{ Volume{10:13, 20:23}; Delete; }
Physical Surface("block", 1) = {Boundary{ Volume{1}; }};
Mesh.MeshSizeMax = 0.2;
