#include "worlds/assimp_io.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "worlds/generate.h"
#include "worlds/mesh_builder.h"
#include "worlds/mesh_test_worlds.h"
#include "worlds/truth.h"

namespace hallway {
namespace {

namespace fs = std::filesystem;

class WorldsAssimpIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hallway_assimp_io_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { if (!std::getenv("HALLWAY_KEEP_TEST_FILES")) fs::remove_all(dir_); }

  // A loop world with the truth DerivePsm gives, as generated worlds have.
  static World LoopWorld(double richness = 1.0) {
    World w = testing::HandWorld(testing::LoopPlan(), 21, richness);
    w.truth = DerivePsm(w.free_space);
    BuildMeshAndMaterials(w);
    return w;
  }

  fs::path dir_;
};

std::size_t FaceCount(const aiScene& scene) {
  std::size_t n = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) n += scene.mMeshes[m]->mNumFaces;
  return n;
}

// `assimp info FILE` (Debian's assimp-utils) reads the file: exit code 0.
bool AssimpInfoReads(const fs::path& file) {
  const std::string command = "assimp info '" + file.string() + "' > '" + file.string() + ".info.txt' 2>&1";
  return std::system(command.c_str()) == 0;
}

bool HaveAssimpTool() { return std::system("command -v assimp > /dev/null 2>&1") == 0; }

// The same walls up to the order of ids: every wall of `expected` has a wall
// in `actual` on the same line with the same segments.
void ExpectSameWalls(const Psm& actual, const Psm& expected, double tol) {
  ASSERT_EQ(actual.walls.size(), expected.walls.size());
  ASSERT_EQ(actual.SegmentCount(), expected.SegmentCount());
  for (const Wall& e : expected.walls) {
    const Wall* match = nullptr;
    for (const Wall& a : actual.walls) {
      if (std::abs(a.line.alpha - e.line.alpha) < tol && std::abs(a.line.d - e.line.d) < tol &&
          a.segments.size() == e.segments.size() &&
          (a.segments.front().first.p - e.segments.front().first.p).norm() < tol) {
        match = &a;
      }
    }
    ASSERT_NE(match, nullptr) << "no wall like wall " << e.id << " (alpha " << e.line.alpha << ", d " << e.line.d << ")";
    for (std::size_t k = 0; k < e.segments.size(); ++k) {
      EXPECT_LT((match->segments[k].first.p - e.segments[k].first.p).norm(), tol);
      EXPECT_LT((match->segments[k].second.p - e.segments[k].second.p).norm(), tol);
      EXPECT_EQ(match->segments[k].first.type, e.segments[k].first.type);
      EXPECT_EQ(match->segments[k].second.type, e.segments[k].second.type);
    }
  }
}

TEST_F(WorldsAssimpIo, FormatNamesRoundTrip) {
  for (MeshFormat f : {MeshFormat::kGlb, MeshFormat::kObj, MeshFormat::kPly}) {
    EXPECT_EQ(MeshFormatFromString(FileExtension(f)), f);
  }
  EXPECT_FALSE(MeshFormatFromString("stl").has_value());
}

TEST_F(WorldsAssimpIo, EveryFormatIsReadBackWithAllTriangles) {
  const World w = LoopWorld();
  for (MeshFormat f : {MeshFormat::kGlb, MeshFormat::kObj, MeshFormat::kPly}) {
    const fs::path file = dir_ / (std::string("world.") + FileExtension(f));
    ExportWorldMesh(w, file, f);
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
    ASSERT_NE(scene, nullptr) << file << ": " << importer.GetErrorString();
    EXPECT_EQ(FaceCount(*scene), w.mesh.triangles.size()) << file;
    if (f != MeshFormat::kPly) {
      EXPECT_GE(scene->mNumMaterials, w.materials.size() - 1) << file;  // readers may drop an unused one
    }
    if (f == MeshFormat::kGlb) {
      // Embedded PNGs (assimp's reader keeps those of the materials in use).
      std::set<std::uint16_t> used(w.mesh.materials.begin(), w.mesh.materials.end());
      EXPECT_GE(scene->mNumTextures, used.size());
    }
  }
  for (const Material& m : w.materials) EXPECT_TRUE(fs::is_regular_file(dir_ / ("world_" + m.name + ".png"))) << m.name;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "world.mtl"));
}

