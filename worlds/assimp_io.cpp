#include "worlds/assimp_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include <assimp/Exporter.hpp>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <boost/polygon/polygon.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/core/file_write.h"
#include "worlds/materials.h"
#include "worlds/mesh_builder.h"
#include "worlds/truth.h"

namespace hallway {
namespace {

// PNG bytes of a texture, rows flipped so that texture row 0 (t = 0) is the
// bottom of the image, as assimp's and OpenGL's v = 0 is.
std::vector<std::uint8_t> EncodePng(const Texture& texture) {
  cv::Mat bgr(texture.height, texture.width, CV_8UC3);
  for (int r = 0; r < texture.height; ++r) {
    const std::uint8_t* src = &texture.rgb[static_cast<std::size_t>(r) * texture.width * 3];
    std::uint8_t* dst = bgr.ptr<std::uint8_t>(texture.height - 1 - r);
    for (int c = 0; c < texture.width; ++c) {
      dst[3 * c + 0] = src[3 * c + 2];
      dst[3 * c + 1] = src[3 * c + 1];
      dst[3 * c + 2] = src[3 * c + 0];
    }
  }
  std::vector<std::uint8_t> png;
  HALLWAY_CHECK(cv::imencode(".png", bgr, png)) << "PNG encoding failed";
  return png;
}

std::string WallName(std::uint16_t label) {
  if (label == kLabelGround) return "ground";
  if (label == kLabelCeiling) return "ceiling";
  return "wall_" + std::to_string(WallIdOfLabel(label));
}

// Texture files the scene refers to (OBJ), written beside the mesh: the
// name and the PNG bytes.
using TextureFiles = std::vector<std::pair<std::string, std::vector<std::uint8_t>>>;

// An aiScene built from a World. aiScene's destructor frees what it owns
// (every pointer array is zero-initialised, so a throw halfway frees no garbage).
std::unique_ptr<aiScene> MakeScene(const World& world, MeshFormat format, const std::string& texture_prefix, TextureFiles* textures) {
  const Mesh& mesh = world.mesh;
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("hallway_world");
  if (format == MeshFormat::kGlb) {
    // z-up (hallway) to y-up (glTF): (x, y, z) -> (x, z, -y).
    scene->mRootNode->mTransformation = aiMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
  }

  // Materials.
  const unsigned num_materials = static_cast<unsigned>(std::max<std::size_t>(world.materials.size(), 1));
  scene->mNumMaterials = num_materials;
  scene->mMaterials = new aiMaterial*[num_materials]();
  std::vector<std::array<float, 3>> mean_colour(num_materials, {200.0f, 200.0f, 200.0f});
  if (format == MeshFormat::kGlb && !world.materials.empty()) {
    scene->mNumTextures = static_cast<unsigned>(world.materials.size());
    scene->mTextures = new aiTexture*[scene->mNumTextures]();
  }
  for (unsigned k = 0; k < num_materials; ++k) {
    auto* m = new aiMaterial();
    scene->mMaterials[k] = m;
    const Material* src = k < world.materials.size() ? &world.materials[k] : nullptr;
    const aiString name(src ? src->name : std::string("default"));
    m->AddProperty(&name, AI_MATKEY_NAME);
    if (src != nullptr && !src->albedo.rgb.empty()) mean_colour[k] = MeanColour(src->albedo);
    const aiColor3D diffuse(mean_colour[k][0] / 255.0f, mean_colour[k][1] / 255.0f, mean_colour[k][2] / 255.0f);
    m->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
    if (src == nullptr || src->albedo.rgb.empty() || format == MeshFormat::kPly) continue;
    aiString path;
    const std::vector<std::uint8_t> png = EncodePng(src->albedo);
    if (format == MeshFormat::kGlb) {
      auto* tex = new aiTexture();
      tex->mWidth = static_cast<unsigned>(png.size());  // compressed: byte count
      tex->mHeight = 0;
      std::strncpy(tex->achFormatHint, "png", sizeof tex->achFormatHint - 1);
      tex->pcData = new aiTexel[(png.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
      std::memcpy(tex->pcData, png.data(), png.size());
      tex->mFilename = aiString(src->name + ".png");
      scene->mTextures[k] = tex;
      path = aiString("*" + std::to_string(k));
    } else {
      const std::string file = texture_prefix + "_" + src->name + ".png";
      path = aiString(std::filesystem::path(file).filename().string());
      std::vector<std::uint8_t> bytes;
      HALLWAY_CHECK(cv::imencode(".png", cv::imdecode(png, cv::IMREAD_COLOR), bytes)) << "PNG encoding failed";
      textures->emplace_back(file, std::move(bytes));
    }
    m->AddProperty(&path, AI_MATKEY_TEXTURE_DIFFUSE(0));
    const int wrap = aiTextureMapMode_Wrap;
    m->AddProperty(&wrap, 1, AI_MATKEY_MAPPINGMODE_U_DIFFUSE(0));
    m->AddProperty(&wrap, 1, AI_MATKEY_MAPPINGMODE_V_DIFFUSE(0));
  }
  if (format == MeshFormat::kGlb) {
    for (unsigned k = 0; k < scene->mNumTextures; ++k) {
      if (scene->mTextures[k] == nullptr) {  // a material without texels: a 1 x 1 placeholder never referenced
        scene->mTextures[k] = new aiTexture();
      }
    }
  }

  // One aiMesh per (label, material), in order of first appearance.
  std::map<std::pair<std::uint16_t, std::uint16_t>, std::vector<std::size_t>> groups;
  std::vector<std::pair<std::uint16_t, std::uint16_t>> order;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto key = std::make_pair(mesh.labels[t], mesh.materials[t]);
    auto [it, inserted] = groups.try_emplace(key);
    if (inserted) order.push_back(key);
    it->second.push_back(t);
  }
  scene->mNumMeshes = static_cast<unsigned>(order.size());
  scene->mMeshes = new aiMesh*[std::max<std::size_t>(order.size(), 1)]();
  scene->mRootNode->mNumMeshes = scene->mNumMeshes;
  scene->mRootNode->mMeshes = new unsigned[std::max<std::size_t>(order.size(), 1)];
  for (std::size_t g = 0; g < order.size(); ++g) {
    const auto [label, material] = order[g];
    const std::vector<std::size_t>& tris = groups[order[g]];
    const Material* mat = material < world.materials.size() ? &world.materials[material] : nullptr;
    const float su = mat ? mat->tile_size_m[0] : 1.0f, sv = mat ? mat->tile_size_m[1] : 1.0f;
    auto* am = new aiMesh();
    scene->mMeshes[g] = am;
    scene->mRootNode->mMeshes[g] = static_cast<unsigned>(g);
    am->mName = aiString(WallName(label) + "/" + (mat ? mat->name : std::string("default")));
    am->mMaterialIndex = material < num_materials ? material : 0;
    am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    std::map<std::uint32_t, unsigned> remap;
    std::vector<std::uint32_t> used;
    for (std::size_t t : tris) {
      for (std::uint32_t i : mesh.triangles[t]) {
        if (remap.try_emplace(i, static_cast<unsigned>(used.size())).second) used.push_back(i);
      }
    }
    am->mNumVertices = static_cast<unsigned>(used.size());
    am->mVertices = new aiVector3D[used.size()];
    am->mNormals = new aiVector3D[used.size()];
    if (format == MeshFormat::kPly) {
      am->mColors[0] = new aiColor4D[used.size()];
    } else {
      am->mTextureCoords[0] = new aiVector3D[used.size()];
      am->mNumUVComponents[0] = 2;
    }
    for (std::size_t v = 0; v < used.size(); ++v) {
      const std::uint32_t i = used[v];
      am->mVertices[v] = aiVector3D(mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z());
      am->mNormals[v] = aiVector3D(mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z());
      if (format == MeshFormat::kPly) {
        const auto& c = mean_colour[am->mMaterialIndex];
        am->mColors[0][v] = aiColor4D(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f);
      } else {
        am->mTextureCoords[0][v] = aiVector3D(mesh.uvs[i].x() / su, mesh.uvs[i].y() / sv, 0.0f);
      }
    }
    am->mNumFaces = static_cast<unsigned>(tris.size());
    am->mFaces = new aiFace[tris.size()];
    for (std::size_t f = 0; f < tris.size(); ++f) {
      aiFace& face = am->mFaces[f];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      for (int c = 0; c < 3; ++c) face.mIndices[c] = remap.at(mesh.triangles[tris[f]][c]);
    }
  }
  return scene;
}

// Distance from p to the line through a and b.
double DistanceToLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len = d.norm();
  return len > 0 ? std::abs(Cross(d, p - a)) / len : (p - a).norm();
}

double RingArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) twice += Cross(ring[k], ring[(k + 1) % ring.size()]);
  return 0.5 * twice;
}

