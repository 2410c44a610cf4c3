#pragma once
// Small meshes written by the geometry tests, one per file format assimp is asked to read.

#include <Eigen/Core>
#include <sstream>
#include <string>

namespace bench_mpi::test {

// The unit cube [0,1]^3 as 12 triangles (OBJ).
inline const char* const kCubeObj = R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
)";

// The unit tetrahedron: the origin and the three unit points (ASCII STL).
inline const char* const kTetrahedronStl = R"(solid tetrahedron
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tetrahedron
)";

// The square [0,2]^2 at z = 0 as one quad, which Triangulate splits, and a triangle reaching
// y = 3 (ASCII PLY).
inline const char* const kSquarePly = R"(ply
format ascii 1.0
element vertex 5
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
end_header
0 0 0
2 0 0
2 2 0
0 2 0
1 3 0
4 0 1 2 3
3 3 2 4
)";

// An axis-aligned closed box [low, high] as 12 triangles in OBJ.
inline std::string boxObj(const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
    std::ostringstream obj;
    for (int corner = 0; corner < 8; ++corner)
        obj << "v " << (corner & 1 ? high : low).x() << ' ' << (corner & 2 ? high : low).y() << ' '
            << (corner & 4 ? high : low).z() << '\n';
    // Faces by corner bits (1-based indices): two triangles per side.
    obj << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\n"   // z = low, z = high
        << "f 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\n"   // y = low, y = high
        << "f 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";  // x = low, x = high
    return obj.str();
}

}  // namespace bench_mpi::test
