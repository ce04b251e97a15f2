#include "constraints/collision/mesh_vertices.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "core/util/file_io.h"

namespace wbp {
namespace {

void CollectVertices(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                     const Eigen::Vector3d& scale, std::vector<Eigen::Vector3d>& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    CollectVertices(scene, *node.mChildren[c], transform, scale, out);
  }
}

}  // namespace

std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& path,
                                              const Eigen::Vector3d& scale) {
  // A FIFO or device would block or never end inside Assimp: regular files only, checked here.
  RequireRegularFile(path, "collision mesh file");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_JoinIdenticalVertices | aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error(path + ": cannot read collision mesh: " + importer.GetErrorString());
  }
  std::vector<Eigen::Vector3d> vertices;
  CollectVertices(*scene, *scene->mRootNode, aiMatrix4x4(), scale, vertices);
  if (vertices.empty()) {
    throw std::runtime_error(path + ": collision mesh has no vertices");
  }
  return vertices;
}

}  // namespace wbp