// Drops duplicate and collinear vertices (within `tolerance` metres), turns
// the ring counter-clockwise when `ccw` (else clockwise) and starts it at
// its lexicographically smallest vertex. False when too little is left.
bool CleanRing(std::vector<Vec2>& ring, double tolerance, bool ccw) {
  for (bool changed = true; changed && ring.size() >= 3;) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const std::size_t n = ring.size();
      const Vec2& prev = ring[(i + n - 1) % n];
      const Vec2& next = ring[(i + 1) % n];
      if ((ring[i] - prev).norm() <= tolerance || DistanceToLine(ring[i], prev, next) <= tolerance) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  if (ring.size() < 3 || std::abs(RingArea(ring)) < tolerance * tolerance) return false;
  if ((RingArea(ring) > 0) != ccw) std::reverse(ring.begin(), ring.end());
  const auto first = std::min_element(ring.begin(), ring.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::rotate(ring.begin(), first, ring.end());
  return true;
}

// The union of floor triangles as a FloorPlan. Boost.Polygon's union is
// exact on integer coordinates, so the triangles are snapped to a grid
// (10 um, coarser for huge meshes) and the output vertices mapped back to
// the input vertices they came from; only new crossing points keep the
// snapped value. (Boost.Geometry's floating-point union_ fills holes and
// splits regions on triangulations whose triangles meet at bridge vertices.)
FloorPlan UnionOfTriangles(const std::vector<std::array<Vec2, 3>>& triangles, double tolerance) {
  namespace bp = boost::polygon;
  double extent = 1.0;
  for (const auto& t : triangles) {
    for (const Vec2& p : t) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  }
  const double scale = std::min(1e5, static_cast<double>(1 << 29) / extent);
  std::map<std::pair<int, int>, Vec2> original;
  bp::polygon_set_data<int> set;
  for (const auto& t : triangles) {
    std::array<bp::point_data<int>, 3> pts;
    for (int c = 0; c < 3; ++c) {
      const int x = static_cast<int>(std::lround(t[c].x() * scale));
      const int y = static_cast<int>(std::lround(t[c].y() * scale));
      pts[c] = bp::point_data<int>(x, y);
      original.try_emplace({x, y}, t[c]);
    }
    bp::polygon_data<int> poly;
    poly.set(pts.begin(), pts.end());
    set.insert(poly);
  }
  std::vector<bp::polygon_with_holes_data<int>> out;
  set.get(out);
  auto unsnap = [&](const bp::point_data<int>& q) {
    const auto it = original.find({q.x(), q.y()});
    return it != original.end() ? it->second : Vec2(q.x() / scale, q.y() / scale);
  };
  FloorPlan plan;
  for (const auto& poly : out) {
    Polygon2 region;
    for (auto it = poly.begin(); it != poly.end(); ++it) region.outer.push_back(unsnap(*it));
    if (!CleanRing(region.outer, tolerance, /*ccw=*/true)) continue;
    for (auto h = poly.begin_holes(); h != poly.end_holes(); ++h) {
      std::vector<Vec2> hole;
      for (auto it = h->begin(); it != h->end(); ++it) hole.push_back(unsnap(*it));
      if (CleanRing(hole, tolerance, /*ccw=*/false)) region.holes.push_back(std::move(hole));
    }
    std::sort(region.holes.begin(), region.holes.end(), [](const auto& a, const auto& b) {
      return a[0].x() < b[0].x() || (a[0].x() == b[0].x() && a[0].y() < b[0].y());
    });
    plan.regions.push_back(std::move(region));
  }
  std::sort(plan.regions.begin(), plan.regions.end(), [](const Polygon2& a, const Polygon2& b) {
    return a.outer[0].x() < b.outer[0].x() || (a.outer[0].x() == b.outer[0].x() && a.outer[0].y() < b.outer[0].y());
  });
  return plan;
}

// Files an assimp exporter writes, by the name it opened them with.
using MemoryFiles = std::map<std::string, std::string>;

class MemoryStream : public Assimp::IOStream {
 public:
  explicit MemoryStream(std::string* bytes) : bytes_(bytes) {}
  size_t Read(void*, size_t, size_t) override { return 0; }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    const std::size_t n = size * count;
    if (bytes_->size() < position_ + n) bytes_->resize(position_ + n);
    std::memcpy(bytes_->data() + position_, buffer, n);
    position_ += n;
    return count;
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const std::size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? position_ : bytes_->size();
    position_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return position_; }
  size_t FileSize() const override { return bytes_->size(); }
  void Flush() override {}

 private:
  std::string* bytes_;
  std::size_t position_ = 0;
};

