// A sphere inside a box: two regions sharing the sphere as an interface
// (a solid in a fluid).  gmsh -2 sphere_in_box.geo, then intact-mesh on the .msh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 2, 2};
Sphere(2) = {1, 1, 1, 0.5};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
sphere() = Surface In BoundingBox{0.4, 0.4, 0.4, 1.6, 1.6, 1.6};
walls() = Surface{:};
walls() -= sphere();
Physical Surface("box", 1) = walls();
Physical Surface("sphere", 2) = sphere();
Mesh.MeshSizeMax = 0.25;