TEST_F(WorldsAssimpIo, AssimpToolReadsEveryExport) {
  if (!HaveAssimpTool()) GTEST_SKIP() << "assimp-utils not installed";
  const World w = LoopWorld();
  for (MeshFormat f : {MeshFormat::kGlb, MeshFormat::kObj, MeshFormat::kPly}) {
    const fs::path file = dir_ / (std::string("world.") + FileExtension(f));
    ExportWorldMesh(w, file, f);
    EXPECT_TRUE(AssimpInfoReads(file)) << file;
  }
}

TEST_F(WorldsAssimpIo, ObjRoundTripGivesTheSamePsm) {
  const World w = LoopWorld();
  const fs::path file = dir_ / "loop.obj";
  ExportWorldMesh(w, file, MeshFormat::kObj);
  const World back = ImportWorldMesh(file);
  ExpectSameWalls(back.truth, w.truth, 1e-4);
  EXPECT_NEAR(back.spec.ceiling_height, w.spec.ceiling_height, 1e-5);
  EXPECT_EQ(back.spec.layout, "mesh");
  EXPECT_FALSE(back.mesh.triangles.empty());
  EXPECT_FALSE(back.materials.empty());
}

TEST_F(WorldsAssimpIo, GeneratedWorldsOfEveryKindRoundTripThroughObj) {
  for (std::string_view kind : kLayoutKinds) {
    WorldSpec spec = SampleSpec(kind, 3);
    spec.materials.richness = 0.0;  // fewer textures to write; the walls are what matters
    const World w = GenerateWorld(spec);
    const fs::path file = dir_ / (std::string(kind) + ".obj");
    ExportWorldMesh(w, file, MeshFormat::kObj);
    const World back = ImportWorldMesh(file);
    SCOPED_TRACE(std::string(kind));
    ExpectSameWalls(back.truth, w.truth, 1e-4);
    EXPECT_NEAR(back.spec.ceiling_height, w.spec.ceiling_height, 1e-5);
  }
}

TEST_F(WorldsAssimpIo, GlbRoundTripUndoesTheYUpTurn) {
  const World w = LoopWorld(0.0);
  const fs::path file = dir_ / "loop.glb";
  ExportWorldMesh(w, file, MeshFormat::kGlb);
  ExpectSameWalls(ImportWorldMesh(file).truth, w.truth, 1e-4);
}

TEST_F(WorldsAssimpIo, HandWrittenObjRoomWithOffsetFloor) {
  // A 4 x 3 m room, floor at z = 1 (shifted to 0), walls 2.5 m high, faces
  // wound counter-clockwise seen from inside.
  const fs::path file = dir_ / "room.obj";
  std::ofstream(file) << "v 0 0 1\nv 4 0 1\nv 4 3 1\nv 0 3 1\n"
                         "v 0 0 3.5\nv 4 0 3.5\nv 4 3 3.5\nv 0 3 3.5\n"
                         "f 1 2 3 4\n"         // floor, up
                         "f 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n";
  const World w = ImportWorldMesh(file);
  EXPECT_EQ(w.truth.walls.size(), 4u);
  EXPECT_NEAR(w.spec.ceiling_height, 2.5, 1e-9);
  ASSERT_EQ(w.free_space.regions.size(), 1u);
  EXPECT_TRUE(w.free_space.Contains({2.0, 1.5}));
  EXPECT_FALSE(w.free_space.Contains({5.0, 1.5}));
}

