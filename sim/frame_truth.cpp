#include "sim/frame_truth.h"

#include "engine/model/model_json.h"

namespace hallway {

Json ToJson(const FrameTruth& truth) {
  Json region = Json::array();
  for (const Vec2& p : truth.region) region.push_back(Json::array({p.x(), p.y()}));
  return {{"schema", kTruthSchema}, {"frame", truth.frame}, {"psm", ToJson(truth.psm)}, {"aos", ToJson(truth.aos)}, {"region", region}};
}

FrameTruth FrameTruthFromJson(const JsonReader& r) {
  r.ExpectSchema(kTruthSchema);
  r.AllowOnly({"schema", "frame", "psm", "aos", "region"});
  FrameTruth t;
  t.frame = r.At("frame").Int32In(0, kMaxSequenceFrames);
  if (t.frame < 0) r.At("frame").Fail("must be >= 0");
  t.psm = PsmFromJson(r.At("psm"));
  t.aos = AosFromJson(r.At("aos"));
  const JsonReader region = r.At("region");
  for (std::size_t i = 0; i < region.ArraySize(); ++i) {
    const JsonReader p = region.At(i);
    p.ExpectArraySize(2);
    t.region.emplace_back(p.At(std::size_t{0}).Number(), p.At(std::size_t{1}).Number());
  }
  return t;
}

FrameTruth ReadFrameTruthFile(const std::filesystem::path& file) {
  const Json doc = ReadJsonFile(file);
  return WithFileContext(file, [&] { return FrameTruthFromJson(JsonReader(doc, "")); });
}

bool FrameTruthOptions::IsValid(std::string* why) const {
  std::string w;
  auto fail = [&](const std::string& prefix) {
    if (why) *why = prefix + w;
    return false;
  };
  if (!visibility.IsValid(&w)) return fail("visibility: ");
  if (!knowledge.IsValid(&w)) return fail("knowledge: ");
  if (!region.IsValid(&w)) return fail("region: ");
  if (!aos.IsValid(&w)) return fail("aos: ");
  return true;
}

namespace {
const FrameTruthOptions& Checked(const FrameTruthOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("truth options", why);
  return o;
}
}  // namespace

TruthTracker::TruthTracker(const Psm& complete, const PinholeIntrinsics& K, const FrameTruthOptions& options)
    : K_(K), options_(Checked(options)), knowledge_(complete, options.knowledge) {}

FrameTruth TruthTracker::Step(int frame, const Pose2& T_world_robot, const Isometry3& T_world_camera) {
  knowledge_.Observe(K_, T_world_camera, options_.visibility);
  FrameTruth t;
  t.frame = frame;
  t.psm = knowledge_.KnowledgePsm();
  t.aos = ExtractAos(t.psm, T_world_robot, options_.aos);
  t.region = ScoringRegion(K_, T_world_camera, options_.visibility.max_range, options_.region);
  return t;
}

}  // namespace hallway
