// The hallway.world/1 spec: round trips, and every kind of bad spec rejected
// with a message that names the field and the reason.
#include "worlds/spec_json.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "worlds/generate.h"
#include "worlds/layout_geometry.h"
#include "worlds/layout_test_util.h"

namespace hallway {
namespace {

using testing::MakeSpec;
constexpr NodeKind kDE = NodeKind::kDeadEnd;

WorldSpec Tee() {
  return MakeSpec("T", {{0, NodeKind::kT, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 0, 10}},
                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}});
}

// The message WorldSpecFromJson throws for `doc`, or "" when it accepts it.
std::string ErrorOf(const Json& doc) {
  try {
    (void)WorldSpecFromJson(JsonReader(doc, ""));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
std::string ErrorOf(const WorldSpec& spec) { return ErrorOf(ToJson(spec)); }

TEST(WorldsSpecJson, SampledSpecsRoundTripByteIdentically) {
  for (std::string_view kind : kLayoutKinds)
    for (std::uint64_t seed : {0ull, 1ull, 12345ull, 18446744073709551615ull}) {
      const WorldSpec spec = SampleSpec(kind, seed);
      const std::string text = DumpJson(ToJson(spec));
      const WorldSpec back = WorldSpecFromJson(JsonReader(Json::parse(text), ""));
      EXPECT_EQ(DumpJson(ToJson(back)), text) << kind << " " << seed;
      EXPECT_EQ(back.seed, seed);
      EXPECT_EQ(back.layout, kind);
    }
}

TEST(WorldsSpecJson, SamplingIsAPureFunctionOfTheSeed) {
  for (std::string_view kind : kLayoutKinds) {
    EXPECT_EQ(DumpJson(ToJson(SampleSpec(kind, 99))), DumpJson(ToJson(SampleSpec(kind, 99))));
    EXPECT_NE(DumpJson(ToJson(SampleSpec(kind, 99))), DumpJson(ToJson(SampleSpec(kind, 100))));
  }
}

TEST(WorldsSpecJson, HandWrittenSpecReadsBack) {
  const WorldSpec spec = WorldSpecFromJson(JsonReader(ToJson(Tee()), ""));
  ASSERT_EQ(spec.graph.nodes.size(), 4u);
  EXPECT_EQ(spec.graph.nodes[0].kind, NodeKind::kT);
  EXPECT_EQ(spec.graph.edges[2].b, 3);
  EXPECT_DOUBLE_EQ(spec.ceiling_height, 2.5);
}

TEST(WorldsSpecJson, RejectsUnknownKeys) {
  Json doc = ToJson(Tee());
  doc["colour"] = "red";
  EXPECT_EQ(ErrorOf(doc), "colour: unknown field (allowed: schema, layout, seed, ceiling_height, materials, graph)");
  doc = ToJson(Tee());
  doc["graph"]["nodes"][1]["z"] = 0;
  EXPECT_EQ(ErrorOf(doc), "graph.nodes[1].z: unknown field (allowed: id, kind, x, y)");
  doc = ToJson(Tee());
  doc["graph"]["edges"][2]["height"] = 3;
  EXPECT_EQ(ErrorOf(doc), "graph.edges[2].height: unknown field (allowed: a, b, width)");
}

TEST(WorldsSpecJson, RejectsWrongSchemaTypesAndMissingFields) {
  Json doc = ToJson(Tee());
  doc["schema"] = "hallway.world/2";
  EXPECT_EQ(ErrorOf(doc), "schema: must be \"hallway.world/1\" (got \"hallway.world/2\")");
  doc = ToJson(Tee());
  doc["graph"]["nodes"][0]["x"] = "NaN";
  EXPECT_EQ(ErrorOf(doc), "graph.nodes[0].x: must be a number (got a string)");
  doc = ToJson(Tee());
  doc["graph"]["edges"][0].erase("width");
  EXPECT_EQ(ErrorOf(doc), "graph.edges[0].width: required field is missing");
  doc = ToJson(Tee());
  doc["graph"]["nodes"][3]["kind"] = "X";
  EXPECT_EQ(ErrorOf(doc), "graph.nodes[3].kind: must be one of L, T, plus, Y, deadend (got \"X\")");
  doc = ToJson(Tee());
  doc["materials"]["richness"] = 2;
  EXPECT_EQ(ErrorOf(doc), "materials.richness: must be in [0, 1] (got 2)");
}

TEST(WorldsSpecJson, RejectsNonPositiveAndNonFiniteWidths) {
  WorldSpec spec = Tee();
  spec.graph.edges[0].width = 0;
  EXPECT_EQ(ErrorOf(spec), "graph.edges[0].width: must be > 0 (got 0)");
  spec.graph.edges[0].width = -1;
  EXPECT_EQ(ErrorOf(spec), "graph.edges[0].width: must be > 0 (got -1)");
  // NaN cannot be written in JSON; a spec built in code is checked too.
  spec.graph.edges[0].width = std::nan("");
  try {
    (void)ComputeLayoutGeometry(spec);
    ADD_FAILURE() << "NaN width accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "graph.edges[0].width: must be finite");
  }
  spec = Tee();
  spec.graph.nodes[2].p.x() = std::numeric_limits<double>::infinity();
  try {
    (void)GenerateLayout(spec);
    ADD_FAILURE() << "infinite coordinate accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "graph.nodes[2].x: must be finite");
  }
  spec = Tee();
  spec.graph.edges[1].width = 0.05;
  EXPECT_EQ(ErrorOf(spec), "graph.edges[1].width: must be >= 0.2 m (got 0.05)");
  spec = Tee();
  spec.graph.nodes[1].p.y() = 2e5;
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[1].y: must be within +-1e+04 m (got 2e+05)");
  spec = Tee();
  spec.ceiling_height = -1;
  EXPECT_EQ(ErrorOf(spec), "ceiling_height: must be > 0 (got -1)");
}

TEST(WorldsSpecJson, RejectsBrokenGraphs) {
  WorldSpec spec = Tee();
  spec.graph.edges[1].b = 42;
  EXPECT_EQ(ErrorOf(spec), "graph.edges[1].b: no node with id 42");
  spec = Tee();
  spec.graph.nodes[3].id = 1;
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[3].id: duplicate node id 1");
  spec = Tee();
  spec.graph.edges[2] = {3, 3, 2.0};
  EXPECT_EQ(ErrorOf(spec), "graph.edges[2]: joins node 3 to itself");
  spec = Tee();
  spec.graph.edges.push_back({1, 0, 2.0});
  EXPECT_EQ(ErrorOf(spec), "graph.edges[3]: duplicates graph.edges[0] (both join nodes 1 and 0)");
  spec = Tee();
  spec.graph.nodes.push_back({9, kDE, {50, 50}});
  spec.layout = "network";
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[4]: not joined by any edge (a node needs 1 to 4 edges)");
  spec = Tee();
  spec.graph.edges.clear();
  EXPECT_EQ(ErrorOf(spec), "graph.edges: a layout needs at least one edge");
}

TEST(WorldsSpecJson, RejectsKindsThatContradictTheEdges) {
  WorldSpec spec = Tee();
  spec.graph.nodes[0].kind = NodeKind::kY;
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[0].kind: \"Y\" contradicts its edges (degree 3 with a collinear pair is a T)");
  spec = Tee();
  spec.graph.nodes[1].kind = NodeKind::kL;
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[1].kind: \"L\" contradicts its edges (degree 1 is a deadend)");
  // A Y-looking node whose arms are in fact collinear is a T.
  spec = MakeSpec("Y", {{0, NodeKind::kY, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 5, 8}},
                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}});
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[0].kind: \"Y\" contradicts its edges (degree 3 with a collinear pair is a T)");
  // Two collinear edges at a degree-2 node are one corridor, not an L.
  spec = MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}}, {{0, 1, 2.0}, {0, 2, 2.0}});
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[0]: two collinear edges make no junction (join them into one edge)");
  // The layout names its junction.
  spec = Tee();
  spec.layout = "L";
  EXPECT_EQ(ErrorOf(spec), "layout: \"L\" needs exactly one L junction and dead ends (the graph has 1 junctions and 3 dead ends)");
  spec.layout = "maze";
  EXPECT_EQ(ErrorOf(spec).rfind("layout: must be one of corridor, L, T, plus, Y, deadend, network", 0), 0u) << ErrorOf(spec);
}