// An IOSystem that keeps what is written in memory (reading is refused).
class MemoryIoSystem : public Assimp::IOSystem {
 public:
  explicit MemoryIoSystem(std::shared_ptr<MemoryFiles> files) : files_(std::move(files)) {}
  bool Exists(const char* file) const override { return files_->count(file) > 0; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (mode == nullptr || (mode[0] != 'w' && mode[0] != 'a')) return nullptr;
    std::string& bytes = (*files_)[file];
    if (mode[0] == 'w') bytes.clear();
    return new MemoryStream(&bytes);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  std::shared_ptr<MemoryFiles> files_;
};

const char* ExporterId(MeshFormat format) {
  switch (format) {
    case MeshFormat::kGlb: return "glb2";
    case MeshFormat::kObj: return "obj";
    case MeshFormat::kPly: return "ply";
  }
  return "glb2";
}

}  // namespace

std::optional<MeshFormat> MeshFormatFromString(std::string_view name) {
  if (name == "glb") return MeshFormat::kGlb;
  if (name == "obj") return MeshFormat::kObj;
  if (name == "ply") return MeshFormat::kPly;
  return std::nullopt;
}

const char* FileExtension(MeshFormat format) {
  switch (format) {
    case MeshFormat::kGlb: return "glb";
    case MeshFormat::kObj: return "obj";
    case MeshFormat::kPly: return "ply";
  }
  return "glb";
}