TEST_F(WorldsAssimpIo, YUpOption) {
  // The same room written y-up: (x, y, z)_zup = (x, -z, y)_yup.
  const fs::path file = dir_ / "room_yup.obj";
  std::ofstream(file) << "v 0 0 0\nv 4 0 0\nv 4 0 -3\nv 0 0 -3\n"
                         "v 0 2.5 0\nv 4 2.5 0\nv 4 2.5 -3\nv 0 2.5 -3\n"
                         "f 1 2 3 4\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n";
  MeshImportOptions options;
  options.up_axis = UpAxis::kY;
  const World w = ImportWorldMesh(file, options);
  EXPECT_EQ(w.truth.walls.size(), 4u);
  EXPECT_NEAR(w.spec.ceiling_height, 2.5, 1e-9);
}

// The message of the error E (InputError by default) `f` throws (empty when none).
template <typename E = InputError, typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

TEST_F(WorldsAssimpIo, BadInputsNameTheFileAndTheReason) {
  const fs::path missing = dir_ / "missing.obj";
  std::string e = ErrorOf([&] { ImportWorldMesh(missing); });
  EXPECT_NE(e.find("missing.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;

  const fs::path garbage = dir_ / "garbage.glb";
  std::ofstream(garbage) << "this is not a mesh";
  e = ErrorOf([&] { ImportWorldMesh(garbage); });
  EXPECT_NE(e.find("garbage.glb: assimp cannot read it"), std::string::npos) << e;

  const fs::path flat = dir_ / "flat.obj";  // a floor and nothing else
  std::ofstream(flat) << "v 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nf 1 2 3 4\n";
  e = ErrorOf([&] { ImportWorldMesh(flat); });
  EXPECT_NE(e.find("flat.obj: no vertical wall faces"), std::string::npos) << e;

  const fs::path walls = dir_ / "walls.obj";  // walls and no floor
  std::ofstream(walls) << "v 0 0 0\nv 4 0 0\nv 4 0 2\nv 0 0 2\nf 1 2 3 4\n";
  e = ErrorOf([&] { ImportWorldMesh(walls); });
  EXPECT_NE(e.find("walls.obj: no upward-facing floor faces"), std::string::npos) << e;

  MeshImportOptions bad;
  bad.vertical_tolerance = -1;
  e = ErrorOf([&] { ImportWorldMesh(flat, bad); });
  EXPECT_NE(e.find("vertical_tolerance"), std::string::npos) << e;

  e = ErrorOf([&] { ExportWorldMesh(World{}, dir_ / "empty.glb", MeshFormat::kGlb); });
  EXPECT_NE(e.find("no mesh"), std::string::npos) << e;
}

// Issue 15: a texture that cannot be written crashed `gen --format obj`
// (the material array was not zero-initialised); now every export failure
// is an OutputError naming the file, and no mesh file is left behind.
TEST_F(WorldsAssimpIo, ExportFailuresAreOutputErrorsAndLeaveNoMesh) {
  const World w = LoopWorld();
  std::string e = ErrorOf<OutputError>([&] { ExportWorldMesh(w, dir_ / "no_such_dir" / "w.glb", MeshFormat::kGlb); });
  EXPECT_NE(e.find("w.glb: cannot write: the folder does not exist"), std::string::npos) << e;

  ASSERT_FALSE(w.materials.empty());
  const fs::path texture = dir_ / ("w_" + w.materials[0].name + ".png");
  fs::create_directories(texture);  // a folder where the texture goes
  e = ErrorOf<OutputError>([&] { ExportWorldMesh(w, dir_ / "w.obj", MeshFormat::kObj); });
  EXPECT_NE(e.find(texture.string() + ": cannot write: a folder of that name is in the way"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir_ / "w.obj"));
  EXPECT_FALSE(fs::exists(dir_ / "w.mtl"));

  fs::create_directories(dir_ / "m.glb");  // a folder where the mesh goes
  e = ErrorOf<OutputError>([&] { ExportWorldMesh(w, dir_ / "m.glb", MeshFormat::kGlb); });
  EXPECT_NE(e.find("m.glb: cannot write: a folder of that name is in the way"), std::string::npos) << e;
  for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
}

TEST(WorldsAssimpIoOptions, IsValidExplains) {
  MeshImportOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.weld_tolerance = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("weld_tolerance"), std::string::npos);
  o = {};
  o.richness = std::nan("");
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace hallway