TEST(WorldsSpecJson, RejectsBranchesAtTooSmallAnAngle) {
  // The stem at 20 degrees from the +x arm overlaps it.
  const double a = 20.0 * 3.14159265358979323846 / 180.0;
  const WorldSpec spec = MakeSpec(
      "T", {{0, NodeKind::kT, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 10 * std::cos(a), 10 * std::sin(a)}},
      {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}});
  EXPECT_EQ(ErrorOf(spec), "graph.nodes[0]: the edges to nodes 1 and 3 overlap (branch angle 20 deg; at least 30 deg allowed)");
}

TEST(WorldsSpecJson, RejectsNearlyCollinearArms) {
  const double a = 175.0 * 3.14159265358979323846 / 180.0;
  const WorldSpec spec = MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 10 * std::cos(a), 10 * std::sin(a)}},
                                  {{0, 1, 2.0}, {0, 2, 2.0}});
  EXPECT_EQ(ErrorOf(spec),
            "graph.nodes[0]: the edges to nodes 1 and 2 are nearly collinear (5 deg from straight; make them straight or "
            "turn by at least 10 deg)");
}

TEST(WorldsSpecJson, RejectsCrossingCorridorsWithoutAJunction) {
  WorldSpec spec = MakeSpec("network", {{0, kDE, -10, 0}, {1, kDE, 10, 0}, {2, kDE, 0, -10}, {3, kDE, 0, 10}},
                            {{0, 1, 2.0}, {2, 3, 2.0}});
  EXPECT_EQ(ErrorOf(spec),
            "graph.edges[1]: crosses graph.edges[0] where no junction is declared (pieces that share no node must be 0.1 m "
            "apart)");
  // Parallel corridors 2.05 m apart leave a wall 5 cm thick.
  spec = MakeSpec("network", {{0, kDE, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 0, 2.05}, {3, kDE, 10, 2.05}},
                  {{0, 1, 2.0}, {2, 3, 2.0}});
  EXPECT_EQ(ErrorOf(spec),
            "graph.edges[1]: comes within 0.05 m of graph.edges[0] where no junction is declared (pieces that share no node "
            "must be 0.1 m apart)");
  // A corridor running through a junction region it does not belong to.
  spec = Tee();
  spec.layout = "network";
  spec.graph.nodes.push_back({4, kDE, {-3, 0.5}});
  spec.graph.nodes.push_back({5, kDE, {-3, -8}});
  spec.graph.edges.push_back({4, 5, 1.0});
  EXPECT_EQ(ErrorOf(spec).rfind("graph.edges[3]: crosses graph.edges[1]", 0), 0u) << ErrorOf(spec);
}