void ExportWorldMesh(const World& world, const std::filesystem::path& file, MeshFormat format) {
  if (world.mesh.triangles.empty()) ThrowInputError(file.string(), "the world has no mesh to export");
  const std::filesystem::path dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (!std::filesystem::is_directory(dir)) ThrowOutputError(file, "cannot write: the folder does not exist");
  const std::string prefix = (dir / file.stem()).string();
  TextureFiles textures;
  std::unique_ptr<aiScene> scene = MakeScene(world, format, prefix, &textures);
  // Exported into memory, then each file written whole (WriteFileAtomically):
  // assimp's own file writes ignore a full disk.
  auto files = std::make_shared<MemoryFiles>();
  Assimp::Exporter exporter;
  exporter.SetIOHandler(new MemoryIoSystem(files));  // the exporter owns it
  if (exporter.Export(scene.get(), ExporterId(format), file.string()) != AI_SUCCESS) {
    ThrowOutputError(file, "cannot write: assimp export failed: " + OneLine(exporter.GetErrorString(), 200));
  }
  for (const auto& [name, bytes] : textures) WriteFileAtomically(name, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  // The mesh last: the file that names the others appears once they are written.
  for (const auto& [name, bytes] : *files)
    if (name != file.string()) WriteFileAtomically(name, bytes);
  const auto main = files->find(file.string());
  HALLWAY_CHECK(main != files->end()) << "assimp wrote no " << file;
  WriteFileAtomically(file, main->second);
}

bool MeshImportOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(vertical_tolerance > 0 && vertical_tolerance < 0.5)) return fail("vertical_tolerance must be in (0, 0.5) rad");
  if (!(floor_tolerance >= 0 && std::isfinite(floor_tolerance))) return fail("floor_tolerance must be >= 0");
  if (!(weld_tolerance > 0 && weld_tolerance < 0.01)) return fail("weld_tolerance must be in (0, 0.01) m");
  if (!(richness >= 0 && richness <= 1)) return fail("richness must be in [0, 1]");
  return true;
}

