#include "viewer/mesh_triangles.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>
#include <utility>

namespace wbp::viewer {
namespace {

void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             const Eigen::Vector3d& scale, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(static_cast<float>(scale.x() * p.x),
                                static_cast<float>(scale.y() * p.y),
                                static_cast<float>(scale.z() * p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not drawn
      out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]),
                               offset + static_cast<int>(face.mIndices[1]),
                               offset + static_cast<int>(face.mIndices[2])});
    }
    if (!out.rgba && mesh.mMaterialIndex < scene.mNumMaterials) {
      const aiMaterial& material = *scene.mMaterials[mesh.mMaterialIndex];
      aiColor4D color;
      aiString name;
      material.Get(AI_MATKEY_NAME, name);
      if (std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME &&
          material.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
        out.rgba = Eigen::Vector4f(color.r, color.g, color.b, color.a);
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    Collect(scene, *node.mChildren[c], transform, scale, out);
  }
}

}  // namespace

TriangleMesh LoadTriangleMesh(const std::string& path, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_JoinIdenticalVertices | aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
  if (mesh.triangles.empty()) throw std::runtime_error(path + ": mesh has no triangles");
  // A mirroring scale (an odd number of negative factors) turns the triangles inside out.
  if (scale.x() * scale.y() * scale.z() < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  return mesh;
}

}  // namespace wbp::viewer
