#include "tools/sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "engine/core/random.h"
#include "sim/trajectory_options_json.h"
#include "tools/sweep/sweep_layouts.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway::sweep {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A number (fixed) or [lo, hi] within [min, max]; integers when `integer`.
Range ReadRange(const JsonReader& r, double min, double max, bool integer) {
  Range out;
  if (r.value().is_array()) {
    r.ExpectArraySize(2);
    out = {r.At(std::size_t{0}).NumberIn(min, max), r.At(std::size_t{1}).NumberIn(min, max)};
    if (out.lo > out.hi) r.Fail("must be [lo, hi] with lo <= hi (got [" + std::to_string(out.lo) + ", " + std::to_string(out.hi) + "])");
  } else {
    out.lo = out.hi = r.NumberIn(min, max);
  }
  if (integer && (out.lo != std::floor(out.lo) || out.hi != std::floor(out.hi))) r.Fail("must be whole numbers");
  return out;
}

struct RangeField {
  const char* key;
  Range Family::*member;
  double min, max;
  bool integer;
};

// Every ranged field of a family, with what the worlds and the sequence
// writer accept (docs/worlds.md, docs/sim.md).
constexpr RangeField kFields[] = {
    {"angle_deg", &Family::angle_deg, 30.0, 180.0, false},
    {"width", &Family::width, 0.2, 50.0, false},
    {"length", &Family::length, 0.5, 1000.0, false},
    {"spacing", &Family::spacing, 1.0, 1000.0, false},
    {"rows", &Family::rows, 1, 6, true},
    {"cols", &Family::cols, 1, 6, true},
    {"richness", &Family::richness, 0.0, 1.0, false},
    {"ceiling_height", &Family::ceiling_height, 1.0, 50.0, false},
    {"camera_height", &Family::camera_height, 0.05, 10.0, false},
    {"camera_tilt_deg", &Family::camera_tilt_deg, -80.0, 80.0, false},
    {"image_sigma", &Family::image_sigma, 0.0, 100.0, false},
    {"blur_samples", &Family::blur_samples, 1, 16, true},
    {"frames", &Family::frames, 1, 100000, true},
    {"fps", &Family::fps, 0.1, 1000.0, false},
    {"speed", &Family::speed, 0.01, 10.0, false},
    {"turn_radius", &Family::turn_radius, 0.01, 100.0, false},
    {"margin", &Family::margin, 0.0, 10.0, false},
};

// The ranges SampleLayout draws the world from (the rest are the case's).
bool IsWorldRange(Range Family::*m) {
  return m == &Family::angle_deg || m == &Family::width || m == &Family::length || m == &Family::spacing || m == &Family::rows ||
         m == &Family::cols || m == &Family::richness || m == &Family::ceiling_height;
}

Family FamilyFromJson(const JsonReader& r) {
  std::vector<std::string_view> allowed{"name", "layout", "sampler"};
  for (const RangeField& f : kFields) allowed.push_back(f.key);
  for (const auto& [key, value] : r.value().items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) r.At(key).Fail("unknown field");
  Family f;
  f.name = r.At("name").String();
  if (f.name.empty()) r.At("name").Fail("must not be empty");
  f.layout = r.At("layout").String();
  bool known = false;
  for (std::string_view k : kLayoutKinds) known = known || k == f.layout;
  if (!known) r.At("layout").Fail("must be one of corridor, L, T, plus, Y, deadend, network (got " + Quoted(f.layout) + ")");
  if (f.layout == "deadend") f.length = {6.0, 10.0};
  if (f.layout == "corridor") f.length = {10.0, 20.0};
  if (f.layout == "network") f.angle_deg = {60.0, 120.0}, f.length = {6.0, 12.0};
  if (f.layout == "T") f.angle_deg = {60.0, 120.0};
  if (f.layout == "plus") f.angle_deg = {60.0, 90.0};
  if (f.layout == "Y") f.angle_deg = {60.0, 165.0};
  if (auto v = r.Find("sampler")) {
    f.sampler = v->String();
    if (f.sampler != "sweep" && f.sampler != "default" && f.sampler != "rare")
      v->Fail("must be sweep, default or rare (got " + Quoted(f.sampler) + ")");
  }
  for (const RangeField& field : kFields)
    if (auto v = r.Find(field.key)) {
      if (f.sampler != "sweep" && IsWorldRange(field.member))
        v->Fail("a world range, not used with sampler " + Quoted(f.sampler) + " (its own ranges draw the world)");
      f.*field.member = ReadRange(*v, field.min, field.max, field.integer);
    }
  return f;
}