World ImportWorldMesh(const std::filesystem::path& file, const MeshImportOptions& options) {
  const std::string where = file.string();
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError(where, "import options: " + why);
  if (!std::filesystem::is_regular_file(file)) ThrowInputError(where, "no such file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (scene == nullptr) ThrowInputError(where, std::string("assimp cannot read it: ") + importer.GetErrorString());

  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool y_up = options.up_axis == UpAxis::kY || (options.up_axis == UpAxis::kAuto && (ext == ".glb" || ext == ".gltf"));
  auto to_world = [&](const aiVector3D& v) -> Vec3 {
    return y_up ? Vec3(v.x, -static_cast<double>(v.z), v.y) : Vec3(v.x, v.y, v.z);
  };

  // Classify the triangles by their winding normal.
  const double cos_up = std::cos(options.vertical_tolerance);
  const double sin_wall = std::sin(options.vertical_tolerance);
  std::vector<std::array<Vec3, 3>> floors;
  double wall_top = -std::numeric_limits<double>::infinity();
  std::size_t wall_faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<Vec3, 3> tri;
      for (int c = 0; c < 3; ++c) tri[c] = to_world(am->mVertices[face.mIndices[c]]);
      const Vec3 n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
      const double len = n.norm();
      if (!(len > 1e-12)) continue;  // degenerate (or NaN)
      const double nz = n.z() / len;
      if (nz >= cos_up) {
        floors.push_back(tri);
      } else if (std::abs(nz) <= sin_wall) {
        ++wall_faces;
        for (const Vec3& p : tri) wall_top = std::max(wall_top, p.z());
      }
    }
  }
  if (floors.empty()) ThrowInputError(where, "no upward-facing floor faces (is the up axis right?)");
  if (wall_faces == 0) ThrowInputError(where, "no vertical wall faces");
  double floor_z = std::numeric_limits<double>::infinity();
  for (const auto& tri : floors) {
    for (const Vec3& p : tri) floor_z = std::min(floor_z, p.z());
  }
  // Union of the floor triangles at the lowest level.
  std::vector<std::array<Vec2, 3>> pieces;
  for (const auto& tri : floors) {
    bool at_floor = true;
    for (const Vec3& p : tri) at_floor = at_floor && p.z() - floor_z <= options.floor_tolerance;
    if (!at_floor) continue;
    pieces.push_back({tri[0].head<2>(), tri[1].head<2>(), tri[2].head<2>()});
  }
  World world;
  world.free_space = UnionOfTriangles(pieces, options.weld_tolerance);
  if (world.free_space.regions.empty()) ThrowInputError(where, "the floor faces enclose no area");
  const double ceiling = wall_top - floor_z;
  if (!(ceiling > 0.1)) ThrowInputError(where, "the walls are lower than 0.1 m above the floor");

  TruthOptions truth_options;
  truth_options.collinear_angle = options.weld_tolerance;
  truth_options.collinear_offset = options.weld_tolerance;
  world.truth = DerivePsm(world.free_space, truth_options);
  world.spec.layout = "mesh";
  world.spec.seed = options.seed;
  world.spec.ceiling_height = ceiling;
  world.spec.materials.richness = options.richness;
  BuildMeshAndMaterials(world);
  return world;
}

}  // namespace hallway