TEST(WorldsSpecJson, RejectsEdgesTooShortForTheirJunctions) {
  const WorldSpec spec = MakeSpec("T", {{0, NodeKind::kT, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 0, 1.2}},
                                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}});
  EXPECT_EQ(ErrorOf(spec),
            "graph.edges[2]: too short for its junctions (1.2 m long; the junctions at its ends take 1 m and 0 m, and at least "
            "0.5 m must remain)");
}

TEST(WorldsSpecJson, FileErrorsNameTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hallway_worlds_spec_test";
  std::filesystem::create_directories(dir);
  const auto missing = dir / "missing.json";
  std::filesystem::remove(missing);
  try {
    (void)ReadWorldSpecFile(missing);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open file: No such file or directory");
  }
  const auto bad = dir / "bad.json";
  WorldSpec spec = Tee();
  spec.graph.edges[1].width = -2;
  WriteJsonFile(bad, ToJson(spec));
  try {
    (void)ReadWorldSpecFile(bad);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ": graph.edges[1].width: must be > 0 (got -2)");
  }
  const auto good = dir / "good.json";
  WriteJsonFile(good, ToJson(Tee()));
  EXPECT_EQ(DumpJson(ToJson(ReadWorldSpecFile(good))), DumpJson(ToJson(Tee())));
}

TEST(WorldsSpecJson, UnknownLayoutKindForSampling) {
  try {
    (void)SampleSpec("spiral", 1);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "layout: must be one of corridor, L, T, plus, Y, deadend, network (got \"spiral\")");
  }
}

}  // namespace
}  // namespace hallway