int Bin(double v, const Range& r) {
  if (r.fixed()) return 0;
  return std::clamp(static_cast<int>(std::floor(kBins * (v - r.lo) / (r.hi - r.lo))), 0, kBins - 1);
}

}  // namespace

bool EngineStageOptions::operator==(const EngineStageOptions& o) const {
  return run == o.run && min_psm_percent == o.min_psm_percent && min_aos_percent == o.min_aos_percent && ToJson(engine) == ToJson(o.engine);
}

Json ToJson(const EngineStageOptions& e) {
  Json j = {{"run", e.run}, {"options", ToJson(e.engine)}};
  if (e.min_psm_percent) j["min_psm_percent"] = *e.min_psm_percent;
  if (e.min_aos_percent) j["min_aos_percent"] = *e.min_aos_percent;
  return j;
}

EngineStageOptions EngineStageOptionsFromJson(const JsonReader& r) {
  r.AllowOnly({"run", "min_psm_percent", "min_aos_percent", "options"});
  EngineStageOptions e;
  if (auto v = r.Find("run")) e.run = v->Bool();
  if (auto v = r.Find("min_psm_percent")) e.min_psm_percent = v->NumberIn(0, 100);
  if (auto v = r.Find("min_aos_percent")) e.min_aos_percent = v->NumberIn(0, 100);
  if (auto v = r.Find("options")) e.engine = EngineOptionsFromJson(*v);
  if ((e.min_psm_percent || e.min_aos_percent) && !e.run) r.At("run").Fail("an accuracy threshold needs the engine stage (run: true)");
  return e;
}

Sweep SweepFromJson(const JsonReader& r) {
  r.AllowOnly({"schema", "name", "base_seed", "cases", "image", "backend", "families", "engine", "testing"});
  r.ExpectSchema(kSweepSchema);
  Sweep s;
  s.name = r.At("name").String();
  s.base_seed = r.At("base_seed").UInt();
  const std::int64_t cases = r.At("cases").Int();
  if (cases < 1 || cases > 100000000) r.At("cases").Fail("must be in [1, 100000000] (got " + std::to_string(cases) + ")");
  s.cases = static_cast<int>(cases);
  if (auto img = r.Find("image")) {
    img->AllowOnly({"width", "height", "hfov_deg"});
    if (auto v = img->Find("width")) s.image_width = static_cast<int>(v->NumberIn(8, 4096));
    if (auto v = img->Find("height")) s.image_height = static_cast<int>(v->NumberIn(8, 4096));
    if (auto v = img->Find("hfov_deg")) s.hfov_deg = v->NumberIn(1, 170);
  }
  if (auto b = r.Find("backend")) {
    s.backend = b->String();
    if (!BackendFromString(s.backend)) b->Fail("must be embree or osmesa (got " + Quoted(s.backend) + ")");
  }
  const JsonReader fams = r.At("families");
  if (fams.ArraySize() == 0) fams.Fail("must hold at least one family");
  for (std::size_t i = 0; i < fams.ArraySize(); ++i) {
    s.families.push_back(FamilyFromJson(fams.At(i)));
    for (std::size_t j = 0; j < i; ++j)
      if (s.families[j].name == s.families[i].name) fams.At(i).At("name").Fail("repeats family " + std::to_string(j) + "'s name");
  }
  if (auto e = r.Find("engine")) s.engine = EngineStageOptionsFromJson(*e);
  if (auto t = r.Find("testing")) {
    t->AllowOnly({"fail_above_nodes", "crash", "hang"});
    if (auto v = t->Find("fail_above_nodes")) s.testing.fail_above_nodes = static_cast<int>(v->NumberIn(0, 1e6));
    if (auto v = t->Find("crash")) s.testing.crash = v->Bool();
    if (auto v = t->Find("hang")) s.testing.hang = v->Bool();
  }
  return s;
}

