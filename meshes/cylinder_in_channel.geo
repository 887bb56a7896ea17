// The classic flow-past-a-cylinder channel (Schäfer–Turek 3D benchmark
// proportions, coarse): the cylinder is a hole, the channel one region.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2.5, 0.41, 0.41};
Cylinder(2) = {0.5, 0.2, 0, 0, 0, 0.41, 0.05};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Surface("walls", 1) = {Boundary{ Volume{1}; }};
Mesh.MeshSizeMax = 0.06;
Mesh.MeshSizeMin = 0.01;
