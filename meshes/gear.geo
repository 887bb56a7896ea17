// A spur gear of 16 teeth with a bore: many sharp edges and planar facets
// of exactly coplanar vertices (the CAD case of the boundary recovery).
SetFactory("OpenCASCADE");
n = 16; r = 1; h = 0.12; w = 0.3;
Cylinder(1) = {0, 0, 0, 0, 0, 0.3, r};
For i In {0:n-1}
  a = 2 * Pi * i / n;
  Box(10 + i) = {r - 0.05, -w / 2, 0, h + 0.05, w, 0.3};
  Rotate{{0, 0, 1}, {0, 0, 0}, a}{ Volume{10 + i}; }
EndFor
BooleanUnion{ Volume{1}; Delete; }{ Volume{10:10 + n - 1}; Delete; }
Cylinder(100) = {0, 0, -0.1, 0, 0, 0.5, 0.3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{100}; Delete; }
Physical Surface("gear", 1) = {Boundary{ Volume{:}; }};
Mesh.MeshSizeMax = 0.1;
