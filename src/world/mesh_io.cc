#include "world/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/files.h"
#include "world/mesh_check.h"

namespace sfnn::world {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path, double scale) {
  require_readable_file(path, "mesh file");
  const std::string ext = lower_extension(path);
  if (ext != ".ply" && ext != ".obj" && ext != ".stl") {
    throw DataError(path + ": expected a mesh file ending in .ply, .obj or .stl");
  }
  // Assimp parses exactly the bytes that were checked (read once, handed over from memory).
  return read_mesh_bytes(read_text_file(path, "mesh file", MeshFileLimits{}.max_bytes),
                         ext.substr(1), path, scale);
}

TriangleMesh read_mesh_bytes(const std::string& bytes, const std::string& format,
                             const std::string& source, double scale) {
  check_mesh_file(source, bytes, format);
  Assimp::Importer importer;
  // Keep only triangles; points and lines of a mixed file are dropped.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                  aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                      aiProcess_SortByPType | aiProcess_PreTransformVertices,
                                  format.c_str());
  if (scene == nullptr) {
    throw DataError(source + ": cannot read mesh: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices.push_back(Vec3f(p.x, p.y, p.z) * static_cast<float>(scale));
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      // Checked again after Assimp: an index it produced out of its part's range is its error,
      // but it must not become ours.
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= part->mNumVertices) {
          throw DataError(source + ": cannot read mesh: face " + std::to_string(f) +
                          " refers to vertex " + std::to_string(face.mIndices[k]) + " of " +
                          std::to_string(part->mNumVertices));
        }
      }
      mesh.triangles.push_back(
          {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  mesh.triangle_part.assign(mesh.triangles.size(), kNoPart);
  mesh.triangle_material.assign(mesh.triangles.size(), Material::kSteel);
  validate_mesh(mesh, source);
  return mesh;
}

void write_mesh_file(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  std::string format;
  if (ext == ".ply")
    format = "plyb";
  else if (ext == ".obj")
    format = "objnomtl";  // one file: no .mtl beside it
  else if (ext == ".stl")
    format = "stlb";
  else
    throw IoError(path + ": expected a mesh file name ending in .ply, .obj or .stl");

  // aiScene owns and frees every array below (its destructor lives in libassimp).
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mRootNode->mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh* [1] { new aiMesh() };
  aiMesh* out = scene.mMeshes[0];
  out->mMaterialIndex = 0;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  for (unsigned v = 0; v < out->mNumVertices; ++v) {
    const Vec3f& p = mesh.vertices[v];
    out->mVertices[v] = aiVector3D(p.x(), p.y(), p.z());
  }
  out->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned f = 0; f < out->mNumFaces; ++f) {
    out->mFaces[f].mNumIndices = 3;
    out->mFaces[f].mIndices =
        new unsigned[3]{mesh.triangles[f][0], mesh.triangles[f][1], mesh.triangles[f][2]};
  }
  // Exported to memory and written by the atomic writer: Assimp's own file export reported
  // success on a full device.
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
  if (blob == nullptr) throw IoError(path + ": cannot write mesh: " + exporter.GetErrorString());
  if (blob->next != nullptr)
    throw IoError(path + ": cannot write mesh: Assimp made more than one file");
  write_text_file(path, std::string(static_cast<const char*>(blob->data), blob->size));
}

std::string assimp_version() {
  return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
         std::to_string(aiGetVersionPatch());
}

}  // namespace sfnn::world