Sweep ReadSweepFile(const std::filesystem::path& file) {
  const Json j = ReadJsonFile(file);
  return WithFileContext(file, [&] { return SweepFromJson(JsonReader(j, "")); });
}

SequenceRequest CaseSpec::Request() const {
  SequenceRequest r;
  r.route = "auto";
  r.seed = seed;
  r.backend = *BackendFromString(backend);
  r.render.threads = 1;
  r.trajectory = trajectory;
  r.rig.intrinsics = PinholeIntrinsics::FromHorizontalFov(image_width, image_height, hfov_deg * kDeg);
  r.rig.mount.height = camera_height;
  r.rig.mount.tilt = camera_tilt;
  r.noise.image_sigma = image_sigma;
  r.noise.blur_samples = blur_samples;
  r.write_float_depth = false;
  r.progress = false;
  return r;
}

std::map<std::string, double> WorldFigures(const WorldSpec& world) {
  std::map<std::string, double> out;
  const LayoutGraph& g = world.graph;
  out["nodes"] = static_cast<double>(g.nodes.size());
  out["edges"] = static_cast<double>(g.edges.size());
  double width = 1e9, length = 1e9, angle = 180.0;
  for (const GraphEdge& e : g.edges) {
    width = std::min(width, e.width);
    length = std::min(length, (g.FindNode(e.a)->p - g.FindNode(e.b)->p).norm());
  }
  for (const GraphNode& n : g.nodes) {
    std::vector<double> dirs;
    for (int other : g.Neighbours(n.id)) {
      const Vec2 d = g.FindNode(other)->p - n.p;
      dirs.push_back(std::atan2(d.y(), d.x()));
    }
    std::sort(dirs.begin(), dirs.end());
    for (std::size_t i = 0; dirs.size() > 1 && i < dirs.size(); ++i) {
      const double next = i + 1 < dirs.size() ? dirs[i + 1] : dirs[0] + 2 * std::numbers::pi;
      angle = std::min(angle, (next - dirs[i]) / kDeg);
    }
  }
  out["min_width"] = width;
  out["min_length"] = length;
  out["min_angle_deg"] = angle;
  return out;
}

CaseSpec SampleCase(const Sweep& sweep, int index) {
  HALLWAY_CHECK(index >= 0 && index < sweep.cases) << "case " << index << " of " << sweep.cases;
  const Family& f = sweep.families[static_cast<std::size_t>(index) % sweep.families.size()];
  CaseSpec c;
  c.sweep = sweep.name;
  c.index = index;
  c.family = f.name;
  c.seed = CounterHash(sweep.base_seed, kSweepStream, static_cast<std::uint64_t>(index));
  c.image_width = sweep.image_width;
  c.image_height = sweep.image_height;
  c.hfov_deg = sweep.hfov_deg;
  c.backend = sweep.backend;
  c.engine = sweep.engine;
  c.testing = sweep.testing;
  const Rng root(c.seed, kSweepStream);
  c.world = SampleLayout(f, c.seed, root.Fork(0));
  // The scalars of the case, each from its own sub-stream (adding a
  // parameter later leaves the others' draws alone).
  Rng rng = root.Fork(1);
  auto draw = [&](const char* key, const Range& r, bool integer) {
    double v = r.fixed() ? r.lo : rng.Uniform(r.lo, r.hi);
    if (integer && !r.fixed()) v = static_cast<double>(rng.UniformInt(std::lround(r.lo), std::lround(r.hi)));
    c.params[key] = v;
    if (!r.fixed()) c.bins[key] = Bin(v, r);
    return v;
  };
  c.camera_height = draw("camera_height", f.camera_height, false);
  c.camera_tilt = draw("camera_tilt_deg", f.camera_tilt_deg, false) * kDeg;
  c.image_sigma = draw("image_sigma", f.image_sigma, false);
  c.blur_samples = static_cast<int>(draw("blur_samples", f.blur_samples, true));
  c.trajectory.max_frames = static_cast<int>(draw("frames", f.frames, true));
  c.trajectory.fps = draw("fps", f.fps, false);
  c.trajectory.speed = draw("speed", f.speed, false);
  c.trajectory.turn_radius = draw("turn_radius", f.turn_radius, false);
  c.trajectory.margin = draw("margin", f.margin, false);
  // The world's own draws, binned over the family's ranges.
  const auto figures = WorldFigures(c.world);
  auto world_param = [&](const char* key, double v, const Range& r) {
    c.params[key] = v;
    if (!r.fixed() && f.sampler == "sweep") c.bins[key] = Bin(v, r);  // the worlds' sampler has ranges of its own
  };
  world_param("richness", c.world.materials.richness, f.richness);
  world_param("ceiling_height", c.world.ceiling_height, f.ceiling_height);
  world_param("min_width", figures.at("min_width"), f.width);
  if (f.layout != "corridor" && f.layout != "deadend") world_param("min_angle_deg", figures.at("min_angle_deg"), f.angle_deg);
  if (f.layout != "network") world_param("min_length", figures.at("min_length"), f.length);
  c.params["nodes"] = figures.at("nodes");
  return c;
}

