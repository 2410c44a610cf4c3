#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "bench_mpi/geometry.hpp"

namespace bench_mpi {

namespace {

// OMPL.app's post-processing (RigidBodyGeometry::addRobotMesh), so that vertex lists, and with
// them the robot's reference point, come out exactly as OMPL.app sees them.
constexpr unsigned kOmplAppImportFlags = aiProcess_GenNormals | aiProcess_Triangulate |
                                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                         aiProcess_OptimizeGraph;

Eigen::Vector3f toEigen(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// Depth-first walk with T_child = T_parent * M_node. The products use assimp's own float types,
// as OMPL.app does, so every vertex is bit-identical to OMPL.app's.
void collectNode(const aiScene& scene, const aiNode& node, aiMatrix4x4 transform,
                 std::vector<Eigen::Vector3f>& vertices, std::vector<Eigen::Vector3f>& corners) {
    transform *= node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        for (unsigned v = 0; v < mesh.mNumVertices; ++v)
            vertices.push_back(toEigen(transform * mesh.mVertices[v]));
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // lines and points take no part in collisions
            for (unsigned c = 0; c < 3; ++c)
                corners.push_back(toEigen(transform * mesh.mVertices[face.mIndices[c]]));
        }
    }
    for (unsigned child = 0; child < node.mNumChildren; ++child)
        collectNode(scene, *node.mChildren[child], transform, vertices, corners);
}

}  // namespace

MeshError::MeshError(const std::filesystem::path& file, const std::string& problem)
    : std::runtime_error("cannot load mesh '" + file.string() + "': " + problem),
      file_(file),
      problem_(problem) {}

Mesh Mesh::load(const std::filesystem::path& file) {
    std::error_code error;
    if (!std::filesystem::exists(file, error)) throw MeshError(file, "file not found");
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(file.string(), kOmplAppImportFlags);
    if (!scene || !scene->mRootNode) {
        const std::string why = importer.GetErrorString();
        throw MeshError(file, why.empty() ? "assimp cannot read it" : why);
    }
    Mesh mesh;
    mesh.file_ = file;
    collectNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh.vertices_, mesh.corners_);
    if (mesh.corners_.empty()) throw MeshError(file, "the file holds no triangles");
    return mesh;
}

Eigen::Vector3f Mesh::vertexMean() const {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const auto& vertex : vertices_) sum += vertex;
    // aiVector3D::operator/= multiplies by the reciprocal; doing the same keeps the last bit.
    return sum * (1.0f / static_cast<float>(vertices_.size()));
}

Eigen::AlignedBox3f Mesh::bounds() const {
    Eigen::AlignedBox3f box;
    for (const auto& vertex : vertices_) box.extend(vertex);
    return box;
}

}  // namespace bench_mpi
