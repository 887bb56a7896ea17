// A thin plate with four holes: thin features and curved walls.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 2, 0.1};
For i In {0:3}
  Cylinder(10 + i) = {0.5 + i, 1, -0.1, 0, 0, 0.3, 0.25};
EndFor
BooleanDifference{ Volume{1}; Delete; }{ Volume{10:13}; Delete; }
Physical Surface("plate", 1) = {Boundary{ Volume{1}; }};
Mesh.MeshSizeMax = 0.15;