Json ToJson(const CaseSpec& c) {
  return {{"schema", kCaseSchema},
          {"sweep", c.sweep},
          {"index", c.index},
          {"family", c.family},
          {"seed", c.seed},
          {"world", ToJson(c.world)},
          {"params", c.params},
          {"bins", c.bins},
          {"image", {{"width", c.image_width}, {"height", c.image_height}, {"hfov_deg", c.hfov_deg}}},
          {"backend", c.backend},
          {"camera", {{"height", c.camera_height}, {"tilt", c.camera_tilt}}},
          {"noise", {{"image_sigma", c.image_sigma}, {"blur_samples", c.blur_samples}}},
          {"trajectory", ToJson(c.trajectory)},
          {"engine", ToJson(c.engine)},
          {"testing", {{"fail_above_nodes", c.testing.fail_above_nodes}, {"crash", c.testing.crash}, {"hang", c.testing.hang}}}};
}

CaseSpec CaseSpecFromJson(const JsonReader& r) {
  r.AllowOnly({"schema", "sweep", "index", "family", "seed", "world", "params", "bins", "image", "backend", "camera", "noise", "trajectory", "engine", "testing"});
  r.ExpectSchema(kCaseSchema);
  CaseSpec c;
  c.sweep = r.At("sweep").String();
  c.index = r.At("index").Int32();
  c.family = r.At("family").String();
  c.seed = r.At("seed").UInt();
  c.world = WorldSpecFromJson(r.At("world"));
  for (const auto& [k, v] : r.At("params").value().items()) c.params[k] = r.At("params").At(k).Number();
  for (const auto& [k, v] : r.At("bins").value().items()) c.bins[k] = r.At("bins").At(k).Int32();
  const JsonReader img = r.At("image");
  c.image_width = static_cast<int>(img.At("width").NumberIn(8, 4096));
  c.image_height = static_cast<int>(img.At("height").NumberIn(8, 4096));
  c.hfov_deg = img.At("hfov_deg").NumberIn(1, 170);
  c.backend = r.At("backend").String();
  if (!BackendFromString(c.backend)) r.At("backend").Fail("must be embree or osmesa");
  c.camera_height = r.At("camera").At("height").Number();
  c.camera_tilt = r.At("camera").At("tilt").Number();
  c.image_sigma = r.At("noise").At("image_sigma").NumberAtLeast(0);
  c.blur_samples = r.At("noise").At("blur_samples").Int32();
  c.trajectory = TrajectoryOptionsFromJson(r.At("trajectory"));
  // Case files written before the engine stage hold no "engine": the default.
  if (auto e = r.Find("engine")) c.engine = EngineStageOptionsFromJson(*e);
  const JsonReader x = r.At("testing");
  c.testing.fail_above_nodes = x.At("fail_above_nodes").Int32();
  c.testing.crash = x.At("crash").Bool();
  c.testing.hang = x.At("hang").Bool();
  std::string why;
  if (!c.Request().IsValid(&why)) r.Fail(why);
  return c;
}

CaseSpec ReadCaseFile(const std::filesystem::path& file) {
  const Json j = ReadJsonFile(file);
  return WithFileContext(file, [&] { return CaseSpecFromJson(JsonReader(j, "")); });
}

}  // namespace hallway::sweep
